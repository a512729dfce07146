// Off-screen renders of the three display features: textured mode sampling the mesh's
// image (and the checker without one), concave faces drawn without their notches, and
// element-number labels. Checked by colours at places the camera math predicts.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/draw_data.h"
#include "render/offscreen.h"
#include "render/texture_image.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

RenderOptions front(ShadeMode mode) {
  RenderOptions o;
  o.width = 200;
  o.height = 160;
  o.view = ViewPreset::Front;
  o.style.mode = mode;
  o.style.show_edges = false;
  return o;
}

bool is_background(const RgbaImage& img, int x, int y, const RenderStyle& s) {
  const uint8_t* p = img.pixel(x, y);
  auto near = [](uint8_t a, float b) { return std::abs(int(a) - int(std::lround(b * 255))) <= 3; };
  return near(p[0], s.background.x) && near(p[1], s.background.y) && near(p[2], s.background.z);
}

// The cube with texture coordinates (0,0) (1,0) (1,1) (0,1) on every face's corners in
// order. Its front face (z = 1) is {7, 4, 0, 3}: (0,0) at the bottom left, u to the
// right, v up.
Mesh textured_cube() {
  Mesh m = cube_mesh();
  m.enable_texcoords();
  const Vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (FaceId f : m.faces()) {
    int k = 0;
    for (CornerId c : m.face_corners(f)) m.set_texcoord(c, uv[k++ % 4]);
  }
  return m;
}

// The pixel showing texture coordinate (u, v) of the front face.
glm::ivec2 front_pixel(const Camera& cam, double u, double v) {
  const glm::dvec3 p = cam.project({-1 + 2 * u, -1 + 2 * v, 1});
  return {int(p.x), int(p.y)};
}

// Whether the pixel is the colour c as the face shader lights it: base * (0.22 +
// diffuse) + specular, one factor k on every channel plus one grey offset s. (k, s) are
// fitted by least squares; the colour is right when the fit leaves almost nothing.
void expect_shade_of(const uint8_t* p, const glm::vec3& c, const char* what) {
  const glm::vec3 q(p[0], p[1], p[2]);
  const float n = 3, sc = c.r + c.g + c.b, scc = glm::dot(c, c), sq = q.r + q.g + q.b, sqc = glm::dot(q, c);
  const float det = scc * n - sc * sc;
  const float k = (sqc * n - sc * sq) / det, s = (scc * sq - sc * sqc) / det;
  EXPECT_GT(k, 0.5f) << what;
  EXPECT_LT(k, 1.5f) << what;
  EXPECT_GT(s, -4.0f) << what;
  EXPECT_LT(s, 70.0f) << what;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(q[i], k * c[i] + s, 6.0f) << what << " channel " << i;
}

