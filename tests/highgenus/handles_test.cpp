// Handles (operators.md 5.2-5.5): exact counts, genus, ring geometry, refusals.
#include "highgenus/handles.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "ops/elementary.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

// The face of m whose normal is closest to n.
FaceId face_toward(const Mesh& m, const Vec3& n) {
  FaceId best;
  double bd = -2;
  for (FaceId f : m.faces())
    if (dot(face_normal(m, f), n) > bd) bd = dot(face_normal(m, f), n), best = f;
  return best;
}

// The corner of face b straight below corner a (same x and z).
CornerId below(const Mesh& m, CornerId a, FaceId b) {
  for (CornerId c : m.face_corners(b)) {
    const Vec3 p = m.position(m.vertex(c)), q = m.position(m.vertex(a));
    if (p.x == q.x && p.z == q.z) return c;
  }
  return {};
}

Vec3 ring_centroid(const Mesh& m, const std::vector<VertexId>& ring) { return centroid(m, ring); }

// Counts of a handle with s segments between two n-gons: V + n(s-1), E + n(2s-1), F + ns - 2.
Counts after_handle(Counts c, long n, long s, bool same_component) {
  c.V += n * (s - 1);
  c.E += n * (2 * s - 1);
  c.F += n * s - 2;
  if (same_component) {
    c.genus += 1;
  } else {
    c.components -= 1;
  }
  return c;
}

TEST(AddHandle, OppositeCubeFacesMatchTheOriginalsFile) {
  Mesh m = make_cube();
  const FaceId top = face_toward(m, {0, 1, 0}), bottom = face_toward(m, {0, -1, 0});
  auto r = add_handle(m, m.first_corner(top), below(m, m.first_corner(top), bottom));
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{44, 88, 44, 1, 1}));
  const FileCounts orig = dlfl_counts(std::string(TOPMOD_ORIGINAL_ASSETS) + "/dlfl/cube-connect_faces.dlfl");
  EXPECT_EQ(orig.V, 44);
  EXPECT_EQ(long(m.num_vertices()), orig.V);
  EXPECT_EQ(long(m.num_edges()), orig.E);
  EXPECT_EQ(long(m.num_faces()), orig.F);
  // Straight rings: ring i lies in the plane y = 1 - 2i/10, at the square's corners.
  ASSERT_EQ(r.rings.size(), 9u);
  for (size_t i = 0; i < r.rings.size(); ++i)
    for (VertexId v : r.rings[i]) {
      EXPECT_NEAR(m.position(v).y, 1 - 2.0 * double(i + 1) / 10, 1e-12);
      EXPECT_NEAR(std::fabs(m.position(v).x), 1, 1e-12);
      EXPECT_NEAR(std::fabs(m.position(v).z), 1, 1e-12);
    }
}

TEST(AddHandle, EverySegmentCountBetweenFacesSharingAnEdge) {
  for (int s : {1, 2, 3, 7, 10, 50, 100}) {
    Mesh m = make_cube();
    const FaceId f0 = face_by_rank(m, 0), f1 = face_by_rank(m, 1);  // they share an edge
    HandleParams p;
    p.segments = s;
    add_handle(m, m.first_corner(f0), m.first_corner(f1), p);
    EXPECT_TRUE(valid_and_subdivides(m)) << "s = " << s;
    EXPECT_EQ(counts(m), after_handle({8, 12, 6, 1, 0}, 4, s, true)) << "s = " << s;
  }
}

TEST(AddHandle, FacesSharingOnlyAVertex) {
  Mesh m = make_octahedron();
  // Two faces with exactly one common vertex.
  FaceId a = face_by_rank(m, 0), b;
  for (FaceId f : m.faces()) {
    int common = 0;
    for (VertexId x : face_vertices(m, a))
      for (VertexId y : face_vertices(m, f)) common += x == y;
    if (common == 1) b = f;
  }
  ASSERT_TRUE(b.valid());
  for (int s : {1, 4}) {
    Mesh h = m;
    HandleParams p;
    p.segments = s;
    add_handle(h, h.first_corner(a), h.first_corner(b), p);
    EXPECT_TRUE(valid_and_subdivides(h));
    EXPECT_EQ(counts(h), after_handle({6, 12, 8, 1, 0}, 3, s, true));
  }
}

