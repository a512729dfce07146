// Image reading and writing (image/image.h): exact PNG round trips, the PNG bytes the
// encoder has always written (renders and atlases are compared byte for byte), close
// JPEG round trips, and IoErrors naming the file.
#include "image/image.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "dlfl/errors.h"
#include "io/mesh_io.h"

namespace topmod {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::path(TOPMOD_BINARY_DIR) / "image-test-output";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Every channel varies, alpha included, so a round trip that dropped or reordered
// channels would show.
RgbaImage pattern(int w, int h) {
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.pixel(x, y);
      p[0] = uint8_t(x * 7 + y);
      p[1] = uint8_t(y * 11);
      p[2] = uint8_t((x ^ y) * 5);
      p[3] = uint8_t(255 - x - y);
    }
  return img;
}

// Smooth, so JPEG at quality 95 stays close.
RgbaImage gradient(int size) {
  RgbaImage img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      uint8_t* p = img.pixel(x, y);
      p[0] = uint8_t(x * 255 / (size - 1));
      p[1] = uint8_t(y * 255 / (size - 1));
      p[2] = uint8_t((x + y) * 127 / (size - 1));
      p[3] = 255;
    }
  return img;
}

std::vector<uint8_t> file_bytes(const std::string& path) {
  const std::string s = read_file(path);
  return {s.begin(), s.end()};
}

TEST(Image, PngRoundTripIsExact) {
  const RgbaImage img = pattern(37, 23);
  const std::string path = temp_path("roundtrip.png");
  write_image(path, img);
  const RgbaImage back = read_image(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgba, img.rgba);
  const RgbaImage decoded = decode_image(read_file(path), "roundtrip.png");
  EXPECT_EQ(decoded.rgba, img.rgba);
}

TEST(Image, PngBytesAreThoseTheEncoderHasAlwaysWritten) {
  // A 3 x 2 image as stb_image_write encodes it (default compression, filters chosen
  // per row): the bytes every render and atlas file was written with.
  RgbaImage img(3, 2);
  const uint8_t px[6][4] = {{255, 0, 0, 255}, {0, 255, 0, 255},  {0, 0, 255, 255},
                            {10, 20, 30, 40}, {200, 100, 50, 0}, {1, 2, 3, 4}};
  for (size_t i = 0; i < 6; ++i)
    for (size_t k = 0; k < 4; ++k) img.rgba[i * 4 + k] = px[i][k];
  const std::vector<uint8_t> expected = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
      0x00, 0x03, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x9d, 0x74, 0x66, 0x1a, 0x00, 0x00, 0x00,
      0x1d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x5e, 0x63, 0xf8, 0xcf, 0x00, 0x44, 0xff, 0xc1, 0xd4, 0x7f, 0x06, 0x2e,
      0x11, 0x39, 0x8d, 0x13, 0x29, 0x46, 0x0c, 0x8c, 0x4c, 0xcc, 0x2c, 0x00, 0x7f, 0xcc, 0x07, 0xc7, 0xa0, 0x36,
      0x44, 0xba, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  EXPECT_EQ(encode_png(img), expected);
  // Both file writers write exactly those bytes; write_png whatever the file is called.
  write_png(temp_path("bytes.png"), img);
  EXPECT_EQ(file_bytes(temp_path("bytes.png")), expected);
  write_png(temp_path("bytes-no-extension"), img);
  EXPECT_EQ(file_bytes(temp_path("bytes-no-extension")), expected);
  write_image(temp_path("bytes.PNG"), img);
  EXPECT_EQ(file_bytes(temp_path("bytes.PNG")), expected);
}

TEST(Image, JpegRoundTripIsClose) {
  const RgbaImage img = gradient(64);
  const std::string path = temp_path("roundtrip.jpg");
  write_image(path, img);
  const std::vector<uint8_t> bytes = file_bytes(path);
  ASSERT_GT(bytes.size(), 3u);
  EXPECT_EQ(bytes[0], 0xff);  // a JPEG, not a PNG under another name
  EXPECT_EQ(bytes[1], 0xd8);
  const RgbaImage back = read_image(path);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 64);
  double err = 0;
  for (size_t i = 0; i < img.rgba.size(); ++i) err += std::abs(int(img.rgba[i]) - int(back.rgba[i]));
  EXPECT_LT(err / double(img.rgba.size()), 4.0);
}

