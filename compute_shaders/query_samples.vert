#version 450
// Not a stage kernel: the occlusion-query writer's rectangle (layer/expansion/
// query_results.h). The driver rasterizes it while the application's query is active,
// so the query counts exactly the samples the fragment processors passed. Vertices 0-5
// are two triangles of the rectangle given in normalized device coordinates; its edges
// lie on pixel boundaries, never through a pixel centre.
layout(push_constant) uniform Rectangle {
  vec4 ndc;  // x0, y0, x1, y1
} rectangle;

void main() {
  const uint corners[6] = uint[](0u, 1u, 2u, 2u, 1u, 3u);
  uint corner = corners[gl_VertexIndex];
  float x = (corner & 1u) != 0u ? rectangle.ndc.z : rectangle.ndc.x;
  float y = (corner & 2u) != 0u ? rectangle.ndc.w : rectangle.ndc.y;
  gl_Position = vec4(x, y, 0.0, 1.0);
}
