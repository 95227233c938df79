#version 450
// The app's own resources: a uniform buffer in set 0 and push constants, which the
// translated shader reads through the set and constants bound at the compute bind point.
// Multiplies only, so no contraction question.
layout(location = 0) in vec4 v_color;
layout(set = 0, binding = 0) uniform Tint { vec4 tint; } u;
layout(push_constant) uniform Scale { vec4 scale; } pc;
layout(location = 0) out vec4 out_color;
void main() { out_color = v_color * u.tint * pc.scale; }
