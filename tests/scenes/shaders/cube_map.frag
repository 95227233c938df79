// Scenes: samples a mipmapped cube map (implicit LOD) in the direction the vertex colour's
// xyz carries, so faces, face edges and several levels meet in one image.
#version 450
layout(set = 0, binding = 0) uniform samplerCube u_sky;
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() { out_color = texture(u_sky, v_color.xyz); }
