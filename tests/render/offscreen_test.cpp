// Off-screen renders checked by what must be true of them, not by pixel-exact goldens:
// the silhouette of the cube seen from the front is its projected square, the face
// colour is there inside and the background outside, wireframe pixels lie on edges,
// the highlight colours the selected face, a PNG comes out.
#include "render/offscreen.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>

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

bool is_background(const RgbaImage& img, int x, int y, const RenderStyle& s) {
  const uint8_t* p = img.pixel(x, y);
  auto near = [](uint8_t a, float b) { return std::abs(int(a) - int(std::lround(b * 255))) <= 2; };
  return near(p[0], s.background.x) && near(p[1], s.background.y) && near(p[2], s.background.z);
}

TEST(Offscreen, FrontViewOfTheCubeHasASquareSilhouette) {
  Mesh m = cube_mesh();
  RenderOptions o = front_options(ShadeMode::Flat);
  RgbaImage img = render_image(m, o);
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
  RgbaImage img = render_image(m, o);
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
  RgbaImage img = render_image(m, o, &h);
  const uint8_t* c = img.pixel(100, 80);
  // Orange: red well above blue.
  EXPECT_GT(int(c[0]), int(c[2]) + 60);
  RgbaImage plain = render_image(m, o);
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
  RgbaImage flat = render_image(m, o);
  o.style.mode = ShadeMode::Smooth;
  RgbaImage smooth = render_image(m, o);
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

// Draws one frame of `kind` with a fresh renderer into a single-sample framebuffer.
RgbaImage draw_frame(const Mesh& m, const Camera& cam, const RenderStyle& style, FrameKind kind,
                     const Highlight* h = nullptr) {
  OffscreenContext ctx(cam.width, cam.height, 1);
  ctx.bind();
  Renderer r;
  std::string err;
  if (!r.init(&err)) throw Error(err);
  r.set_style(style);
  r.sync(m);
  if (h) {
    r.set_highlight(m, *h);
    r.sync(m);
  }
  r.draw(cam, kind);
  RgbaImage img = ctx.read();
  r.release();
  return img;
}

bool near_color(const uint8_t* p, const glm::vec3& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int(std::lround(c[k] * 255))) > tol) return false;
  return true;
}

size_t count_color(const RgbaImage& img, const glm::vec3& c, int tol) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += near_color(img.pixel(x, y), c, tol) ? 1 : 0;
  return n;
}

Camera iso_camera(const Mesh& m) {
  RenderOptions o;
  o.width = 240;
  o.height = 180;
  o.view = ViewPreset::Iso;
  return offscreen_camera(m, o);
}

TEST(OffscreenFrames, AnInteractiveFrameIsTheFacesOnlyFrame) {
  // A closed, embedded torus seen from outside: the first face along any ray from the
  // eye is a front face, so culling the back faces changes no pixel; the interactive
  // frame also leaves the edges out, so it equals a full frame without edges.
  Mesh m = torus_mesh(16, 10, 2.0, 0.75);
  const Camera cam = iso_camera(m);
  RenderStyle style;               // edges on, culling while moving
  style.moving_resolution = 1.0f;  // full resolution: the reduced one is tested below
  RenderStyle no_edges = style;
  no_edges.show_edges = false;
  no_edges.cull = CullMode::Never;
  const RgbaImage full = draw_frame(m, cam, style, FrameKind::Full);
  const RgbaImage moving = draw_frame(m, cam, style, FrameKind::Interactive);
  const RgbaImage faces = draw_frame(m, cam, no_edges, FrameKind::Full);
  ASSERT_EQ(moving.rgba.size(), faces.rgba.size());
  size_t differ = 0;
  for (size_t i = 0; i < faces.rgba.size(); i += 4)
    differ += std::memcmp(&moving.rgba[i], &faces.rgba[i], 3) != 0 ? 1 : 0;
  EXPECT_LE(differ, 3u);  // at most a pixel centre exactly on a silhouette edge
  // The full frame has edge-coloured pixels; the interactive one none.
  EXPECT_GT(count_color(full, style.edge_color, 8), 500u);
  EXPECT_EQ(count_color(moving, style.edge_color, 8), 0u);
}

TEST(OffscreenFrames, AReducedResolutionInteractiveFrameCoversTheSameSilhouette) {
  // Drawn at half the size and scaled up: the same silhouette to within the coarser
  // pixels along it, but not the same pixels (else nothing was scaled).
  Mesh m = torus_mesh(16, 10, 2.0, 0.75);
  const Camera cam = iso_camera(m);
  RenderStyle style;
  style.moving_resolution = 0.5f;
  RenderStyle no_edges = style;
  no_edges.show_edges = false;
  const RgbaImage moving = draw_frame(m, cam, style, FrameKind::Interactive);
  const RgbaImage faces = draw_frame(m, cam, no_edges, FrameKind::Full);
  size_t drawn = 0, silhouette_moved = 0, colour_differs = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const bool a = !is_background(moving, x, y, style), b = !is_background(faces, x, y, style);
      drawn += b ? 1 : 0;
      silhouette_moved += a != b ? 1 : 0;
      const uint8_t *p = moving.pixel(x, y), *q = faces.pixel(x, y);
      colour_differs += std::abs(int(p[0]) - int(q[0])) > 2 ? 1 : 0;
    }
  // The outline: drawn pixels of the full-size frame next to a background pixel. A pixel
  // of the half-size frame spans two of the full one, so the outline moves by at most
  // about two pixels: at most twice the outline's pixels change sides.
  size_t outline = 0;
  for (int y = 1; y + 1 < cam.height; ++y)
    for (int x = 1; x + 1 < cam.width; ++x) {
      if (is_background(faces, x, y, style)) continue;
      const bool edge = is_background(faces, x - 1, y, style) || is_background(faces, x + 1, y, style) ||
                        is_background(faces, x, y - 1, style) || is_background(faces, x, y + 1, style);
      outline += edge ? 1 : 0;
    }
  EXPECT_GT(drawn, 3000u);
  EXPECT_GT(outline, 200u);
  EXPECT_GT(silhouette_moved, 0u);
  EXPECT_LE(silhouette_moved, 2 * outline);
  EXPECT_GT(colour_differs, 100u);
}

