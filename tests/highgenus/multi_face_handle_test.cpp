// multi-face-handle (operators.md 5.11): exact counts and genus derived from the construction,
// hull geometry, validity through subdivision, refusals.
#include "highgenus/multi_face_handle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "highgenus/register.h"
#include "ops/elementary.h"

namespace topmod::testing {
namespace {

// Cubes with corners at +-1, each moved by `shift` and then turned about the z axis by `turn`
// (radians), all in one mesh (one component per cube). Vertex i of a cube is
// (+-1, +-1, +-1) by the bits of i; faces counter-clockwise seen from outside.
struct Placement {
  Vec3 shift;
  double turn = 0;
};
Mesh cubes(const std::vector<Placement>& where) {
  std::vector<Vec3> pos;
  std::vector<std::vector<uint32_t>> faces;
  for (const Placement& pl : where) {
    const uint32_t b = uint32_t(pos.size());
    for (int i = 0; i < 8; ++i) {
      const Vec3 p = Vec3{(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0} + pl.shift;
      pos.push_back(rotate(p, {0, 0, 1}, pl.turn));
    }
    for (auto f : std::vector<std::vector<uint32_t>>{
             {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
      for (auto& v : f) v += b;
      faces.push_back(f);
    }
  }
  return make_mesh(pos, faces);
}

// The face whose normal is n and whose centroid is c.
FaceId face_at(const Mesh& m, const Vec3& c, const Vec3& n) {
  for (FaceId f : m.faces())
    if (distance(centroid(m, f), c) < 1e-9 && distance(face_normal(m, f), n) < 1e-9) return f;
  ADD_FAILURE() << "no face at (" << c.x << ", " << c.y << ", " << c.z << ")";
  return {};
}

EdgeId edge_between(const Mesh& m, const Vec3& p, const Vec3& q) {
  for (EdgeId e : m.edges()) {
    const Vec3 a = m.position(m.edge_vertex(e, 0)), b = m.position(m.edge_vertex(e, 1));
    if ((distance(a, p) < 1e-12 && distance(b, q) < 1e-12) || (distance(a, q) < 1e-12 && distance(b, p) < 1e-12))
      return e;
  }
  ADD_FAILURE() << "no edge";
  return {};
}

std::map<uint32_t, size_t> degrees(const Mesh& m) { return compute_stats(m).face_degrees; }

bool contains_point(const std::vector<Vec3>& pts, const Vec3& p) {
  return std::any_of(pts.begin(), pts.end(), [&](const Vec3& q) { return distance(p, q) < 1e-9; });
}

// Six cubes centred at +-3 on the axes; the selected faces are the six that look at the origin
// (face at distance 2, normal toward the origin).
struct SixCubes {
  Mesh mesh = cubes({{{3, 0, 0}}, {{-3, 0, 0}}, {{0, 3, 0}}, {{0, -3, 0}}, {{0, 0, 3}}, {{0, 0, -3}}});
  std::vector<FaceId> inner;
  SixCubes() {
    for (int axis = 0; axis < 3; ++axis)
      for (double s : {1.0, -1.0}) {
        Vec3 u;
        u[axis] = s;
        inner.push_back(face_at(mesh, u * 2, -u));
      }
  }
};

// All sign choices of the coordinates of the cyclic permutations of (a, b, b): 24 points.
std::vector<Vec3> signed_permutations(double a, double b) {
  std::vector<Vec3> out;
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 8; ++s) {
      Vec3 p{b, b, b};
      p[axis] = a;
      for (int k = 0; k < 3; ++k)
        if (s & (1 << k)) p[k] = -p[k];
      out.push_back(p);
    }
  return out;
}

// The six moved faces (d = 0.5) are the squares of (+-1.5, +-1, +-1) and its permutations: the
// 24 points span a small-rhombicuboctahedron-like solid with 6 squares (x = +-1.5, ...), 12
// rectangles (x + y = 2.5, ...) and 8 triangles (x + y + z = 3.5, ...): 24/48/26. The selected
// faces look at the origin, so the hull keeps its outward orientation and each of its six
// squares (outward normal u) is opposite the face at 2u (normal -u).
// Totals: six cubes 48/72/36 plus the hull 24/48/26 = 72/120/62 in 7 components; each of the
// six bridges of quads adds E + 4, F + 2 and, every one reaching a new component, fuses two
// components: 72/144/74, one component, genus 0.
TEST(MultiFaceHandle, ConvexHullJoinsSixCubes) {
  SixCubes s;
  Mesh m = s.mesh;
  const auto r = multi_face_handle(m, s.inner);
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{72, 144, 74, 1, 0}));
  EXPECT_EQ(r.connections, 6u);
  EXPECT_TRUE(r.unpaired.empty());
  EXPECT_EQ(r.hull_faces.size(), 20u);
  EXPECT_EQ(r.faces.size(), 24u);
  // 30 cube quads, 24 tube quads, 12 rectangles and 8 triangles of the hull.
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 8}, {4, 66}}));
  // The hull's vertices are exactly the moved points.
  const std::vector<Vec3> expected = signed_permutations(1.5, 1);
  std::vector<Vec3> added;
  for (VertexId v : m.vertices())
    if (v.idx >= s.mesh.vertex_capacity()) added.push_back(m.position(v));
  ASSERT_EQ(added.size(), 24u);
  for (const Vec3& p : expected) EXPECT_TRUE(contains_point(added, p)) << p.x << " " << p.y << " " << p.z;
  // The original cubes are untouched in place.
  for (VertexId v : s.mesh.vertices()) EXPECT_EQ(m.position(v), s.mesh.position(v));
}

