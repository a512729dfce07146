// The triangulation of a polygon (dlfl/geometry.h) that drawing, picking and export
// share: d-2 triangles, each of three distinct points, that cover a simple polygon
// exactly once and nothing outside it (checked on a grid of sample points against a
// crossing-number point-in-polygon test), the fan kept for convex polygons, and no crash
// on polygons that are not simple.
#include "dlfl/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

using Tris = std::vector<LocalTriangle>;

std::vector<Vec3> xy(const std::vector<std::pair<double, double>>& pts) {
  std::vector<Vec3> out;
  for (auto [x, y] : pts) out.push_back({x, y, 0});
  return out;
}

double area2(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool in_polygon(const std::vector<Vec3>& p, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y > y) != (p[j].y > y) && x < (p[j].x - p[i].x) * (y - p[i].y) / (p[j].y - p[i].y) + p[i].x) in = !in;
  return in;
}

// Distance from (x, y) to the polygon's boundary.
double to_boundary(const std::vector<Vec3>& p, double x, double y) {
  double best = 1e300;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const double dx = p[i].x - p[j].x, dy = p[i].y - p[j].y, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((x - p[j].x) * dx + (y - p[j].y) * dy) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(x - p[j].x - t * dx, y - p[j].y - t * dy));
  }
  return best;
}

bool in_triangle_strict(const Vec3& a, const Vec3& b, const Vec3& c, double x, double y) {
  const Vec3 p{x, y, 0};
  const double s = area2(a, b, c) >= 0 ? 1 : -1;
  return s * area2(a, b, p) > 0 && s * area2(b, c, p) > 0 && s * area2(c, a, p) > 0;
}

// Checks `t` is a triangulation of the simple polygon `p` (in the xy plane).
void expect_triangulates(const std::vector<Vec3>& p, const Tris& t) {
  const size_t d = p.size();
  ASSERT_EQ(t.size(), d - 2);
  double poly_area = 0;
  for (size_t i = 0, j = d - 1; i < d; j = i++) poly_area += p[j].x * p[i].y - p[i].x * p[j].y;
  double sum = 0;
  for (const auto& tr : t) {
    ASSERT_LT(tr[0], d);
    ASSERT_LT(tr[1], d);
    ASSERT_LT(tr[2], d);
    EXPECT_TRUE(tr[0] != tr[1] && tr[1] != tr[2] && tr[0] != tr[2]);
    const double a = area2(p[tr[0]], p[tr[1]], p[tr[2]]);
    // Wound like the polygon (a zero-area triangle at a straight corner is allowed).
    EXPECT_GE(a * (poly_area > 0 ? 1 : -1), -1e-12);
    sum += a;
  }
  EXPECT_NEAR(sum, poly_area, 1e-9 * std::abs(poly_area));
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const Vec3& q : p) {
    lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x);
    lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
  }
  const double margin = 1e-3 * std::max(hi_x - lo_x, hi_y - lo_y);
  int inside = 0;
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 60; ++j) {
      const double x = lo_x + (hi_x - lo_x) * (i + 0.37) / 61.0, y = lo_y + (hi_y - lo_y) * (j + 0.53) / 61.0;
      if (to_boundary(p, x, y) < margin) continue;
      int covering = 0;
      for (const auto& tr : t) covering += in_triangle_strict(p[tr[0]], p[tr[1]], p[tr[2]], x, y) ? 1 : 0;
      const bool in = in_polygon(p, x, y);
      EXPECT_EQ(covering, in ? 1 : 0) << "sample " << x << "," << y;
      inside += in;
    }
  EXPECT_GT(inside, 100);
}

Tris fan_of(size_t d) {
  Tris t;
  for (uint32_t i = 1; i + 1 < d; ++i) t.push_back({0, i, i + 1});
  return t;
}

// The L (reflex corner at (1, 1)) listed from the far corner (2, 0), whose fan covers
// the notch: the triangle (p0, p4, p5) = ((2,0), (1,2), (0,2)) contains (1.2, 1.6).
std::vector<Vec3> l_hexagon() { return xy({{2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}}); }

TEST(FaceTriangulation, LShapedHexagonIsEarClippedAndLeavesTheNotchEmpty) {
  const auto p = l_hexagon();
  EXPECT_FALSE(polygon_is_convex(p, newell_normal(p)));
  // The fan would be wrong: a notch point is inside its triangle (p0, p3, p4).
  const Tris fan = fan_of(p.size());
  bool fan_covers_notch = false;
  for (const auto& tr : fan) fan_covers_notch |= in_triangle_strict(p[tr[0]], p[tr[1]], p[tr[2]], 1.2, 1.2);
  ASSERT_TRUE(fan_covers_notch);
  Tris t;
  triangulate_polygon(p, t);
  expect_triangulates(p, t);
  for (const auto& tr : t) EXPECT_FALSE(in_triangle_strict(p[tr[0]], p[tr[1]], p[tr[2]], 1.5, 1.5));
}

