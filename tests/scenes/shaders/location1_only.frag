// Scenes (shader outputs): a colour only at location 1; attachment 0 has no output, so
// lavapipe leaves it alone unless it blends (with zeros) or a logic op applies.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 1) out vec4 out_color;
void main() { out_color = v_color.bgra; }
