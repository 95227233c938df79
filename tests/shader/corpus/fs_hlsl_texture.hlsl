// HLSL pixel shader through glslang's HLSL front end: a separate Texture2D and
// SamplerState (two implicit-LOD Samples), a cbuffer, ddx/ddy and clip(). (SampleBias
// through this nearest-mip sampler is a known difference: fs_bias_nearest_mip.frag.)
[[vk::binding(4, 0)]] Texture2D<float4> image;
[[vk::binding(5, 0)]] SamplerState smp;
[[vk::binding(2, 0)]] cbuffer Material {
  float4 base;
  float4 tint;
};
struct PSInput {
  float4 position : SV_Position;
  [[vk::location(0)]] float2 uv : TEXCOORD0;
  [[vk::location(1)]] float4 color : COLOR0;
};
float4 main(PSInput input) : SV_Target0 {
  clip(input.uv.x - 0.1);
  float4 t = image.Sample(smp, input.uv * 1.5) + image.Sample(smp, input.uv);
  float2 d = ddx(input.uv) + ddy(input.uv);
  return t * 0.5 * input.color + base + tint * float4(d * 8.0, 0.0, 0.0);
}
