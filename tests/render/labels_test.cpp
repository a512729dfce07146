// Element-number labels without a GL context: which elements get a label (in view, in
// front of the eye, not on the far side), nearest first, the cap, the numbers (ranks,
// not slots), the font and the quads.
#include "render/labels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "render/offscreen.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

Camera front_camera(const Mesh& m) {
  RenderOptions o;
  o.width = 200;
  o.height = 160;
  o.view = ViewPreset::Front;
  return offscreen_camera(m, o);
}

size_t count(const std::vector<Label>& ls, LabelKind k) {
  return size_t(std::count_if(ls.begin(), ls.end(), [&](const Label& l) { return l.kind == k; }));
}

TEST(Labels, CubeFromTheFrontShowsItsFrontSquare) {
  // Seen from +z (an orthographic view, as every axis preset) the front face (z = 1)
  // faces the eye, the four side faces are edge-on and the back face faces away: only
  // the front square's 4 vertices, 4 edges and 1 face are on the near side (the edges
  // along z are between two edge-on faces, the back ones between an edge-on face and
  // the back face).
  const Mesh m = cube_mesh();
  Camera cam = front_camera(m);
  ASSERT_TRUE(cam.orthographic);
  LabelOptions o;
  auto ls = layout_labels(m, cam, o);
  EXPECT_EQ(count(ls, LabelKind::Vertex), 4u);
  EXPECT_EQ(count(ls, LabelKind::Edge), 4u);
  EXPECT_EQ(count(ls, LabelKind::Face), 1u);
  // The face is the one whose vertices all have z = 1; its label sits on its centre,
  // which projects to the image centre.
  uint32_t front_rank = 0;
  for (FaceId f : m.faces()) {
    bool front = true;
    for (CornerId c : m.face_corners(f)) front = front && m.position(m.vertex(c)).z == 1;
    if (front) front_rank = rank_of(m, f);
  }
  for (const Label& l : ls) {
    if (l.kind == LabelKind::Face) {
      EXPECT_EQ(l.number, front_rank);
      EXPECT_NEAR(l.window.x, 100, 1e-6);
      EXPECT_NEAR(l.window.y, 80, 1e-6);
    }
    if (l.kind == LabelKind::Vertex) {
      EXPECT_EQ(m.position(vertex_by_rank(m, l.number)).z, 1);
    }
    if (l.kind == LabelKind::Edge) {
      const EdgeId e = edge_by_rank(m, l.number);
      EXPECT_EQ(m.position(m.edge_vertex(e, 0)).z, 1);
      EXPECT_EQ(m.position(m.edge_vertex(e, 1)).z, 1);
    }
  }
  // In perspective from the front the side faces are seen from their inside (the eye
  // is between their planes): the same 9 labels.
  cam.orthographic = false;
  ls = layout_labels(m, cam, o);
  EXPECT_EQ(ls.size(), 9u);
  EXPECT_EQ(count(ls, LabelKind::Face), 1u);
  // Without the far-side test every element is in view: 8 + 12 + 6.
  o.skip_back_facing = false;
  EXPECT_EQ(layout_labels(m, cam, o).size(), 26u);
  // Kinds left out are left out.
  o.vertices = o.edges = false;
  const auto faces_only = layout_labels(m, cam, o);
  EXPECT_EQ(faces_only.size(), 6u);
  EXPECT_EQ(count(faces_only, LabelKind::Face), 6u);
}

TEST(Labels, NearestFirstAndCapped) {
  const Mesh m = torus_mesh(12, 8);
  RenderOptions ro;
  ro.view = ViewPreset::Iso;
  const Camera cam = offscreen_camera(m, ro);
  LabelOptions o;
  o.skip_back_facing = false;
  const auto all = layout_labels(m, cam, o);
  ASSERT_EQ(all.size(), 96u + 192u + 96u);  // V, E, F of a 12 x 8 torus, all in view
  for (size_t i = 1; i < all.size(); ++i) EXPECT_LE(all[i - 1].distance, all[i].distance);
  o.max_labels = 50;
  const auto capped = layout_labels(m, cam, o);
  ASSERT_EQ(capped.size(), 50u);
  // The cap keeps exactly the 50 nearest, in the same order.
  for (size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(capped[i].kind, all[i].kind);
    EXPECT_EQ(capped[i].number, all[i].number);
  }
  o.max_labels = 0;
  EXPECT_TRUE(layout_labels(m, cam, o).empty());
}

