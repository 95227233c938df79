#version 450
#extension GL_EXT_demote_to_helper_invocation : require
// Sampling after a demote: the demoted lane keeps feeding its neighbours' gradients.
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  if (v_uv.x < 0.25) demote;
  color = texture(tex, v_uv * 3.0);
  if (helperInvocationEXT()) color = vec4(1.0);
}
