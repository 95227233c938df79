// HLSL vertex shader through glslang's HLSL front end.
struct VSInput {
  float3 position : POSITION0;
  float4 color : COLOR0;
};
struct VSOutput {
  float4 position : SV_Position;
  float4 color : COLOR0;
  nointerpolation uint id : TEXCOORD0;
};
VSOutput main(VSInput input, uint vertex_id : SV_VertexID) {
  VSOutput output;
  output.position = float4(input.position * 0.5, 1.0);
  output.color = input.color.bgra;
  output.id = vertex_id * 3u;
  return output;
}
