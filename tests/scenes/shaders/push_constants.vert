// Scenes: a 2D shape placed by push constants (vertex stage owns bytes 0..15).
#version 450
layout(push_constant) uniform VertexPush {
  layout(offset = 0) vec4 scale_offset;  // xy scale, zw offset
} push;
layout(location = 0) in vec2 in_position;
layout(location = 0) out vec2 v_local;
void main() {
  v_local = in_position;
  gl_Position = vec4(in_position * push.scale_offset.xy + push.scale_offset.zw, 0.0, 1.0);
}