TEST(MultiFaceHandle, HullPointsScaleAndDuplicates) {
  SixCubes s;
  // Scaled by 0.5 about their mean (the origin).
  auto pts = multi_face_hull_points(s.mesh, s.inner, {.scale = 0.5});
  ASSERT_EQ(pts.size(), 24u);
  for (const Vec3& p : signed_permutations(0.75, 0.5)) EXPECT_TRUE(contains_point(pts, p));
  // d = 1 moves every face onto the cube of corners +-1: each corner arrives from three faces,
  // and the duplicates are dropped, leaving the 8 corners.
  pts = multi_face_hull_points(s.mesh, s.inner, {.extrude_distance = 1.0});
  ASSERT_EQ(pts.size(), 8u);
  for (int i = 0; i < 8; ++i)
    EXPECT_TRUE(contains_point(pts, {(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0}));
  // That hull is the cube (its triangles merged back into 6 squares), every square opposite a
  // selected face: 48/72/36 + 8/12/6 + six bridges (E + 4, F + 2) = 56/108/54, genus 0.
  Mesh m = s.mesh;
  const auto r = multi_face_handle(m, s.inner, {.extrude_distance = 1.0});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{56, 108, 54, 1, 0}));
  EXPECT_TRUE(r.hull_faces.empty());
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 54}}));
}

// One cube, all six faces, d = -0.5: the points (+-0.5, +-1, +-1) and permutations lie inside the
// cube and span a truncated cube (6 octagons on x = +-1, ..., 8 corner triangles): 24/36/14.
// The first face looks away from the hull's centre, so the hull is turned inside out and its
// octagon on x = 1 (now facing -x) is opposite the face x = 1.
// Each quad is bridged to an octagon, so the cube's faces are first brought to 8 corners by
// splitting their longest edges not shared with the hull: the first face splits its four edges,
// each later face exactly its edges not split yet (length 2 beats the halves' 1), so every cube
// edge is split once: 20/24/6. Then 20/24/6 + 24/36/14 = 44/60/20 and six bridges of octagons
// (E + 8, F + 6 each): 44/108/56. The first bridge fuses the two components, the other five add
// one handle each: genus 5 (= k - 1 on one component), the rind of a cube with six tunnels.
TEST(MultiFaceHandle, ConvexHullInsideOneCubeAddsGenusKMinusOne) {
  Mesh m = cubes({{{0, 0, 0}}});
  std::vector<FaceId> all;
  for (FaceId f : m.faces()) all.push_back(f);
  const auto r = multi_face_handle(m, all, {.extrude_distance = -0.5});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{44, 108, 56, 1, 5}));
  EXPECT_EQ(r.connections, 6u);
  EXPECT_EQ(r.hull_faces.size(), 8u);
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 8}, {4, 48}}));
  // The remaining hull triangles face the cube's corners from inside: inward normals.
  for (FaceId t : r.hull_faces) EXPECT_LT(dot(face_normal(m, t), centroid(m, t)), 0);
}

