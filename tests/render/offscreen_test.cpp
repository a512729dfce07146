// Off-screen renders checked by what must be true of them, not by pixel-exact goldens:
// the silhouette of the cube seen from the front is its projected square, the face
// colour is there inside and the background outside, wireframe pixels lie on edges,
// the highlight colours the selected face, a PNG comes out.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "render/offscreen.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

RenderOptions front_options(ShadeMode mode) {
  RenderOptions o;
  o.width = 200;
  o.height = 160;
  o.view = ViewPreset::Front;
  o.style.mode = mode;
  return o;
}

bool is_background(const Image& img, int x, int y, const RenderStyle& s) {
  const uint8_t* p = img.pixel(x, y);
  auto near = [](uint8_t a, float b) { return std::abs(int(a) - int(std::lround(b * 255))) <= 2; };
  return near(p[0], s.background.x) && near(p[1], s.background.y) && near(p[2], s.background.z);
}

TEST(Offscreen, FrontViewOfTheCubeHasASquareSilhouette) {
  Mesh m = cube_mesh();
  RenderOptions o = front_options(ShadeMode::Flat);
  Image img = render_image(m, o);
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 160);
  // Where the camera puts the front square.
  Camera cam = offscreen_camera(m, o);
  const glm::dvec3 lo = cam.project({-1, 1, 1}), hi = cam.project({1, -1, 1});  // top-left, bottom-right
  ASSERT_LT(lo.x, hi.x);
  ASSERT_LT(lo.y, hi.y);
  int inside = 0, outside = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const bool in = cx > lo.x + 2 && cx < hi.x - 2 && cy > lo.y + 2 && cy < hi.y - 2;
      const bool out = cx < lo.x - 2 || cx > hi.x + 2 || cy < lo.y - 2 || cy > hi.y + 2;
      if (in) {
        EXPECT_FALSE(is_background(img, x, y, o.style)) << x << "," << y;
        ++inside;
      } else if (out) {
        EXPECT_TRUE(is_background(img, x, y, o.style)) << x << "," << y;
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 5000);
  // The centre is lit face colour: grey, brighter than the background.
  const uint8_t* c = img.pixel(100, 80);
  EXPECT_GT(c[0], 120);
  EXPECT_LT(std::abs(int(c[0]) - int(c[2])), 40);
}

TEST(Offscreen, WireframeDrawsEdgesAndLeavesFacesEmpty) {
  Mesh m = cube_mesh();
  RenderOptions o = front_options(ShadeMode::Wire);
  Image img = render_image(m, o);
  Camera cam = offscreen_camera(m, o);
  // The middle of the face is empty: no edge passes there in a front view.
  EXPECT_TRUE(is_background(img, 100, 80, o.style));
  // Along the top edge (y = 1), some pixel within one pixel of it is much brighter than
  // the background (multisampling may spread a line over two pixel rows).
  for (double x : {-0.5, 0.0, 0.5}) {
    const glm::dvec3 e = cam.project({x, 1, 1});
    int brightest = 0;
    for (int dy = -1; dy <= 1; ++dy) brightest = std::max(brightest, int(img.pixel(int(e.x), int(e.y) + dy)[1]));
    EXPECT_GT(brightest, int(o.style.background.y * 255) + 60) << x;
  }
}

TEST(Offscreen, SelectedFaceIsDrawnInTheSelectionColour) {
  Mesh m = cube_mesh();
  RenderOptions o = front_options(ShadeMode::Smooth);
  Highlight h;
  h.faces = {FaceId(4)};  // the front face
  Image img = render_image(m, o, &h);
  const uint8_t* c = img.pixel(100, 80);
  // Orange: red well above blue.
  EXPECT_GT(int(c[0]), int(c[2]) + 60);
  Image plain = render_image(m, o);
  const uint8_t* p = plain.pixel(100, 80);
  EXPECT_LT(std::abs(int(p[0]) - int(p[2])), 40);
}

TEST(Offscreen, SmoothAndFlatDifferOnACurvedSurface) {
  Mesh m = torus_mesh(12, 8);
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.view = ViewPreset::Iso;
  o.style.show_edges = false;
  o.style.mode = ShadeMode::Flat;
  Image flat = render_image(m, o);
  o.style.mode = ShadeMode::Smooth;
  Image smooth = render_image(m, o);
  size_t differ = 0, drawn = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      if (!is_background(smooth, x, y, o.style)) ++drawn;
      if (std::abs(int(flat.pixel(x, y)[0]) - int(smooth.pixel(x, y)[0])) > 6) ++differ;
    }
  EXPECT_GT(drawn, 3000u);
  EXPECT_GT(differ, 200u);
}

TEST(Offscreen, WritesAPngFile) {
  const std::string path = ::testing::TempDir() + "/topmod_render_test.png";
  render_to_png(cube_mesh(), front_options(ShadeMode::Smooth), path);
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  ASSERT_TRUE(in.good());
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::remove(path.c_str());
  EXPECT_THROW(render_to_png(cube_mesh(), front_options(ShadeMode::Smooth), "/nonexistent-dir/x.png"), IoError);
}

TEST(Offscreen, ParsesImageSizes) {
  int w = 0, h = 0;
  EXPECT_TRUE(parse_image_size("640x480", &w, &h));
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_FALSE(parse_image_size("640", &w, &h));
  EXPECT_FALSE(parse_image_size("0x10", &w, &h));
  EXPECT_FALSE(parse_image_size("10x", &w, &h));
}

}  // namespace
}  // namespace topmod::testing