TEST(AddHandle, TwoComponentsOfDifferentDegreesFuseAndGeneraAdd) {
  // A genus-1 torus of quads and a tetrahedron far away: one component of genus 1.
  Mesh m = torus_mesh(4, 4);
  Mesh tet = tetrahedron_mesh();
  PolygonMeshInput in;
  for (VertexId v : m.vertices()) in.positions.push_back(m.position(v));
  for (FaceId f : m.faces()) {
    std::vector<uint32_t> ids;
    for (VertexId v : face_vertices(m, f)) ids.push_back(v.idx);
    in.add_face(ids.begin(), ids.end());
  }
  const uint32_t base = uint32_t(in.positions.size());
  for (VertexId v : tet.vertices()) in.positions.push_back(tet.position(v) * 0.1 + Vec3{0, 0, 10});
  for (FaceId f : tet.faces()) {
    std::vector<uint32_t> ids;
    for (VertexId v : face_vertices(tet, f)) ids.push_back(base + v.idx);
    in.add_face(ids.begin(), ids.end());
  }
  Mesh both = build_polygon_mesh(in);
  ASSERT_EQ(counts(both), (Counts{20, 38, 20, 2, 1}));
  const FaceId quad = face_by_rank(both, 0), tri = face_by_rank(both, 16);
  ASSERT_EQ(both.degree(quad), 4u);
  ASSERT_EQ(both.degree(tri), 3u);
  for (int s : {1, 5, 100}) {
    Mesh h = both;
    HandleParams p;
    p.segments = s;
    auto r = add_handle(h, h.first_corner(quad), h.first_corner(tri), p);
    EXPECT_TRUE(r.joined_components);
    EXPECT_TRUE(valid_and_subdivides(h));
    // The triangle first gains a midpoint (V+1, E+1), then a 4-ring handle.
    EXPECT_EQ(counts(h), after_handle({21, 39, 20, 2, 1}, 4, s, false)) << "s = " << s;
  }
}

