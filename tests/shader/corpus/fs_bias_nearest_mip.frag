#version 450
// Implicit-LOD sampling with a bias through a sampler with VK_SAMPLER_MIPMAP_MODE_NEAREST
// (binding 5). Folding the bias into the gradients (x exp2(bias)) picked other mip levels
// than native in 89 pixels; the translation now computes llvmpipe's LOD + bias itself and
// samples with explicit Lod (runtime/shader/fragment_lod.h).
layout(set = 0, binding = 4) uniform texture2D image;
layout(set = 0, binding = 5) uniform sampler smp;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() { color = texture(sampler2D(image, smp), v_uv, 0.75); }
