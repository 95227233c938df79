#version 450
// A known difference (fragment_image_test.cpp, known_difference()): implicit-LOD sampling
// with a bias through a sampler with VK_SAMPLER_MIPMAP_MODE_NEAREST (binding 5). The
// translation folds the bias into the gradients (x exp2(bias)); with this sampler that
// picks a different mip level than native for some pixels. Without the bias it matches.
layout(set = 0, binding = 4) uniform texture2D image;
layout(set = 0, binding = 5) uniform sampler smp;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() { color = texture(sampler2D(image, smp), v_uv, 0.75); }