TEST(DisplayFeatures, TexturedModeSamplesTheMaterialImage) {
  // A 64 x 64 image of four quadrants, written as PNG and found through an .mtl the way a
  // mesh read from OBJ finds it. Its top rows are v = 1 (OBJ's convention).
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "topmod_display_tex";
  std::filesystem::create_directories(dir);
  const glm::vec3 tl(200, 40, 40), tr(40, 180, 40), bl(40, 60, 200), br(190, 170, 30);
  RgbaImage img;
  img.width = img.height = 64;
  img.rgba.resize(64 * 64 * 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec3& c = y < 32 ? (x < 32 ? tl : tr) : (x < 32 ? bl : br);
      uint8_t* p = &img.rgba[size_t(y * 64 + x) * 4];
      p[0] = uint8_t(c.r), p[1] = uint8_t(c.g), p[2] = uint8_t(c.b), p[3] = 255;
    }
  write_png((dir / "quads.png").string(), img);
  {
    std::FILE* f = std::fopen((dir / "cube.mtl").string().c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs("newmtl skin\nmap_Kd quads.png\n", f);
    std::fclose(f);
  }
  Mesh m = textured_cube();
  const MeshTexture tex = load_mesh_texture(m, (dir / "cube.obj").string(), "cube.mtl");
  ASSERT_TRUE(tex.image) << tex.message;

  RenderOptions o = front(ShadeMode::Textured);
  o.style.texture = tex.image;
  const RgbaImage shot = render_image(m, o);
  const Camera cam = offscreen_camera(m, o);
  const struct {
    double u, v;
    glm::vec3 c;
    const char* what;
  } samples[] = {{0.25, 0.75, tl, "top left"},
                 {0.75, 0.75, tr, "top right"},
                 {0.25, 0.25, bl, "bottom left"},
                 {0.75, 0.25, br, "bottom right"}};
  for (const auto& s : samples) {
    const glm::ivec2 px = front_pixel(cam, s.u, s.v);
    expect_shade_of(shot.pixel(px.x, px.y), s.c, s.what);
  }

  // Without an image the same mode shows the checker: 8 x 8 cells, every other one
  // darkened to 0.55 of the face colour.
  o.style.texture = nullptr;
  const RgbaImage checker = render_image(m, o);
  const glm::ivec2 a = front_pixel(cam, 0.5 / 8, 0.5 / 8), b = front_pixel(cam, 1.5 / 8, 0.5 / 8);
  const double spec = 3.3;
  const double ratio = (checker.pixel(b.x, b.y)[0] - spec) / (checker.pixel(a.x, a.y)[0] - spec);
  EXPECT_NEAR(ratio, 0.55, 0.04);
  // And greyish like the face colour, not the image's colours.
  const uint8_t* p = checker.pixel(a.x, a.y);
  EXPECT_LT(std::abs(int(p[0]) - int(p[2])), 30);
}

// An L-shaped prism facing +z whose L faces start at the far corner (2, 0): the fan from
// there covers the notch x, y in (1, 2).
Mesh l_prism() {
  const std::vector<std::pair<double, double>> l = {{2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}};
  std::vector<Vec3> pos;
  for (auto [x, y] : l) pos.push_back({x, y, 0.5});
  for (auto [x, y] : l) pos.push_back({x, y, -0.5});
  std::vector<std::vector<uint32_t>> faces = {{0, 1, 2, 3, 4, 5}, {11, 10, 9, 8, 7, 6}};
  for (uint32_t i = 0; i < 6; ++i) faces.push_back({i, 6 + i, 6 + (i + 1) % 6, (i + 1) % 6});
  return make_mesh(pos, faces);
}

TEST(DisplayFeatures, ConcaveFaceLeavesItsNotchEmpty) {
  Mesh m = l_prism();
  ASSERT_VALID(m);
  // The front L starts at (2, 0): drawn as a fan it would fill the notch.
  bool found = false;
  for (FaceId f : m.faces())
    if (m.degree(f) == 6 && m.position(m.vertex(m.first_corner(f))).z == 0.5) {
      EXPECT_EQ(m.position(m.vertex(m.first_corner(f))), Vec3(2, 0, 0.5));
      found = true;
    }
  ASSERT_TRUE(found);
  for (ShadeMode mode : {ShadeMode::Flat, ShadeMode::Smooth}) {
    RenderOptions o = front(mode);
    const RgbaImage img = render_image(m, o);
    const Camera cam = offscreen_camera(m, o);
    int notch = 0, arms = 0;
    for (double x = 1.1; x < 1.95; x += 0.1)
      for (double y = 1.1; y < 1.95; y += 0.1) {
        const glm::dvec3 p = cam.project({x, y, 0.5});
        EXPECT_TRUE(is_background(img, int(p.x), int(p.y), o.style)) << x << "," << y;
        ++notch;
        // The arms, mirrored: (x - 1, y) and (x, y - 1) are inside the L.
        for (const glm::dvec3& q : {glm::dvec3(x - 1, y, 0.5), glm::dvec3(x, y - 1, 0.5)}) {
          const glm::dvec3 r = cam.project(q);
          EXPECT_FALSE(is_background(img, int(r.x), int(r.y), o.style)) << q.x << "," << q.y;
          ++arms;
        }
      }
    EXPECT_EQ(notch, 81);
    EXPECT_EQ(arms, 162);
  }
}

TEST(DisplayFeatures, DraggingAVertexReTriangulatesItsFaces) {
  // A flat 2 x 1 grid of quads; moving the middle bottom vertex up inside the left quad
  // makes it a dart whose reflex corner is its second: the fan from its first corner
  // would draw a triangle wound backwards. The incremental arrays must equal a fresh
  // build's.
  // The back is one hexagon, so the mesh is closed: V 6, E 7, F 3.
  Mesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}},
                     {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 5, 2, 1, 0}});
  ASSERT_VALID(m);
  MeshDrawData d;
  d.update(m);
  d.take_changes();
  const auto before = d.triangles();
  ASSERT_EQ(m.vertex(m.first_corner(FaceId(0))), VertexId(0));
  m.set_position(VertexId(1), {0.2, 0.3, 0});  // the left quad concave at vertex 1
  d.update(m);
  MeshDrawData fresh;
  fresh.update(m);
  EXPECT_EQ(d.triangles(), fresh.triangles());
  EXPECT_NE(d.triangles(), before);
  std::multiset<std::array<uint32_t, 3>> a, b;
  for (size_t i = 0; i < d.draw_triangles().size(); i += 3)
    a.insert({d.draw_triangles()[i], d.draw_triangles()[i + 1], d.draw_triangles()[i + 2]});
  for (size_t i = 0; i < fresh.draw_triangles().size(); i += 3)
    b.insert({fresh.draw_triangles()[i], fresh.draw_triangles()[i + 1], fresh.draw_triangles()[i + 2]});
  EXPECT_EQ(a, b);
  // Every triangle stored at a face's slots is wound like the face: +z for the quads,
  // -z for the hexagon behind (the fan of the dart would wind one backwards).
  const auto& t = d.triangles();
  const auto& v = d.vertices();
  for (FaceId f : m.faces()) {
    double wz = 0;  // the face's Newell normal, z
    for (CornerId c : m.face_corners(f)) {
      const Vec3 &p = m.position(m.vertex(c)), &q = m.position(m.vertex(m.next(c)));
      wz += (p.x - q.x) * (p.y + q.y);
    }
    int drawn = 0;
    for (CornerId c : m.face_corners(f)) {
      const size_t i = 3 * size_t(c.idx);
      if (t[i] == t[i + 1] && t[i + 1] == t[i + 2]) continue;
      ++drawn;
      const float* p0 = v[t[i]].position;
      const float* p1 = v[t[i + 1]].position;
      const float* p2 = v[t[i + 2]].position;
      const float z = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
      EXPECT_GT(z * wz, 0) << "face " << f.idx << " slot " << c.idx;
    }
    EXPECT_EQ(drawn, int(m.degree(f)) - 2);
  }
}

