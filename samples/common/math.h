// GLM set up for Vulkan (depth 0..1, radians) and the samples' camera: a right-handed
// look-at view and a perspective projection with Vulkan's y-down clip space.
#pragma once

#define GLM_FORCE_RADIANS
#define GLM_FORCE_DEPTH_ZERO_TO_ONE
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace pom::samples {

inline glm::mat4 vulkan_perspective(float fov_y, float aspect, float near_plane, float far_plane) {
  glm::mat4 p = glm::perspective(fov_y, aspect, near_plane, far_plane);
  p[1][1] = -p[1][1];
  return p;
}

}  // namespace pom::samples
