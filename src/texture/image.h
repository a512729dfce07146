#pragma once
// Images for texturing: RGBA8 pixels, top row first, read from PNG, JPEG (and the
// other formats stb_image knows: BMP, TGA, GIF, PSD, HDR, PNM) and written as PNG or
// JPEG. stb_image and stb_image_write are compiled into image.cpp with static linkage
// only, so they cannot collide with another copy elsewhere in a program (the renderer
// has its own PNG writer).
#include <cstdint>
#include <string>
#include <vector>

namespace topmod {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, top row first

  RgbaImage() = default;
  RgbaImage(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}
  bool empty() const { return width <= 0 || height <= 0; }
  uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// Reads an image file (any channel count becomes RGBA). IoError naming the file and
// what is wrong with it.
RgbaImage read_image(const std::string& path);
// Decodes an image held in memory; `name` stands for the file in messages.
RgbaImage decode_image(const std::vector<uint8_t>& bytes, const std::string& name);

// Writes by extension: .png, or .jpg/.jpeg (quality 95), atomically (a temporary file,
// then a rename). IoError for another extension or a failed write.
void write_image(const std::string& path, const RgbaImage& image);
// The PNG file's bytes.
std::vector<uint8_t> encode_png(const RgbaImage& image);

}  // namespace topmod