// Three cubes round the z axis at 0, 120 and 240 degrees, each with its face at distance 2
// looking at the axis (normal -u_j, u_j = (cos, sin, 0) of the angle).
Mesh three_cubes() { return cubes({{{3, 0, 0}, 0}, {{3, 0, 0}, 2 * M_PI / 3}, {{3, 0, 0}, 4 * M_PI / 3}}); }
std::vector<FaceId> three_inner(const Mesh& m) {
  std::vector<FaceId> out;
  for (int j = 0; j < 3; ++j) {
    const Vec3 u{std::cos(2 * M_PI * j / 3), std::sin(2 * M_PI * j / 3), 0};
    out.push_back(face_at(m, u * 2, -u));
  }
  return out;
}

// The moved squares stand at distance 1.5 from the axis, spanning z = +-1; the 12 points are the
// corners of a hexagonal prism (the 6 points of each layer lie on one circle, so all are hull
// vertices): 12/18/8, its three squares opposite the selected faces.
// 3 cubes 24/36/18 + prism 12/18/8 + three bridges (E + 4, F + 2): 36/66/32, one component,
// genus 0; faces: 15 cube quads, 12 tube quads, 3 prism quads, 2 hexagons.
TEST(MultiFaceHandle, ConvexHullOfThreeFaces) {
  const Mesh base = three_cubes();
  Mesh m = base;
  multi_face_handle(m, three_inner(base));
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{36, 66, 32, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 30}, {6, 2}}));
}

// Max offsets: face 0's vertices (2, +-1, z) move along -x. The walls of face 1 (tangent
// t1 = (-sin 120, cos 120, 0)) are the planes t1.x = +-1 (the horizontal walls z = +-1 are parallel
// to the motion); the vertex (2, -1) meets t1.x = -1 at 2 - s = sqrt(3), i.e. s = 2 - sqrt(3),
// and by symmetry (2, 1) meets face 2's wall at the same s; every other crossing is later
// (s = 2 - 1/sqrt(3), 2 + 1/sqrt(3), 2 + sqrt(3)). So every face moves by 2 - sqrt(3) to distance
// sqrt(3): its corners reach radius 2 at 30 degrees either side, a regular hexagon.
TEST(MultiFaceHandle, MaxOffsetsStopAtTheOtherFacesWalls) {
  const Mesh base = three_cubes();
  const auto faces = three_inner(base);
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(max_offset(base, faces, i, 0.5), 2 - std::sqrt(3.0), 1e-12);
  const auto pts = multi_face_hull_points(base, faces, {.use_max_offsets = true});
  ASSERT_EQ(pts.size(), 12u);
  for (const Vec3& p : pts) {
    EXPECT_NEAR(std::hypot(p.x, p.y), 2, 1e-12);
    EXPECT_NEAR(std::fabs(p.z), 1, 1e-12);
    const double deg = std::atan2(p.y, p.x) * 180 / M_PI;
    EXPECT_NEAR(std::remainder(deg - 30, 60), 0, 1e-9);  // at 30 + 60k degrees
  }
  Mesh m = base;
  multi_face_handle(m, faces, {.use_max_offsets = true});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{36, 66, 32, 1, 0}));
  // Two faces looking at each other along x: the other's walls (y = +-1, z = +-1) are all
  // parallel to the motion, nothing is crossed, the fallback applies.
  SixCubes s;
  EXPECT_EQ(max_offset(s.mesh, {s.inner[0], s.inner[1]}, 0, 0.7), 0.7);
  // With the face at y = 2 added, its wall x = 1 is met after moving by 1.
  EXPECT_NEAR(max_offset(s.mesh, {s.inner[0], s.inner[1], s.inner[2]}, 0, 0.7), 1, 1e-12);
}