TEST(AddHandle, PinchScalesTheMiddleRing) {
  Mesh m = make_cube();
  const FaceId top = face_toward(m, {0, 1, 0}), bottom = face_toward(m, {0, -1, 0});
  HandleParams p;
  p.pinch = 0.25;
  auto r = add_handle(m, m.first_corner(top), below(m, m.first_corner(top), bottom), p);
  ASSERT_VALID(m);
  for (size_t i = 0; i < r.rings.size(); ++i) {
    const double t = double(i + 1) / 10;
    const double sigma = pinch_scale(t, 0.25, 0.5, 1.0);
    const Vec3 c = ring_centroid(m, r.rings[i]);
    for (VertexId v : r.rings[i]) EXPECT_NEAR(distance(m.position(v), c), std::sqrt(2.0) * sigma, 1e-12);
  }
  EXPECT_DOUBLE_EQ(pinch_scale(0.5, 0.25, 0.5, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(pinch_scale(0.0, 0.25, 0.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pinch_scale(1.0, 0.25, 0.5, 1.0), 1.0);
}

TEST(AddHandle, RefusesBadInputAndLeavesTheMeshUnchanged) {
  Mesh m = make_cube();
  const Mesh before = m;
  const FaceId f = face_by_rank(m, 0);
  EXPECT_THROW(add_handle(m, m.first_corner(f), m.next(m.first_corner(f))), InvalidInput);
  EXPECT_EQ(m, before);
  for (int s : {0, 101}) {
    HandleParams p;
    p.segments = s;
    EXPECT_THROW(add_handle(m, m.first_corner(f), m.first_corner(face_by_rank(m, 5)), p), InvalidInput);
    EXPECT_EQ(m, before);
  }
  HandleParams bad;
  bad.pinch = 11;
  EXPECT_THROW(add_handle(m, m.first_corner(f), m.first_corner(face_by_rank(m, 5)), bad), InvalidInput);
  bad = {};
  bad.pinch_center = 0.05;
  EXPECT_THROW(add_handle(m, m.first_corner(f), m.first_corner(face_by_rank(m, 5)), bad), InvalidInput);
  EXPECT_THROW(add_handle_closest(m, f, f), InvalidInput);
  EXPECT_THROW(add_handle_hermite(m, m.first_corner(f), m.first_corner(f)), InvalidInput);
  EXPECT_THROW(add_handle_bezier(m, m.first_corner(f), m.first_corner(f)), InvalidInput);
  EXPECT_EQ(m, before);
}

TEST(AddHandleClosest, OppositeFaces) {
  Mesh m = make_cube();
  const FaceId top = face_toward(m, {0, 1, 0}), bottom = face_toward(m, {0, -1, 0});
  auto [a, b] = closest_corners(m, top, bottom);
  EXPECT_NEAR(distance(m.position(m.vertex(a)), m.position(m.vertex(b))), 2.0, 1e-12);
  add_handle_closest(m, top, bottom);
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{44, 88, 44, 1, 1}));
}

// Ring i sits at the curve point for t = i/s, in the plane perpendicular to the tangent.
void expect_rings_on_curve(const Mesh& m, const HandleResult& r, const HandleCurve& curve, int s) {
  ASSERT_EQ(r.rings.size(), size_t(s - 1));
  for (int i = 1; i < s; ++i) {
    const double t = double(i) / s;
    const Vec3 c = ring_centroid(m, r.rings[size_t(i - 1)]);
    EXPECT_NEAR(distance(c, curve.point(t)), 0, 1e-9) << "ring " << i;
    const Vec3 tan = unit(curve.tangent(t));
    for (VertexId v : r.rings[size_t(i - 1)]) EXPECT_NEAR(dot(m.position(v) - c, tan), 0, 1e-9);
  }
}

TEST(AddHandleHermite, AdjacentFacesFollowTheCurve) {
  Mesh m = make_cube();
  const FaceId f0 = face_by_rank(m, 0), f1 = face_by_rank(m, 1);
  const CornerId a = m.first_corner(f0), b = m.first_corner(f1);
  HermiteHandleParams p;
  p.weight1 = 3;
  const HandleCurve curve = hermite_curve(m, a, b, p);
  // The curve leaves A along its normal and enters B against B's normal.
  EXPECT_NEAR(distance(curve.point(0), centroid(m, f0)), 0, 1e-12);
  EXPECT_NEAR(distance(curve.point(1), centroid(m, f1)), 0, 1e-12);
  EXPECT_NEAR(distance(unit(curve.tangent(0)), face_normal(m, f0)), 0, 1e-12);
  EXPECT_NEAR(distance(unit(curve.tangent(1)), -face_normal(m, f1)), 0, 1e-12);
  auto r = add_handle_hermite(m, a, b, p);
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{44, 88, 44, 1, 1}));
  expect_rings_on_curve(m, r, curve, 10);
}

TEST(AddHandleHermite, OppositeFacesGoRoundTheOutside) {
  Mesh m = make_cube();
  const FaceId top = face_toward(m, {0, 1, 0}), bottom = face_toward(m, {0, -1, 0});
  const CornerId a = m.first_corner(top), b = m.first_corner(bottom);
  HermiteHandleParams p;
  p.weight1 = 6;
  const HandleCurve curve = hermite_curve(m, a, b, p);
  auto r = add_handle_hermite(m, a, b, p);
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{44, 88, 44, 1, 1}));
  expect_rings_on_curve(m, r, curve, 10);
  // Every ring centre lies outside the cube.
  for (const auto& ring : r.rings) {
    const Vec3 c = ring_centroid(m, ring);
    EXPECT_GT(std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)}), 1.0);
  }
  // With the default weights too.
  Mesh d = make_cube();
  add_handle_hermite(d, d.first_corner(top), d.first_corner(bottom));
  EXPECT_TRUE(valid_and_subdivides(d));
  EXPECT_EQ(counts(d), (Counts{44, 88, 44, 1, 1}));
}