TEST(DisplayFeatures, ElementIdsAreDrawnAsLabels) {
  Mesh m = cube_mesh();
  RenderOptions o = front(ShadeMode::Flat);
  const RgbaImage off = render_image(m, o);
  o.style.show_ids = true;
  const RgbaImage on = render_image(m, o);
  const glm::vec3 fc = o.style.id_colors.face * 255.0f, vc = o.style.id_colors.vertex * 255.0f;
  auto is = [](const uint8_t* p, const glm::vec3& c) {
    return std::abs(p[0] - c.r) <= 4 && std::abs(p[1] - c.g) <= 4 && std::abs(p[2] - c.b) <= 4;
  };
  auto count_near = [&](const RgbaImage& img, glm::ivec2 at, int r, const glm::vec3& c) {
    int n = 0;
    for (int y = std::max(0, at.y - r); y < std::min(img.height, at.y + r); ++y)
      for (int x = std::max(0, at.x - r); x < std::min(img.width, at.x + r); ++x) n += is(img.pixel(x, y), c);
    return n;
  };
  // The front face's number (a one-digit rank) at its centre, the image centre: a glyph
  // of 5 x 7 font pixels, 2 x 2 screen pixels each, has at least 7 ink pixels.
  EXPECT_GE(count_near(on, {100, 80}, 12, fc), 7 * 4);
  EXPECT_EQ(count_near(off, {100, 80}, 12, fc), 0);
  // A vertex label at the front top-left corner.
  const glm::dvec3 v = offscreen_camera(m, o).project({-1, 1, 1});
  EXPECT_GE(count_near(on, {int(v.x), int(v.y)}, 12, vc), 7 * 4);
  EXPECT_EQ(count_near(off, {int(v.x), int(v.y)}, 12, vc), 0);
  // Faces only: no vertex label there any more.
  o.style.show_vertex_ids = o.style.show_edge_ids = false;
  const RgbaImage faces = render_image(m, o);
  EXPECT_GE(count_near(faces, {100, 80}, 12, fc), 7 * 4);
  EXPECT_EQ(count_near(faces, {int(v.x), int(v.y)}, 12, vc), 0);
}

}  // namespace
}  // namespace topmod::testing
