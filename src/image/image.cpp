#include "image/image.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "dlfl/errors.h"
#include "io/mesh_io.h"

// The stb implementations, private to this file (static linkage): no other object
// in a program can clash with them, whoever else compiles stb.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO  // files are read through io/mesh_io.h, whose errors name the file
// Only the two decoders the formats we write need: the fewer of stb's decoders a file from
// anywhere can reach, the smaller what must be trusted (the others are less hardened).
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb_image.h>
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>

namespace topmod {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* p = static_cast<const uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

void check_image(const RgbaImage& image, const std::string& name) {
  if (image.empty() || image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
    throw IoError(name + ": cannot write an empty image (" + std::to_string(image.width) + " x " +
                  std::to_string(image.height) + ")");
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// A PNG's chunks each declare their length; stb_image grows its buffer to a declared IDAT
// length before it reads the chunk (a 100-byte file can make it ask for 2 GB). So every
// chunk must fit in the bytes that are there before stb sees the file.
void check_png_chunks(std::string_view bytes, const std::string& name) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) return;  // not a PNG
  const auto byte = [&](size_t i) { return uint32_t(static_cast<unsigned char>(bytes[i])); };
  size_t at = 8;
  for (size_t chunk = 0; bytes.size() - at >= 8; ++chunk) {
    const uint64_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    const std::string type(bytes.substr(at + 4, 4));
    const uint64_t room = bytes.size() - at - 8;  // after the length and type
    if (length + 4 > room)                        // its data and CRC
      throw IoError(name + ": PNG chunk " + std::to_string(chunk) + " (" + type + ") declares " +
                    std::to_string(length) + " bytes of data, more than the " + std::to_string(room) +
                    " left in the file");
    if (type == "IEND") return;
    at += 12 + size_t(length);
  }
}

// stb_image's JPEG decoder (Debian's libstb 0.0~git20220908) trusts a Huffman table's 16
// code counts: a sum over 256 writes past its 256 values. So every table of every DHT
// segment is checked before stb sees the file. The walk follows the JPEG layout as stb reads
// it: markers with a length skip their segment; entropy-coded data (after a scan header)
// is stepped over a byte at a time, where 0xFF 0x00 is a stuffed byte and 0xFF 0xD0-0xD7
// a restart marker.
void check_jpeg_tables(std::string_view bytes, const std::string& name) {
  const auto byte = [&](size_t i) { return i < bytes.size() ? uint32_t(static_cast<unsigned char>(bytes[i])) : 0u; };
  // The start of image, after any number of 0xFF fill bytes (stb takes them too).
  size_t at = 0, table = 0;
  if (byte(0) != 0xFF) return;
  while (byte(at) == 0xFF) ++at;  // 0 past the end
  if (byte(at) != 0xD8) return;   // not a JPEG
  ++at;
  while (at + 1 < bytes.size()) {
    if (byte(at) != 0xFF || byte(at + 1) == 0xFF) {  // scan data, or a fill byte before a marker
      ++at;
      continue;
    }
    const uint32_t marker = byte(at + 1);
    if (marker == 0xD9) return;  // end of image
    if (marker == 0x00 || marker == 0x01 || marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7)) {
      at += 2;  // no length follows
      continue;
    }
    const size_t length = byte(at + 2) << 8 | byte(at + 3), end = std::min(bytes.size(), at + 2 + length);
    if (marker == 0xC4) {
      // Tables: a class/slot byte, 16 counts, then as many values as the counts add up to
      // (counts past the end of the file read as 0, as stb reads them).
      for (size_t p = at + 4; p < end; ++table) {
        uint32_t codes = 0;
        for (size_t i = 1; i <= 16; ++i) codes += byte(p + i);
        if (codes > 256)
          throw IoError(name + ": JPEG Huffman table " + std::to_string(table) + " declares " + std::to_string(codes) +
                        " codes, more than 256");
        p += 17 + codes;
      }
    }
    at += 2 + std::max<size_t>(length, 2);
  }
}

}  // namespace

RgbaImage decode_image(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) throw IoError(name + ": the image file is empty");
  if (bytes.size() > size_t(std::numeric_limits<int>::max())) throw IoError(name + ": the image file is too large");
  check_png_chunks(bytes, name);
  check_jpeg_tables(bytes, name);
  int w = 0, h = 0, channels = 0;
  // The size the header declares, checked before anything is decoded or allocated.
  if (stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h, &channels) &&
      (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide || size_t(w) * size_t(h) > kMaxImagePixels))
    throw IoError(name + ": the image declares " + std::to_string(w) + " x " + std::to_string(h) + " pixels; at most " +
                  std::to_string(kMaxImageSide) + " a side and " + std::to_string(kMaxImagePixels) +
                  " in all are read");
  stbi_uc* data =
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h, &channels, 4);
  if (!data)
    throw IoError(name + ": cannot read the image: " + std::string(stbi_failure_reason()) +
                  " (PNG and JPEG are understood)");
  RgbaImage image(w, h);
  std::memcpy(image.rgba.data(), data, image.rgba.size());
  stbi_image_free(data);
  return image;
}

RgbaImage read_image(const std::string& path) { return decode_image(read_file(path), path); }

std::vector<uint8_t> encode_png(const RgbaImage& image) {
  check_image(image, "PNG");
  std::vector<uint8_t> out;
  if (!stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw IoError("cannot encode a " + std::to_string(image.width) + " x " + std::to_string(image.height) + " PNG");
  return out;
}

void write_png(const std::string& path, const RgbaImage& image) {
  check_image(image, path);
  write_bytes(path, encode_png(image));
}

void write_image(const std::string& path, const RgbaImage& image) {
  const std::string ext = lower_extension(path);
  check_image(image, path);
  if (ext == ".png") return write_bytes(path, encode_png(image));
  if (ext != ".jpg" && ext != ".jpeg")
    throw IoError(path + ": cannot write an image of type '" + ext + "' (known: .png, .jpg, .jpeg)");
  std::vector<uint8_t> bytes;
  if (!stbi_write_jpg_to_func(append_bytes, &bytes, image.width, image.height, 4, image.rgba.data(), 95))
    throw IoError(path + ": cannot encode the JPEG image");
  write_bytes(path, bytes);
}

}  // namespace topmod
