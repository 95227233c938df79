#version 450
// Push constants (the app's range, FRAGMENT | COMPUTE) mixed into noperspective inputs.
layout(push_constant) uniform Push {
  vec4 scale;
  vec4 bias;
} push;
layout(location = 0) noperspective in vec4 v_value;
layout(location = 0) out vec4 color;
void main() { color = v_value * push.scale + push.bias.wzyx; }