// closest-edge on the three cubes: the vertical edges of neighbouring faces that face each other
// span planar quads; the top (and bottom) edges also span a planar quad, but it lies parallel to
// the plane through the centroids (z = 0) and is refused. The three nearest pairs are joined:
// the first two join components (each E + 2: a merge and a split), the third closes the ring
// (E + 2, both joins split: F + 2). 24/36/18 -> 24/42/20, genus 0: the three squares give way to
// three connecting quads and a hexagon on top and at the bottom.
TEST(MultiFaceHandle, ClosestEdgeRingOfThree) {
  const Mesh base = three_cubes();
  Mesh m = base;
  const auto r = multi_face_handle(m, three_inner(base), {.method = MultiFaceHandleMethod::ClosestEdge});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{24, 42, 20, 1, 0}));
  EXPECT_EQ(r.connections, 3u);
  EXPECT_EQ(r.edges.size(), 6u);
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 18}, {6, 2}}));
  // Each new edge is horizontal and joins corners at angles 26.57 and 93.43 degrees (radius
  // sqrt(5)): chord 2 sqrt(5) sin(60 - atan(1/2)).
  const double chord = 2 * std::sqrt(5.0) * std::sin(M_PI / 3 - std::atan(0.5));
  for (EdgeId e : r.edges) {
    const Vec3 a = m.position(m.edge_vertex(e, 0)), b = m.position(m.edge_vertex(e, 1));
    EXPECT_NEAR(distance(a, b), chord, 1e-12);
    EXPECT_EQ(a.z, b.z);
  }
}

// Three cubes in a row (x = 0, 3, 6), the four faces across the two gaps: every edge of one face
// meets its mirror image across the gap (distance 1) in a planar quad; the farther pairs (across
// the middle cube, distance 2 and 4) lose to them. Each gap becomes a square tube of four quads
// whose neighbours share their connecting edge (connect-sides with the check): E + 4, F + 2 as a
// bridge. 24/36/18 -> 24/44/22, genus 0.
TEST(MultiFaceHandle, ClosestEdgeTubesAcrossGaps) {
  const Mesh base = cubes({{{0, 0, 0}}, {{3, 0, 0}}, {{6, 0, 0}}});
  const std::vector<FaceId> faces{face_at(base, {1, 0, 0}, {1, 0, 0}), face_at(base, {2, 0, 0}, {-1, 0, 0}),
                                  face_at(base, {4, 0, 0}, {1, 0, 0}), face_at(base, {5, 0, 0}, {-1, 0, 0})};
  Mesh m = base;
  const auto r = multi_face_handle(m, faces, {.method = MultiFaceHandleMethod::ClosestEdge});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{24, 44, 22, 1, 0}));
  EXPECT_EQ(r.connections, 8u);
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 22}}));
  ASSERT_EQ(r.edges.size(), 8u);
  for (EdgeId e : r.edges) {
    const Vec3 d = m.position(m.edge_vertex(e, 1)) - m.position(m.edge_vertex(e, 0));
    EXPECT_EQ(std::fabs(d.x), 1);
    EXPECT_EQ(d.y, 0);
    EXPECT_EQ(d.z, 0);
  }
}

// As above, but the top and bottom edges of the faces across the first gap are split at their
// midpoints (both cubes 10/14/6: two hexagons across the gap): that gap gets six walls (E + 6,
// F + 4 as a bridge of hexagons), and the two walls on top (both in z = 1) and the two at the
// bottom share a new edge between coplanar faces, which the final clean-up deletes (E - 1, F - 1
// each). 10/14/6 + 10/14/6 + 8/12/6 = 28/40/18 -> 28/48/22, genus 0; faces: 16 quads, the
// four pentagons the splits made on the cubes' top and bottom, and the two merged walls
// (hexagons, their midpoints kept).
TEST(MultiFaceHandle, ClosestEdgeDeletesEdgesBetweenCoplanarQuads) {
  Mesh base = cubes({{{0, 0, 0}}, {{3, 0, 0}}, {{6, 0, 0}}});
  for (double x : {1.0, 2.0})
    for (double z : {1.0, -1.0}) split_edge(base, edge_between(base, {x, 1, z}, {x, -1, z}), {x, 0, z});
  ASSERT_EQ(counts(base), (Counts{28, 40, 18, 3, 0}));
  const std::vector<FaceId> faces{face_at(base, {1, 0, 0}, {1, 0, 0}), face_at(base, {2, 0, 0}, {-1, 0, 0}),
                                  face_at(base, {4, 0, 0}, {1, 0, 0}), face_at(base, {5, 0, 0}, {-1, 0, 0})};
  Mesh m = base;
  multi_face_handle(m, faces, {.method = MultiFaceHandleMethod::ClosestEdge});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{28, 48, 22, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 16}, {5, 4}, {6, 2}}));
}

