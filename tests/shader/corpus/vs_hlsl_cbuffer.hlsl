// HLSL vertex shader: a cbuffer with a row-major matrix, push constants, SV_InstanceID and
// nointerpolation / noperspective outputs.
[[vk::binding(0, 0)]] cbuffer Camera {
  row_major float4x4 view_projection;
  float4 tint;
};
struct Push {
  float4 offset;
  float scale;
};
[[vk::push_constant]] Push push;
struct VSInput {
  [[vk::location(0)]] float3 position : POSITION0;
  [[vk::location(1)]] float3 normal : NORMAL0;
  [[vk::location(2)]] float2 uv : TEXCOORD0;
};
struct VSOutput {
  float4 position : SV_Position;
  [[vk::location(0)]] float3 normal : NORMAL0;
  [[vk::location(1)]] noperspective float2 uv : TEXCOORD0;
  [[vk::location(2)]] nointerpolation uint instance : TEXCOORD1;
  [[vk::location(3)]] float4 tint : COLOR0;
};
VSOutput main(VSInput input, uint instance : SV_InstanceID) {
  VSOutput output;
  float4 world = float4(input.position * push.scale, 1.0) + push.offset;
  output.position = mul(view_projection, world);
  output.normal = normalize(input.normal);
  output.uv = input.uv * 2.0 - 1.0;
  output.instance = instance * 7u;
  output.tint = tint * input.uv.y;
  return output;
}
