// PNG output of a rendered frame with libpng: 8-bit RGBA, rows top first, exactly the
// bytes of the R8G8B8A8_UNORM attachment (alpha included, so two files compare equal
// exactly when the attachments did).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pom::samples {

// Throws SampleError when the file cannot be written.
void write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);

}  // namespace pom::samples