TEST(OffscreenFrames, InteractiveFramesKeepTheSelectedEdges) {
  Mesh m = cube_mesh();
  RenderOptions o = front_options(ShadeMode::Flat);
  const Camera cam = offscreen_camera(m, o);
  Highlight h;
  // The front face's top edge, between vertices 0 (1,1,1) and 3 (-1,1,1).
  for (EdgeId e : m.edges()) {
    const VertexId a = m.edge_vertex(e, 0), b = m.edge_vertex(e, 1);
    if ((a == VertexId(0) && b == VertexId(3)) || (a == VertexId(3) && b == VertexId(0))) h.edges.push_back(e);
  }
  ASSERT_EQ(h.edges.size(), 1u);
  RenderStyle style;
  style.moving_resolution = 1.0f;
  const RgbaImage moving = draw_frame(m, cam, style, FrameKind::Interactive, &h);
  const RgbaImage plain = draw_frame(m, cam, style, FrameKind::Interactive);
  const size_t selected = count_color(moving, style.selected_color, 10);
  // Along the edge's projected length: well over half its pixels.
  const double len = cam.project({1, 1, 1}).x - cam.project({-1, 1, 1}).x;
  EXPECT_GT(double(selected), 0.6 * len);
  EXPECT_EQ(count_color(plain, style.selected_color, 10), 0u);
}

TEST(OffscreenFrames, CullingHidesTheInsideSoFullFramesDoNotCullByDefault) {
  // The eye inside the cube: every face it sees is a back face, drawn in the back colour
  // by a full frame, culled away when culling is forced on.
  Mesh m = cube_mesh();
  Camera cam;
  cam.width = 160;
  cam.height = 120;
  cam.scene_radius = 2.0;
  cam.distance = 0.3;  // the eye at (0, 0, 0.3), looking at the face z = -1 from inside
  RenderStyle style;
  style.show_edges = false;
  const RgbaImage full = draw_frame(m, cam, style, FrameKind::Full);
  const uint8_t* c = full.pixel(80, 60);
  EXPECT_GT(int(c[0]), int(c[2]) + 20);  // the reddish back colour
  EXPECT_FALSE(is_background(full, 80, 60, style));
  style.cull = CullMode::Always;
  const RgbaImage culled = draw_frame(m, cam, style, FrameKind::Full);
  EXPECT_TRUE(is_background(culled, 80, 60, style));
  // While moving, the default culls too: the inside view is one that culling changes.
  style.cull = CullMode::WhileMoving;
  style.moving_resolution = 1.0f;
  EXPECT_TRUE(is_background(draw_frame(m, cam, style, FrameKind::Interactive), 80, 60, style));
  EXPECT_FALSE(is_background(draw_frame(m, cam, style, FrameKind::Full), 80, 60, style));
}

// ID labels: moving frames keep them on a small mesh and leave them out on a big one
// (over 200k anchors), whose layout would cost milliseconds on every camera change.
TEST(OffscreenFrames, MovingFramesDropIdLabelsOnlyOnBigMeshes) {
  RenderStyle style;
  style.show_ids = true;
  style.moving_resolution = 1.0f;
  const LabelColors ink = style.id_colors;
  auto label_pixels = [&](const RgbaImage& img) {
    return count_color(img, ink.vertex, 4) + count_color(img, ink.edge, 4) + count_color(img, ink.face, 4);
  };
  const Mesh small = torus_mesh(16, 10, 2.0, 0.75);  // V + E + F = 640 anchors
  const Camera small_cam = iso_camera(small);
  EXPECT_GT(label_pixels(draw_frame(small, small_cam, style, FrameKind::Full)), 100u);
  EXPECT_GT(label_pixels(draw_frame(small, small_cam, style, FrameKind::Interactive)), 100u);
  const Mesh big = torus_mesh(300, 200, 2.0, 0.75);  // 60,000 faces: 240,000 anchors
  const Camera big_cam = iso_camera(big);
  EXPECT_GT(label_pixels(draw_frame(big, big_cam, style, FrameKind::Full)), 100u);
  EXPECT_EQ(label_pixels(draw_frame(big, big_cam, style, FrameKind::Interactive)), 0u);
}

}  // namespace
}  // namespace topmod::testing
