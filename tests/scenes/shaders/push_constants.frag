// Scenes: colour from push constants (fragment stage owns bytes 16..47).
#version 450
layout(push_constant) uniform FragmentPush {
  layout(offset = 16) vec4 color;
  layout(offset = 32) vec4 stripe;  // x: stripe period in local units, y: dark factor
} push;
layout(location = 0) in vec2 v_local;
layout(location = 0) out vec4 out_color;
void main() {
  float band = step(0.5, fract(v_local.x * push.stripe.x));
  out_color = vec4(push.color.rgb * mix(1.0, push.stripe.y, band), push.color.a);
}