TEST(FaceTriangulation, StarIsTriangulated) {
  std::vector<Vec3> p;
  for (int i = 0; i < 10; ++i) {
    const double a = std::numbers::pi * i / 5, r = i % 2 ? 0.4 : 1.0;
    p.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  EXPECT_FALSE(polygon_is_convex(p, newell_normal(p)));
  Tris t;
  triangulate_polygon(p, t);
  expect_triangulates(p, t);
}

TEST(FaceTriangulation, ConvexPolygonKeepsTheFan) {
  std::vector<Vec3> p;
  for (int i = 0; i < 7; ++i)
    p.push_back({std::cos(2 * std::numbers::pi * i / 7), std::sin(2 * std::numbers::pi * i / 7), 0});
  EXPECT_TRUE(polygon_is_convex(p, newell_normal(p)));
  Tris t;
  triangulate_polygon(p, t);
  EXPECT_EQ(t, fan_of(7));
  expect_triangulates(p, t);
  // A triangle and a convex quad are fans too.
  triangulate_polygon(xy({{0, 0}, {1, 0}, {0, 1}}), t);
  EXPECT_EQ(t, fan_of(3));
  triangulate_polygon(xy({{0, 0}, {1, 0}, {1.2, 1}, {0, 0.8}}), t);
  EXPECT_EQ(t, fan_of(4));
}

TEST(FaceTriangulation, ConcaveQuadIsClippedAtItsReflexCorner) {
  // A dart whose reflex corner is p1 = (0.5, 0.3): the fan from p0 draws (p0, p2, p3),
  // which covers the notch below p1; the only triangulation uses the diagonal p1-p3.
  const auto p = xy({{1, 0}, {0.5, 0.3}, {0, 0}, {0.5, 1}});
  Tris t;
  triangulate_polygon(p, t);
  expect_triangulates(p, t);
  EXPECT_NE(t, fan_of(4));
}

TEST(FaceTriangulation, CollinearPoints) {
  // A square with extra points on its sides: convex, the fan, a correct cover.
  const auto sq = xy({{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0.25, 1}, {0, 1}, {0, 0.5}});
  EXPECT_TRUE(polygon_is_convex(sq, newell_normal(sq)));
  Tris t;
  triangulate_polygon(sq, t);
  EXPECT_EQ(t, fan_of(sq.size()));
  expect_triangulates(sq, t);
  // A concave L with points along its long sides and one just past the reflex corner.
  const auto l = xy({{2, 0}, {2, 1}, {1.5, 1}, {1, 1}, {1, 1.5}, {1, 2}, {0, 2}, {0, 1}, {0, 0}, {1, 0}});
  EXPECT_FALSE(polygon_is_convex(l, newell_normal(l)));
  triangulate_polygon(l, t);
  expect_triangulates(l, t);
  for (const auto& tr : t) EXPECT_FALSE(in_triangle_strict(l[tr[0]], l[tr[1]], l[tr[2]], 1.5, 1.5));
}

TEST(FaceTriangulation, ClockwiseInputIsWoundClockwise) {
  auto p = l_hexagon();
  std::reverse(p.begin(), p.end());
  Tris t;
  triangulate_polygon(p, t);
  expect_triangulates(p, t);  // checks each triangle turns the polygon's way
}

TEST(FaceTriangulation, PolygonInATiltedPlane) {
  // The L rotated into a plane through an arbitrary axis: same indices, same cover.
  const auto flat = l_hexagon();
  std::vector<Vec3> tilted;
  for (const Vec3& q : flat) tilted.push_back(rotate(q, unit(Vec3{1, 2, 3}), 1.1) + Vec3{5, -2, 7});
  Tris t;
  triangulate_polygon(tilted, t);
  expect_triangulates(flat, t);
}

TEST(FaceTriangulation, CombWithManyTeeth) {
  // 100 teeth: 400 points, 100 reflex corners.
  std::vector<Vec3> p;
  const int teeth = 100;
  p.push_back({double(teeth), -1, 0});
  for (int i = teeth; i-- > 0;) {
    p.push_back({i + 1.0, 0, 0});
    p.push_back({i + 1.0, 3, 0});
    p.push_back({i + 0.5, 3, 0});
    p.push_back({i + 0.5, 0, 0});
  }
  p.push_back({0, -1, 0});
  Tris t;
  triangulate_polygon(p, t);
  expect_triangulates(p, t);
}

TEST(FaceTriangulation, PentagramWindsTwiceAndIsNotConvex) {
  std::vector<Vec3> p;
  for (int i = 0; i < 5; ++i)
    p.push_back({std::cos(4 * std::numbers::pi * i / 5), std::sin(4 * std::numbers::pi * i / 5), 0});
  EXPECT_FALSE(polygon_is_convex(p, newell_normal(p)));
  Tris t;
  triangulate_polygon(p, t);  // not simple: any 3 triangles of distinct points
  ASSERT_EQ(t.size(), 3u);
  for (const auto& tr : t) EXPECT_TRUE(tr[0] != tr[1] && tr[1] != tr[2] && tr[0] != tr[2] && tr[2] < 5);
}

TEST(FaceTriangulation, DegeneratePolygonsGetDMinusTwoTriangles) {
  const std::vector<std::vector<Vec3>> cases = {
      xy({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {1.5, 0}}),                // all on a line
      xy({{0, 0}, {0, 0}, {0, 0}, {0, 0}}),                          // one point repeated
      xy({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 1}}),          // repeated points
      xy({{0, 0}, {1, 1}, {1, 0}, {0, 1}}),                          // a figure eight (zero area)
      xy({{0, 0}, {2, 2}, {2, 0}, {0, 2}, {0.5, 1}}),                // self-intersecting
      {{0, 0, 0}, {1, 0, 1e-300}, {1, 1, std::nan("")}, {0, 1, 0}},  // not a number
  };
  for (const auto& p : cases) {
    Tris t;
    triangulate_polygon(p, t);
    ASSERT_EQ(t.size(), p.size() - 2);
    for (const auto& tr : t) {
      EXPECT_TRUE(tr[0] != tr[1] && tr[1] != tr[2] && tr[0] != tr[2]);
      EXPECT_LT(std::max({tr[0], tr[1], tr[2]}), p.size());
    }
  }
  Tris t = {{9, 9, 9}};
  triangulate_polygon(xy({{0, 0}, {1, 1}}), t);
  EXPECT_TRUE(t.empty());
  triangulate_polygon({}, t);
  EXPECT_TRUE(t.empty());
}