TEST(AddHandleHermite, ExtraTwistRotatesTheCorrespondence) {
  const Mesh base = make_cube();
  const FaceId f0 = face_by_rank(base, 0), f1 = face_by_rank(base, 1);
  HermiteHandleParams p;
  p.weight1 = 3;
  p.segments = 8;
  Mesh m0 = base, m1 = base;
  auto r0 = add_handle_hermite(m0, m0.first_corner(f0), m0.first_corner(f1), p);
  p.extra_twists = 1;
  auto r1 = add_handle_hermite(m1, m1.first_corner(f0), m1.first_corner(f1), p);
  ASSERT_VALID(m1);
  EXPECT_EQ(counts(m1), counts(m0));
  const HandleCurve curve = hermite_curve(base, base.first_corner(f0), base.first_corner(f1), p);
  for (int i = 1; i < p.segments; ++i) {
    const double t = double(i) / p.segments;
    const Vec3 c = curve.point(t), tan = unit(curve.tangent(t));
    for (size_t k = 0; k < 4; ++k) {
      const Vec3 u = m0.position(r0.rings[size_t(i - 1)][k]) - c, w = m1.position(r1.rings[size_t(i - 1)][k]) - c;
      EXPECT_NEAR(length(u), length(w), 1e-9);
      // w is u turned about the tangent by 2 pi t.
      double ang = std::atan2(dot(cross(u, w), tan), dot(u, w));
      double want = std::remainder(2 * M_PI * t, 2 * M_PI);
      EXPECT_NEAR(std::remainder(ang - want, 2 * M_PI), 0, 1e-9) << "ring " << i << " corner " << k;
    }
  }
}

