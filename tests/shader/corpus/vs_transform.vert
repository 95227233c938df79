#version 450
// Uniform-buffer matrix, push constants, clip distances, point size and the three
// interpolation qualifiers.
layout(set = 0, binding = 0) uniform Camera { mat4 view_projection; vec4 tint; } camera;
layout(push_constant) uniform Push { vec4 offset; float scale; } push;
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 0) out vec3 v_normal;
layout(location = 1) noperspective out vec2 v_uv;
layout(location = 2) flat out int v_face;
layout(location = 3) out vec4 v_tint;
out float gl_ClipDistance[2];
void main() {
  vec4 world = vec4(in_position * push.scale, 1.0) + push.offset;
  gl_Position = camera.view_projection * world;
  gl_PointSize = 2.0 + in_uv.x;
  gl_ClipDistance[0] = dot(world.xyz, vec3(1.0, 0.0, 0.0)) + 0.5;
  gl_ClipDistance[1] = world.y - world.z;
  v_normal = normalize(in_normal);
  v_uv = in_uv * 2.0 - 1.0;
  v_face = in_normal.z > 0.0 ? 1 : -1;
  v_tint = camera.tint * in_uv.y;
}