TEST(FaceTriangulation, MeshFaceTriangulator) {
  // An L prism: the two L faces are concave, the six sides convex quads.
  const std::vector<std::pair<double, double>> l = {{2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}};
  std::vector<Vec3> pos;
  for (auto [x, y] : l) pos.push_back({x, y, 1});
  for (auto [x, y] : l) pos.push_back({x, y, 0});
  std::vector<std::vector<uint32_t>> faces = {{0, 1, 2, 3, 4, 5}, {11, 10, 9, 8, 7, 6}};
  for (uint32_t i = 0; i < 6; ++i) faces.push_back({i, 6 + i, 6 + (i + 1) % 6, (i + 1) % 6});
  Mesh m = make_mesh(pos, faces);
  ASSERT_VALID(m);
  FaceTriangulator ft;
  int concave = 0;
  for (FaceId f : m.faces()) {
    const bool clipped = ft.run(m, f);
    ASSERT_EQ(ft.corners().size(), m.degree(f));
    std::vector<Vec3> p;
    uint32_t k = 0;
    for (CornerId c : m.face_corners(f)) {
      EXPECT_EQ(ft.corners()[k++], c.idx);
      p.push_back(m.position(m.vertex(c)));
    }
    EXPECT_EQ(ft.points(), p);
    // triangle(k) is what every user reads: the fan of a convex face, else the clipped.
    ASSERT_EQ(ft.num_triangles(), m.degree(f) - 2);
    Tris all;
    for (size_t t = 0; t < ft.num_triangles(); ++t) all.push_back(ft.triangle(t));
    Tris expected;
    triangulate_polygon(p, expected);
    EXPECT_EQ(all, expected);
    if (!clipped) {
      EXPECT_TRUE(ft.triangles().empty());
      EXPECT_EQ(all, fan_of(p.size()));
      continue;
    }
    ++concave;
    ASSERT_EQ(m.degree(f), 6u);
    EXPECT_EQ(all, ft.triangles());
    // The L faces lie in z = 1 and z = 0: check their cover in xy.
    expect_triangulates(p, ft.triangles());
  }
  EXPECT_EQ(concave, 2);
  // A triangle is its own fan.
  const Mesh tet = tetrahedron_mesh();
  EXPECT_FALSE(ft.run(tet, *tet.faces().begin()));
  ASSERT_EQ(ft.num_triangles(), 1u);
  EXPECT_EQ(ft.triangle(0), (LocalTriangle{0, 1, 2}));
}

}  // namespace
}  // namespace topmod::testing
