// Image reading and writing (texture/image.h).
#include "texture/image.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "dlfl/errors.h"
#include "io/mesh_io.h"
#include "texture/synthesis.h"

namespace topmod {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::path(TOPMOD_BINARY_DIR) / "texture-test-output";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(Image, PngRoundTripIsExact) {
  const RgbaImage img = procedural_texture(37, 4);
  const std::string path = temp_path("roundtrip.png");
  write_image(path, img);
  const RgbaImage back = read_image(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 37);
  EXPECT_EQ(back.rgba, img.rgba);
  // The encoded bytes start with the PNG signature.
  const auto bytes = encode_png(img);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_EQ(bytes[2], 'N');
  EXPECT_EQ(bytes[3], 'G');
}

TEST(Image, JpegRoundTripIsClose) {
  const RgbaImage img = procedural_texture(64, 4);
  const std::string path = temp_path("roundtrip.jpg");
  write_image(path, img);
  const RgbaImage back = read_image(path);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 64);
  double err = 0;
  for (size_t i = 0; i < img.rgba.size(); ++i) err += std::abs(int(img.rgba[i]) - int(back.rgba[i]));
  EXPECT_LT(err / double(img.rgba.size()), 4.0);  // quality 95 on a smooth image
}

TEST(Image, BadFilesGiveAnIoErrorNamingThem) {
  const std::string bad = temp_path("not-an-image.png");
  write_file_atomically(bad, "this is text");
  try {
    read_image(bad);
    ADD_FAILURE();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_image(temp_path("missing.png")), IoError);
  EXPECT_THROW(write_image(temp_path("x.tiff"), procedural_texture(4, 1)), IoError);
  EXPECT_THROW(write_image(temp_path("empty.png"), RgbaImage{}), IoError);
}

}  // namespace
}  // namespace topmod
