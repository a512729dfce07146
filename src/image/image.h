#pragma once
// RGBA8 images, top row first: what the renderer draws into and samples, and what
// texturing synthesises. Read from PNG and JPEG (only those two of stb_image's decoders
// are compiled in); written as PNG or JPEG through stb_image_write. Both stb
// implementations are compiled into image.cpp alone, with static linkage, so nothing
// else in a program can clash with them.
#include <cstdint>
#include <string>
#include <string_view>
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
RgbaImage decode_image(std::string_view bytes, const std::string& name);
// The largest image read: a side of at most kMaxImageSide pixels, kMaxImagePixels in all
// (1 GiB as RGBA); a larger declared size is refused before decoding.
inline constexpr int kMaxImageSide = 32768;
inline constexpr size_t kMaxImagePixels = size_t(1) << 28;

// The PNG file's bytes. IoError for an empty image (or one whose pixels do not match
// its size).
std::vector<uint8_t> encode_png(const RgbaImage& image);
// Writes PNG whatever the extension (screenshots, renders), atomically: a temporary
// file, then a rename. IoError naming the file.
void write_png(const std::string& path, const RgbaImage& image);
// Writes by extension: .png, or .jpg/.jpeg (quality 95), atomically. IoError for
// another extension or a failed write.
void write_image(const std::string& path, const RgbaImage& image);

}  // namespace topmod
