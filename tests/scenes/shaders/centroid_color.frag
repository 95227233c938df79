// Scenes: the vertex colour interpolated at the centroid (interpolateAtCentroid; one
// sample, so the pixel centre), plus a little of it at the default location.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() { out_color = interpolateAtCentroid(v_color) * 0.75 + v_color * 0.25; }
