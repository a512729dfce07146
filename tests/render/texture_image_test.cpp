// Finding and reading a mesh's texture image without GL: map_Kd lookup in MTL text
// (options, comments, materials the faces use) and the status message for every way the
// checker pattern is shown instead (image reading itself: tests/image).
#include "render/texture_image.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("topmod_texture_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

RgbaImage solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  RgbaImage img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * h * 4);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = r;
    img.rgba[i + 1] = g;
    img.rgba[i + 2] = b;
    img.rgba[i + 3] = 255;
  }
  return img;
}

TEST(TextureImage, FindsTheDiffuseMapOfTheFirstUsedMaterial) {
  const std::string mtl =
      "# a library\n"
      "newmtl plain\nKd 1 1 1\n"
      "newmtl wood\nKd 1 1 1\nmap_Kd -s 2 2 1 -clamp on -bm 0.5 textures\\wood grain.png  \r\n"
      "newmtl stone # with a comment\n"
      "map_Kd /abs/stone.jpg\n"
      "map_Kd second.png\n";
  EXPECT_EQ(find_diffuse_map(mtl, {"wood"}, "/data"), "/data/textures/wood grain.png");
  EXPECT_EQ(find_diffuse_map(mtl, {"stone # with a comment"}, "/data"), "");  // the comment is not in the name
  EXPECT_EQ(find_diffuse_map(mtl, {"stone"}, "/data"), "/abs/stone.jpg");     // absolute; the first map_Kd only
  EXPECT_EQ(find_diffuse_map(mtl, {"plain", "stone", "wood"}, "/data"), "/abs/stone.jpg");  // plain has none
  EXPECT_EQ(find_diffuse_map(mtl, {"plain"}, "/data"), "");
  EXPECT_EQ(find_diffuse_map(mtl, {"missing"}, "/data"), "");
  EXPECT_EQ(find_diffuse_map(mtl, {}, ""), "textures/wood grain.png");  // no used material: the first map
  EXPECT_EQ(find_diffuse_map("map_Kd orphan.png\n", {}, ""), "");       // before any newmtl: belongs to nothing
  EXPECT_EQ(find_diffuse_map("newmtl a\nMAP_KD -o 0.5 x.png\n", {"a"}, "d"), "d/x.png");
}

TEST(TextureImage, LoadsTheMeshTextureOrSaysWhyNot) {
  const std::string dir = temp_dir("mesh");
  Mesh m = cube_mesh();
  m.enable_texcoords();
  const uint32_t wood = m.add_material("wood");
  for (FaceId f : m.faces()) m.set_material(f, wood);
  write_png(dir + "/wood.png", solid(4, 4, 200, 100, 50));
  write_text(dir + "/m.mtl", "newmtl other\nmap_Kd other.png\nnewmtl wood\nmap_Kd wood.png\n");
  const std::string obj = dir + "/m.obj";  // only its folder matters

  MeshTexture t = load_mesh_texture(m, obj, "m.mtl");
  ASSERT_TRUE(t.image);
  EXPECT_EQ(t.image->width, 4);
  EXPECT_EQ(t.image->rgba[0], 200);
  EXPECT_EQ(t.image_path, dir + "/wood.png");
  EXPECT_NE(t.message.find("wood.png (4x4)"), std::string::npos) << t.message;

  t = load_mesh_texture(m, obj, "");
  EXPECT_FALSE(t.image);
  EXPECT_NE(t.message.find("no material library"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("checker"), std::string::npos) << t.message;

  t = load_mesh_texture(m, obj, "gone.mtl");
  EXPECT_FALSE(t.image);
  EXPECT_NE(t.message.find(dir + "/gone.mtl"), std::string::npos) << t.message;

  write_text(dir + "/nomap.mtl", "newmtl wood\nKd 1 0 0\n");
  t = load_mesh_texture(m, obj, "nomap.mtl");
  EXPECT_FALSE(t.image);
  EXPECT_NE(t.message.find(dir + "/nomap.mtl"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("map_Kd"), std::string::npos) << t.message;

  write_text(dir + "/missing.mtl", "newmtl wood\nmap_Kd nowhere.png\n");
  t = load_mesh_texture(m, obj, "missing.mtl");
  EXPECT_FALSE(t.image);
  EXPECT_EQ(t.image_path, dir + "/nowhere.png");
  EXPECT_NE(t.message.find(dir + "/nowhere.png"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("checker"), std::string::npos) << t.message;

  // Faces with only the default material: the library's first map.
  Mesh plain = cube_mesh();
  plain.enable_texcoords();
  write_png(dir + "/other.png", solid(2, 2, 0, 0, 255));
  t = load_mesh_texture(plain, obj, "m.mtl");
  ASSERT_TRUE(t.image);
  EXPECT_EQ(t.image_path, dir + "/other.png");
  // An image but no texture coordinates: said so.
  t = load_mesh_texture(cube_mesh(), obj, "m.mtl");
  EXPECT_NE(t.message.find("no texture coordinates"), std::string::npos) << t.message;
}

}  // namespace
}  // namespace topmod::testing
