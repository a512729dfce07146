#pragma once
// RGBA8 images (top row first) and PNG output through stb_image_write.
#include <cstdint>
#include <string>
#include <vector>

namespace topmod {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, top row first
  const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// Writes atomically (temporary file, then rename). Throws IoError naming the file.
void write_png(const std::string& path, const Image& image);

}  // namespace topmod