TEST(AddHandleHermite, PinchScalesTheRingAtTheCentre) {
  Mesh a = make_cube(), b = make_cube();
  const FaceId f0 = face_by_rank(a, 0), f1 = face_by_rank(a, 1);
  HermiteHandleParams p;
  p.weight1 = 3;
  auto r0 = add_handle_hermite(a, a.first_corner(f0), a.first_corner(f1), p);
  p.pinch = 0.5;
  auto r1 = add_handle_hermite(b, b.first_corner(f0), b.first_corner(f1), p);
  ASSERT_VALID(b);
  const auto& ring0 = r0.rings[4];  // t = 0.5
  const auto& ring1 = r1.rings[4];
  const Vec3 c0 = ring_centroid(a, ring0), c1 = ring_centroid(b, ring1);
  for (size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(distance(b.position(ring1[k]), c1), 0.5 * distance(a.position(ring0[k]), c0), 1e-9);
}

TEST(AddHandleHermite, TriangulatedAndScherkCollins) {
  {
    Mesh m = make_cube();
    HermiteHandleParams p;
    p.triangulate = true;
    add_handle_hermite(m, m.first_corner(face_by_rank(m, 0)), m.first_corner(face_by_rank(m, 1)), p);
    EXPECT_TRUE(valid_and_subdivides(m));
    // E += n(3s - 1), F += 2ns - 2.
    EXPECT_EQ(counts(m), (Counts{8 + 36, 12 + 4 * 29, 6 + 80 - 2, 1, 1}));
  }
  {
    Mesh m = make_cube();
    HermiteHandleParams p;
    p.scherk_collins = true;
    p.segments = 4;
    p.weight1 = 4;
    auto r = add_handle_hermite(m, m.first_corner(face_by_rank(m, 0)), m.first_corner(face_by_rank(m, 1)), p);
    EXPECT_TRUE(valid_and_subdivides(m));
    // n = 4, init-skip 1: i = 1 only, one hole per band, on all 4 bands.
    EXPECT_EQ(r.scherk_collins_holes, 4);
    EXPECT_EQ(counts(m).genus, 1 + 4);
  }
}

TEST(AddHandleHermite, RefusesAFaceThatIsNotStarShaped) {
  // A prism over a U-shaped octagon: its vertex centroid lies in the notch.
  const std::vector<std::pair<double, double>> u = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  std::vector<Vec3> pos;
  for (auto [x, y] : u) pos.push_back({x, y, 0});
  for (auto [x, y] : u) pos.push_back({x, y, 1});
  std::vector<std::vector<uint32_t>> faces;
  faces.push_back({15, 14, 13, 12, 11, 10, 9, 8});  // bottom? no: top is z = 1, CCW from +z
  std::reverse(faces[0].begin(), faces[0].end());
  faces.push_back({7, 6, 5, 4, 3, 2, 1, 0});  // bottom, CCW from -z
  for (uint32_t i = 0; i < 8; ++i) faces.push_back({i, (i + 1) % 8, 8 + (i + 1) % 8, 8 + i});
  Mesh m = make_mesh(pos, faces);
  ASSERT_VALID(m);
  const Mesh before = m;
  const FaceId top = face_by_rank(m, 0), side = face_by_rank(m, 3);
  try {
    add_handle_hermite(m, m.first_corner(top), m.first_corner(side));
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("star-shaped"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m, before);
  // The straight handle has no such need.
  add_handle(m, m.first_corner(top), m.first_corner(face_by_rank(m, 1)));
  EXPECT_TRUE(valid_and_subdivides(m));
}

TEST(AddHandleBezier, OppositeAndAdjacentFaces) {
  for (bool opposite : {true, false}) {
    Mesh m = make_cube();
    const FaceId a = opposite ? face_toward(m, {0, 1, 0}) : face_by_rank(m, 0);
    const FaceId b = opposite ? face_toward(m, {0, -1, 0}) : face_by_rank(m, 1);
    BezierHandleParams p;
    p.weight1 = p.weight2 = 3;
    auto r = add_handle_bezier(m, m.first_corner(a), m.first_corner(b), p);
    EXPECT_TRUE(valid_and_subdivides(m));
    EXPECT_EQ(counts(m), (Counts{44, 88, 44, 1, 1}));
    if (!opposite) {
      // Each ring point lies on the cubic of its own vertex pair.
      const Mesh base = make_cube();
      const std::vector<Vec3> P = face_positions(base, a);
      std::vector<Vec3> Q;
      for (CornerId c = base.first_corner(b);;) {
        Q.push_back(base.position(base.vertex(c)));
        c = base.prev(c);
        if (c == base.first_corner(b)) break;
      }
      for (int i = 1; i < 10; ++i)
        for (size_t k = 0; k < 4; ++k) {
          const HandleCurve h{P[k], Q[k], face_normal(base, a) * 3.0, -face_normal(base, b) * 3.0};
          EXPECT_NEAR(distance(m.position(r.rings[size_t(i - 1)][k]), h.point(i / 10.0)), 0, 1e-12);
        }
    }
  }
  // Different degrees are refused: face 0 made a pentagon by a split, against a quad.
  Mesh q = make_cube();
  const FaceId f0 = face_by_rank(q, 0);
  split_edge(q, q.edge(q.first_corner(f0)), {1, 1, 0});
  const FaceId other = face_toward(q, {0, -1, 0});
  ASSERT_EQ(q.degree(f0), 5u);
  ASSERT_EQ(q.degree(other), 4u);
  const Mesh before = q;
  EXPECT_THROW(add_handle_bezier(q, q.first_corner(f0), q.first_corner(other)), InvalidInput);
  EXPECT_EQ(q, before);
}

}  // namespace
}  // namespace topmod::testing