TEST(MultiFaceHandle, RefusesBadInputAndLeavesTheMeshUnchanged) {
  SixCubes s;
  const Mesh before = s.mesh;
  auto refused = [&](const std::vector<FaceId>& faces, const MultiFaceHandleParams& p, const char* what) {
    Mesh m = before;
    EXPECT_THROW(multi_face_handle(m, faces, p), InvalidInput) << what;
    EXPECT_EQ(m, before) << what;
  };
  const auto& f = s.inner;
  refused({f[0], f[1]}, {}, "two faces");
  refused({}, {}, "no face");
  refused({f[0], f[1], f[0]}, {}, "a face twice");
  refused({f[0], f[1], FaceId(9999)}, {}, "a face that does not exist");
  refused(f, {.scale = 5.5}, "scale above 5");
  refused(f, {.scale = -1}, "scale below 0");
  refused(f, {.extrude_distance = 2.5}, "distance above 2");
  refused(f, {.scale = 0}, "all points at one place: no hull");
  refused({f[0], f[1], f[2]}, {.method = MultiFaceHandleMethod::ClosestEdge, .scale = 7},
          "scale checked for both methods");
  // The top faces of three cubes in a row: their moved points all lie in z = 1.5, no solid hull.
  const Mesh row = cubes({{{0, 0, 0}}, {{3, 0, 0}}, {{6, 0, 0}}});
  std::vector<FaceId> tops{face_at(row, {0, 0, 1}, {0, 0, 1}), face_at(row, {3, 0, 1}, {0, 0, 1}),
                           face_at(row, {6, 0, 1}, {0, 0, 1})};
  Mesh m = row;
  EXPECT_THROW(multi_face_handle(m, tops), InvalidInput);
  EXPECT_EQ(m, row);
  // A point-sphere is not a face.
  Mesh p = before;
  const FaceId lone = p.create_vertex({0, 0, 0}).face;
  const Mesh with_lone = p;
  EXPECT_THROW(multi_face_handle(p, {f[0], f[1], lone}), InvalidInput);
  EXPECT_EQ(p, with_lone);
}

TEST(MultiFaceHandle, CommandLineForm) {
  Registry reg;
  register_highgenus_operators(reg);
  const OperatorSpec* spec = reg.find("multi-face-handle");
  ASSERT_NE(spec, nullptr);
  EXPECT_EQ(spec->category, "High genus");
  SixCubes s;
  std::string list;
  for (FaceId f : s.inner) list += (list.empty() ? "" : ";") + std::to_string(rank_of(s.mesh, f));
  Mesh m = s.mesh;
  run_operator(*spec, m, parse_params(*spec, m, {{"faces", list}}));
  EXPECT_EQ(counts(m), (Counts{72, 144, 74, 1, 0}));
  Mesh c = three_cubes();
  std::string three;
  for (FaceId f : three_inner(c)) three += (three.empty() ? "" : ";") + std::to_string(rank_of(c, f));
  run_operator(*spec, c, parse_params(*spec, c, {{"faces", three}, {"method", "closest-edge"}}));
  EXPECT_EQ(counts(c), (Counts{24, 42, 20, 1, 0}));
  // Refusals through the registry leave the mesh as it was.
  for (const auto& raw : std::vector<std::map<std::string, std::string>>{
           {{"faces", "0;1"}}, {{"faces", list}, {"scale", "6"}}, {{"faces", list}, {"method", "nearest"}}}) {
    Mesh x = s.mesh;
    EXPECT_THROW(run_operator(*spec, x, parse_params(*spec, x, raw)), InvalidInput);
    EXPECT_EQ(x, s.mesh);
  }
}

}  // namespace
}  // namespace topmod::testing
