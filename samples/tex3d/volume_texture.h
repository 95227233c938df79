// Tex3D's data set: a procedural RGBA8 volume of size^3 texels (x fastest), standing in for
// the paper's 256^3 scan: nested, rippled shells around two off-centre cores, coloured by
// a transfer function and transparent outside the unit sphere.
#pragma once

#include <cstdint>
#include <vector>

namespace pom::samples::tex3d {

std::vector<uint8_t> make_volume_texels(uint32_t size);

}  // namespace pom::samples::tex3d
