// HLSL pixel shader: a loop ending in discard for some pixels, push constants and two
// render targets (float and uint).
struct Push {
  float4 scale;
  float4 bias;
};
[[vk::push_constant]] Push push;
struct PSInput {
  float4 position : SV_Position;
  [[vk::location(0)]] float2 uv : TEXCOORD0;
};
struct PSOutput {
  float4 color : SV_Target0;
  uint4 ids : SV_Target1;
};
PSOutput main(PSInput input, bool front : SV_IsFrontFace) {
  PSOutput output;
  float acc = 0.0;
  [loop] for (int i = 0; i < 8; ++i) {
    acc += input.uv.x * push.scale.x;
    if (acc > 1.7) discard;
  }
  output.color = float4(acc, input.uv * push.scale.zw, push.bias.y);
  output.ids = uint4(input.position.xy, front ? 1u : 0u, 5u);
  return output;
}