TEST(Labels, BehindTheEyeAndOutsideTheViewAreLeftOut) {
  // Point-spheres on the z axis from z = -9.5 to 9.5, and two far off to the side.
  Mesh m;
  for (int i = 0; i < 20; ++i) m.create_vertex({0, 0, -9.5 + i});
  m.create_vertex({40, 0, -5});
  m.create_vertex({0, -40, -5});
  Camera cam;
  cam.width = 200;
  cam.height = 200;
  cam.target = {0, 0, -1};
  cam.distance = 1;  // the eye at the origin, looking down -z
  cam.scene_radius = 20;
  ASSERT_NEAR(cam.eye().z, 0, 1e-12);
  LabelOptions o;
  o.faces = false;  // point-sphere faces get none anyway
  const auto ls = layout_labels(m, cam, o);
  // In front: z = -0.5 .. -9.5, the first ten; the two side points are outside a 40
  // degree view at depth 5.
  ASSERT_EQ(ls.size(), 10u);
  std::set<uint32_t> numbers;
  for (const Label& l : ls) {
    numbers.insert(l.number);
    EXPECT_EQ(l.kind, LabelKind::Vertex);
    EXPECT_NEAR(l.window.x, 100, 1e-6);
    EXPECT_NEAR(l.window.y, 100, 1e-6);
    EXPECT_GT(l.window.z, 0);
    EXPECT_LT(l.window.z, 1);
  }
  EXPECT_EQ(numbers, (std::set<uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(ls.front().number, 9u);  // z = -0.5, the nearest
  // Point-sphere faces have no face label.
  o.faces = true;
  o.vertices = false;
  EXPECT_TRUE(layout_labels(m, cam, o).empty());
}

TEST(Labels, NumbersAreRanksNotSlots) {
  Mesh m = cube_mesh();
  // Deleting an edge merges two faces and frees a face slot: 5 faces, 11 edges left.
  m.delete_edge(m.edge(m.first_corner(FaceId(0))));
  ASSERT_VALID(m);
  ASSERT_EQ(m.num_faces(), 5u);
  LabelOptions o;
  o.skip_back_facing = false;
  const auto anchors = label_anchors(m, o);
  std::set<uint32_t> faces, edges, vertices;
  for (const LabelAnchor& a : anchors)
    (a.kind == LabelKind::Face ? faces : a.kind == LabelKind::Edge ? edges : vertices).insert(a.number);
  EXPECT_EQ(faces, (std::set<uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(edges.size(), 11u);
  EXPECT_EQ(*edges.rbegin(), 10u);
  EXPECT_EQ(vertices.size(), 8u);
  // Each face anchor is its face's centroid.
  for (const LabelAnchor& a : anchors) {
    if (a.kind != LabelKind::Face) continue;
    const FaceId f = face_by_rank(m, a.number);
    Vec3 c;
    for (CornerId k : m.face_corners(f)) c += m.position(m.vertex(k));
    c /= m.degree(f);
    EXPECT_NEAR(a.position.x, c.x, 1e-6);
    EXPECT_NEAR(a.position.y, c.y, 1e-6);
    EXPECT_NEAR(a.position.z, c.z, 1e-6);
  }
}

TEST(Labels, FontHasTheDigitsAndThreeLetters) {
  std::set<uint64_t> shapes;  // the 7 rows of 5 bits packed
  for (char c : std::string("0123456789vef")) {
    const uint8_t* rows = glyph_rows(c);
    ASSERT_NE(rows, nullptr) << c;
    uint64_t shape = 0;
    int ink = 0;
    for (int i = 0; i < kGlyphHeight; ++i) {
      EXPECT_LT(rows[i], 1 << kGlyphWidth);
      ink += __builtin_popcount(rows[i]);
      shape |= uint64_t(rows[i]) << (kGlyphWidth * i);
    }
    EXPECT_GE(ink, 7) << c;
    shapes.insert(shape);
  }
  EXPECT_EQ(shapes.size(), 13u);  // all different
  EXPECT_EQ(glyph_rows('x'), nullptr);
  EXPECT_EQ(glyph_rows(' '), nullptr);

  // The atlas holds each glyph, its rows bottom first, inside an empty border.
  const FontAtlas a = font_atlas();
  ASSERT_EQ(a.texels.size(), size_t(a.width) * a.height);
  EXPECT_EQ(a.height, kGlyphHeight + 2);
  const int cw = kGlyphWidth + 2;
  const std::string chars = "0123456789vef";
  for (int cell = 0; cell < 13; ++cell) {
    const uint8_t* rows = glyph_rows(chars[cell]);
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < cw; ++x) {
        const bool border = x == 0 || x == cw - 1 || y == 0 || y == a.height - 1;
        const int r = a.height - 2 - y, col = x - 1;  // glyph row (top first) and column
        const bool ink = !border && (rows[r] >> (kGlyphWidth - 1 - col)) & 1;
        EXPECT_EQ(a.texels[size_t(y) * a.width + cell * cw + x], ink ? 255 : 0) << chars[cell] << " " << x << "," << y;
      }
  }
}

TEST(Labels, TextAndQuads) {
  Label l{LabelKind::Edge, 307, {50.3, 40.8, 0.25}, 1.0};
  EXPECT_EQ(label_text(l, false), "307");
  EXPECT_EQ(label_text(l, true), "e307");
  // 3 glyphs of 5 with 2 gaps of 1: 17 font pixels wide, 7 high.
  EXPECT_EQ(label_size("307", 2), glm::ivec2(34, 14));
  EXPECT_EQ(label_size("", 2), glm::ivec2(0, 14));

  std::vector<float> q;
  LabelColors colors;
  label_quads({l}, 2, false, colors, q);
  // A background and three glyphs, two triangles (6 vertices of 9 floats) each.
  ASSERT_EQ(q.size(), 4u * 6 * 9);
  auto box = [&](int quad) {
    float x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int v = 0; v < 6; ++v) {
      const float* p = &q[size_t(quad * 6 + v) * 9];
      x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
      y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
      EXPECT_FLOAT_EQ(p[2], 0.25f);  // the label's depth
    }
    return glm::vec4(x0, y0, x1, y1);
  };
  // The text is 34 x 14 with its top-left at floor(50.3 - 17), floor(40.8 - 7): (33, 33);
  // the background reaches one font pixel (2 screen pixels) beyond.
  EXPECT_EQ(box(0), glm::vec4(31, 31, 69, 49));
  EXPECT_EQ(box(1), glm::vec4(33, 33, 43, 47));
  EXPECT_EQ(box(2), glm::vec4(45, 33, 55, 47));
  EXPECT_EQ(box(3), glm::vec4(57, 33, 67, 47));
  // Glyphs in the edge colour, opaque; the background in its colour.
  const float* g = &q[size_t(6) * 9];
  EXPECT_EQ(glm::vec4(g[5], g[6], g[7], g[8]), glm::vec4(colors.edge, 1.0f));
  EXPECT_EQ(glm::vec4(q[5], q[6], q[7], q[8]), colors.background);
  // The glyph '3' samples its own atlas cell: u from (3 * 7 + 1) / atlas width.
  const float aw = float(font_atlas().width);
  float u_lo = 1e9;
  for (int v = 0; v < 6; ++v) u_lo = std::min(u_lo, q[size_t(6 + v) * 9 + 3]);
  EXPECT_FLOAT_EQ(u_lo, (3 * 7 + 1) / aw);
}

}  // namespace
}  // namespace topmod::testing
