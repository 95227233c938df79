#version 450
// Run against a push-descriptor set 0 (FragmentImage.PushDescriptors: bindings 0 and 2
// pushed with vkCmdPushDescriptorSetKHR for the native and the translated pipeline).
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(set = 0, binding = 2) uniform Values { vec4 v[16]; } values;
layout(push_constant) uniform Push { vec4 a, b; } pc;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  color = texture(tex, v_uv * 1.5) * values.v[int(v_uv.x * 15.0) & 15] + pc.a * v_uv.y + pc.b;
}
