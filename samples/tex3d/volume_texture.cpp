// make_volume_texels (volume_texture.h).
#include "volume_texture.h"

#include <algorithm>
#include <cmath>

namespace pom::samples::tex3d {

std::vector<uint8_t> make_volume_texels(uint32_t size) {
  std::vector<uint8_t> texels(size_t(size) * size * size * 4);
  auto unorm = [](float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  for (uint32_t z = 0; z < size; ++z)
    for (uint32_t y = 0; y < size; ++y)
      for (uint32_t x = 0; x < size; ++x) {
        // Texel centre in [-1, 1]^3.
        const float px = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f;
        const float py = (float(y) + 0.5f) / float(size) * 2.0f - 1.0f;
        const float pz = (float(z) + 0.5f) / float(size) * 2.0f - 1.0f;
        const float r = std::sqrt(px * px + py * py + pz * pz);
        const float c1 = std::sqrt((px - 0.3f) * (px - 0.3f) + (py - 0.1f) * (py - 0.1f) + pz * pz);
        const float c2 = std::sqrt((px + 0.35f) * (px + 0.35f) + (py + 0.2f) * (py + 0.2f) + (pz - 0.2f) * (pz - 0.2f));
        const float ripple = 0.5f + 0.5f * std::sin(18.0f * r + 3.0f * std::sin(4.0f * px) * std::cos(3.0f * pz));
        float density = std::max(0.0f, 1.0f - r) * std::pow(ripple, 3.0f);
        density += std::exp(-c1 * c1 * 40.0f) + 0.8f * std::exp(-c2 * c2 * 60.0f);
        density = r < 1.0f ? std::min(density, 1.0f) : 0.0f;
        uint8_t* t = &texels[((size_t(z) * size + y) * size + x) * 4];
        t[0] = unorm(0.3f + 0.9f * density);
        t[1] = unorm(0.2f + 0.8f * (1.0f - r) * density + 0.3f * ripple * density);
        t[2] = unorm(0.9f - 0.7f * density);
        t[3] = unorm(density);
      }
  return texels;
}

}  // namespace pom::samples::tex3d