TEST(Image, BadFilesGiveAnIoErrorNamingThem) {
  const std::string bad = temp_path("not-an-image.png");
  write_file_atomically(bad, "this is text");
  const std::string missing = temp_path("missing.png");
  std::filesystem::remove(missing);
  const std::string empty = temp_path("empty-file.png");
  write_file_atomically(empty, "");
  for (const std::string& path : {bad, missing, empty}) {
    try {
      read_image(path);
      ADD_FAILURE() << path;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(decode_image("", "nothing"), IoError);
  const std::string tiff = temp_path("x.tiff");
  try {
    write_image(tiff, pattern(4, 4));
    ADD_FAILURE();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(tiff), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tiff));
  EXPECT_THROW(write_image(temp_path("empty.png"), RgbaImage{}), IoError);
  EXPECT_THROW(write_png(temp_path("empty.png"), RgbaImage{}), IoError);
  RgbaImage short_pixels(4, 4);
  short_pixels.rgba.pop_back();  // fewer bytes than its size says
  EXPECT_THROW(write_png(temp_path("short.png"), short_pixels), IoError);
  EXPECT_THROW(encode_png(short_pixels), IoError);
}

}  // namespace
}  // namespace topmod

namespace topmod {
namespace {

// A PNG whose header declares 40000 x 10 pixels over a few bytes of data (stb itself would
// decode it): refused from the header, before anything is decoded or allocated.
TEST(Image, AHugeDeclaredSizeIsRefusedBeforeDecoding) {
  std::string bytes =
      read_file(std::string(TOPMOD_ASSETS_DIR) + "/../tests/fuzz/regressions/png/huge-declared-size.png");
  try {
    decode_image(bytes, "huge.png");
    ADD_FAILURE() << "decoded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "huge.png: the image declares 40000 x 10 pixels; at most 32768 a side and 268435456 in all are read");
  }
}

// A PNG chunk declaring more bytes than the file has: stb would first grow its buffer to the
// declared IDAT length (2 GB for a 172-byte file the fuzzer found); refused before stb runs.
TEST(Image, AChunkLongerThanTheFileIsRefusedBeforeDecoding) {
  std::string bytes("\x89PNG\r\n\x1a\n", 8);
  bytes += std::string("\0\0\0\x0dIHDR\0\0\0\x04\0\0\0\x04\x08\x06\0\0\0", 21) + std::string(4, '\0');
  bytes += std::string("\x40\0\0\0IDAT", 8) + std::string(10, 'x');
  try {
    decode_image(bytes, "long.png");
    ADD_FAILURE() << "decoded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "long.png: PNG chunk 1 (IDAT) declares 1073741824 bytes of data, more than the 10 left in the file");
  }
  const std::string found =
      read_file(std::string(TOPMOD_ASSETS_DIR) + "/../tests/fuzz/regressions/png/idat-length-past-the-file.png");
  EXPECT_THROW(decode_image(found, "found.png"), IoError);
  // A whole PNG still reads.
  RgbaImage small(3, 2);
  for (size_t i = 0; i < small.rgba.size(); ++i) small.rgba[i] = uint8_t(i * 11);
  const std::vector<uint8_t> png = encode_png(small);
  const RgbaImage round =
      decode_image(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), "ok.png");
  EXPECT_EQ(round.rgba, small.rgba);
}

// A JPEG Huffman table whose 16 code counts add up to more than its 256 values (found by
// the fuzzer: Debian's stb writes past the table). Refused before stb runs; the JPEG round
// trip above shows that real tables pass.
TEST(Image, AJpegHuffmanTableOfMoreThan256CodesIsRefusedBeforeDecoding) {
  const std::string found = read_file(std::string(TOPMOD_ASSETS_DIR) +
                                      "/../tests/fuzz/regressions/png/jpeg-huffman-table-over-256-codes.jpg");
  try {
    decode_image(found, "found.jpg");
    ADD_FAILURE() << "decoded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "found.jpg: JPEG Huffman table 0 declares 337 codes, more than 256");
  }
  // The same after fill bytes before the start of image, which stb skips.
  const std::string filled =
      read_file(std::string(TOPMOD_ASSETS_DIR) + "/../tests/fuzz/regressions/png/jpeg-fill-bytes-before-the-start.jpg");
  EXPECT_THROW(decode_image(filled, "filled.jpg"), IoError);
}

}  // namespace
}  // namespace topmod
