#version 450
// Matrix, array and struct varyings, a matrix attribute and specialization constants.
layout(constant_id = 0) const float kScale = 1.0;
layout(constant_id = 1) const int kCount = 3;
layout(location = 0) in vec4 in_position;
layout(location = 1) in mat2 in_basis;  // locations 1 and 2
struct Payload { vec2 a; float b; };
layout(location = 0) out mat2 v_basis;      // locations 0, 1
layout(location = 2) out float v_weights[3];  // locations 2, 3, 4
layout(location = 5) out Payload v_payload;   // locations 5, 6
void main() {
  gl_Position = in_position * kScale;
  v_basis = in_basis * kScale;
  for (int i = 0; i < 3; ++i) v_weights[i] = float(i + kCount) * in_position.x;
  v_payload.a = in_basis[0] + in_basis[1];
  v_payload.b = float(kCount);
}
