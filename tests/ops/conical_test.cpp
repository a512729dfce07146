// Conical operators (operators.md section 3): plane cuts of edges, vertices and faces,
// the convex hull and its dual; counts, positions, validate() and refusals.
#include "ops/conical.h"

#include <gtest/gtest.h>

#include <random>

#include "dlfl/geometry.h"
#include "ops/basics.h"
#include "ops/extrude.h"
#include "ops/local_meshes.h"
#include "ops/local_operators.h"

namespace topmod::testing {
namespace {

const OperatorSpec& op(const std::string& name) { return local_op(name); }

bool has_vertex_at(const Mesh& m, const Vec3& p, double tol = 1e-9) {
  for (VertexId v : m.vertices())
    if (distance(m.position(v), p) < tol) return true;
  return false;
}

// ---- plane cuts ------------------------------------------------------------------------------------

TEST(CutVertices, TruncatesACubeCorner) {
  Mesh m = cube_mesh();
  const VertexId v = VertexId(0);  // (1, 1, 1)
  auto r = run_text(op("cut-vertices"), m, "vertices=0");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{10, 15, 7, 1, 0}));
  EXPECT_FALSE(m.is_alive(v) && m.position(v) == Vec3(1, 1, 1));
  // The cap: a triangle through the points a quarter along the three edges (length 2).
  ASSERT_EQ(r.faces.size(), 1u);
  EXPECT_EQ(m.degree(r.faces[0]), 3u);
  for (Vec3 p : {Vec3(0.5, 1, 1), Vec3(1, 0.5, 1), Vec3(1, 1, 0.5)}) EXPECT_TRUE(has_vertex_at(m, p));
  EXPECT_NEAR_VEC(face_normal(m, r.faces[0]), unit(Vec3(1, 1, 1)), 1e-12);
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 1}, {4, 3}, {5, 3}}));
}

TEST(CutVertices, EveryCubeCornerAtOnce) {
  Mesh m = cube_mesh();
  run_text(op("cut-vertices"), m, "vertices=all");
  ASSERT_VALID(m);
  // A truncated cube: 8 triangles, 6 octagons.
  EXPECT_EQ(counts(m), (Counts{24, 36, 14, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 8}, {8, 6}}));
}

TEST(CutVertices, OctahedronVertexBecomesASquare) {
  Mesh m = octahedron_mesh();
  run_text(op("cut-vertices"), m, "vertices=4,offset=0.5");
  ASSERT_VALID(m);
  // Valence 4: the cap is a quad, the four triangles at the vertex become quads.
  EXPECT_EQ(counts(m), (Counts{9, 16, 9, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 4}, {4, 5}}));
  for (Vec3 p : {Vec3(0.5, 0, 0.5), Vec3(-0.5, 0, 0.5), Vec3(0, 0.5, 0.5), Vec3(0, -0.5, 0.5)})
    EXPECT_TRUE(has_vertex_at(m, p));
}

TEST(CutEdges, ChamfersACubeEdge) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 0);
  const Vec3 a = m.position(m.edge_vertex(e, 0)), b = m.position(m.edge_vertex(e, 1));
  auto r = run_text(op("cut-edges"), m, "edges=0");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{10, 15, 7, 1, 0}));
  ASSERT_EQ(r.faces.size(), 1u);
  EXPECT_EQ(m.degree(r.faces[0]), 4u);
  // The cap runs parallel to the edge, through the points half a unit along the other
  // edges (a quarter of their length), which lie half a unit from the edge's line.
  const Vec3 dir = unit(b - a);
  for (CornerId c : m.face_corners(r.faces[0])) {
    const Vec3 p = m.position(m.vertex(c));
    const Vec3 from_line = (p - a) - dir * dot(p - a, dir);
    EXPECT_NEAR(length(from_line), 0.5, 1e-12);
  }
  EXPECT_FALSE(has_vertex_at(m, a));
  EXPECT_FALSE(has_vertex_at(m, b));
}

TEST(CutFaces, CutsASlabParallelToTheFace) {
  Mesh m = cube_mesh();
  auto r = run_text(op("cut-faces"), m, "faces=0,offset=0.25");
  ASSERT_VALID(m);
  // Same combinatorics; the top face (y = 1) now sits at y = 1 - 0.25 * 2.
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  ASSERT_EQ(r.faces.size(), 1u);
  for (CornerId c : m.face_corners(r.faces[0])) EXPECT_NEAR(m.position(m.vertex(c)).y, 0.5, 1e-12);
  EXPECT_NEAR_VEC(face_normal(m, r.faces[0]), Vec3(0, 1, 0), 1e-12);
  EXPECT_NEAR(signed_volume(m), 2 * 2 * 1.5, 1e-9);
}

TEST(CutFaces, GlobalCutsEveryComponentTheLocalOneOnlyItsOwn) {
  // Two cubes side by side along z: the plane y = 0.5 cuts both.
  Mesh a = cube_mesh();
  PolygonMeshInput in;
  for (int k = 0; k < 2; ++k)
    for (VertexId v : a.vertices()) in.positions.push_back(a.position(v) + Vec3(0, 0, 10.0 * k));
  for (int k = 0; k < 2; ++k)
    for (FaceId f : a.faces()) {
      std::vector<uint32_t> vs;
      for (VertexId v : face_vertices(a, f)) vs.push_back(v.idx + 8 * k);
      in.add_face(vs.begin(), vs.end());
    }
  const Mesh two = build_polygon_mesh(in);
  auto top_count = [](const Mesh& m, double z0) {
    int k = 0;
    for (VertexId v : m.vertices())
      if (std::fabs(m.position(v).z - z0) < 2 && std::fabs(m.position(v).y - 1) < 1e-12) ++k;
    return k;
  };
  Mesh local = two;
  run_text(op("cut-faces"), local, "faces=0");
  ASSERT_VALID(local);
  EXPECT_EQ(top_count(local, 0), 0);
  EXPECT_EQ(top_count(local, 10), 4);
  Mesh global = two;
  run_text(op("cut-faces"), global, "faces=0,global=true");
  ASSERT_VALID(global);
  EXPECT_EQ(counts(global), (Counts{16, 24, 12, 2, 0}));
  EXPECT_EQ(top_count(global, 0), 0);
  EXPECT_EQ(top_count(global, 10), 0);
}

TEST(PlaneCut, PeelThroughVerticesUsesThemAsCapCorners) {
  // The plane x + y + z = 1 passes through three cube corners exactly: they become the
  // cap's corners (no zero-length edges), the corner (1,1,1) goes.
  Mesh m = cube_mesh();
  auto r = peel(m, {1, 1, 1}, {1, 1, -1});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{7, 12, 7, 1, 0}));
  ASSERT_EQ(r.caps.size(), 1u);
  EXPECT_EQ(m.degree(r.caps[0]), 3u);
  EXPECT_TRUE(r.cut_vertices.empty());
  EXPECT_EQ(r.removed_vertices, 1u);
}

TEST(PlaneCut, TorusCutInHalfLosesItsHandle) {
  Mesh m = torus_mesh(8, 6);
  peel(m, {1, 0, 0}, {0.1, 0, 0});
  ASSERT_VALID(m);
  // Half a torus: a bent tube closed by two caps.
  EXPECT_EQ(counts(m).genus, 0);
  EXPECT_EQ(counts(m).components, 1);
  for (VertexId v : m.vertices()) EXPECT_LE(m.position(v).x, 0.1 + 1e-9);
}

TEST(PlaneCut, CutsOnEveryFixtureMeshStayValid) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    for (uint32_t rank : {0u}) {  // a strictly convex vertex on each of them
      Mesh m = m0;
      const Counts c = counts(m);
      // Each convex vertex of valence d: V + d - 1, E + d, F + 1.
      const VertexId v = vertex_by_rank(m, rank);
      const long d = m.valence(v);
      cut_vertices(m, {v}, {0.25, false});
      ASSERT_VALID(m);
      EXPECT_EQ(counts(m), (Counts{c.V + d - 1, c.E + d, c.F + 1, c.components, c.genus}));
    }
  }
}

TEST(PlaneCut, Refusals) {
  Mesh m = cube_mesh();
  EXPECT_REFUSED(op("cut-vertices"), m, "vertices=0,offset=3");
  EXPECT_REFUSED(op("cut-vertices"), m, "vertices=0,offset=0");  // the plane passes through the vertex
  EXPECT_REFUSED(op("cut-vertices"), m, "vertices=8");
  EXPECT_REFUSED(op("cut-vertices"), m, "faces=0");
  EXPECT_REFUSED(op("cut-edges"), m, "edges=12");
  EXPECT_REFUSED(op("cut-edges"), m, "edges=1,global=perhaps");
  EXPECT_REFUSED(op("cut-faces"), m, "faces=0;0");
  // A concave vertex: its plane's positive side does not hold it.
  Mesh dent = cube_mesh();
  dent.set_position(VertexId(0), {0.2, 0.2, 0.2});
  EXPECT_REFUSED(op("cut-vertices"), dent, "vertices=0");
  const Mesh before = m;
  EXPECT_THROW(local_cut(m, {0, 1, 0}, {0, 5, 0}, VertexId(0)), InvalidInput);
  EXPECT_THROW(cut_faces(m, {FaceId(40)}), InvalidInput);
  EXPECT_TRUE(m == before);
}

// ---- convex hull ----------------------------------------------------------------------------------

TEST(ConvexHull, OfACubeIsItsEightCornersTriangulated) {
  Mesh m = cube_mesh();
  run_text(op("convex-hull"), m, "");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 18, 12, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 12}}));
  EXPECT_NEAR(signed_volume(m), 8.0, 1e-12);
}

TEST(ConvexHull, DropsInteriorAndCoplanarPoints) {
  Mesh m = cube_mesh();
  // An apex pushed inside through the top face, and a face subdivided in its plane
  // (centre and edge midpoints on the hull's surface).
  stellate_faces(m, {face_by_rank(m, 0)}, {-0.5});
  subdivide_faces(m, {face_by_rank(m, 5)});
  ASSERT_EQ(counts(m).V, 8 + 1 + 5);
  run_text(op("convex-hull"), m, "");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m).V, 8);
  EXPECT_NEAR(signed_volume(m), 8.0, 1e-12);
}

TEST(ConvexHull, RandomPointsAreAllInside) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 400; ++i) pts.push_back({u(rng), u(rng), u(rng)});
    // Some on a sphere so that many are on the hull.
    for (int i = 0; i < 100; ++i) pts.push_back(unit(Vec3(u(rng), u(rng), u(rng))) * 1.5);
    Mesh h = convex_hull_mesh(pts);
    ASSERT_VALID(h);
    const Counts c = counts(h);
    EXPECT_EQ(c.genus, 0);
    EXPECT_EQ(c.E, 3 * c.V - 6);
    EXPECT_EQ(c.F, 2 * c.V - 4);
    for (FaceId f : h.faces()) {
      const Vec3 n = face_normal(h, f), p0 = h.position(h.vertex(h.first_corner(f)));
      for (const Vec3& p : pts) EXPECT_LE(dot(n, p - p0), 1e-9);
    }
    // Every point farther out than all the others along some direction is a hull vertex.
    for (Vec3 d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0.3, 0.4, -0.5)}) {
      const Vec3* best = &pts[0];
      for (const Vec3& p : pts)
        if (dot(p, d) > dot(*best, d)) best = &p;
      EXPECT_TRUE(has_vertex_at(h, *best, 1e-12));
    }
  }
}

TEST(ConvexHull, RefusesFlatOrTinyInput) {
  // All vertices in one plane: a flat sheet.
  Mesh flat = make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}, {3, 2, 1, 0}});
  EXPECT_REFUSED(op("convex-hull"), flat, "");
  EXPECT_REFUSED(op("dual-convex-hull"), flat, "");
  Mesh tiny = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
  EXPECT_REFUSED(op("convex-hull"), tiny, "");
  EXPECT_THROW(convex_hull_triangles({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}}), InvalidInput);
}

TEST(DualConvexHull, OfAnOctahedronIsACube) {
  Mesh m = octahedron_mesh();
  run_text(op("dual-convex-hull"), m, "");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  for (VertexId v : m.vertices()) {
    const Vec3 p = m.position(v);
    EXPECT_NEAR(std::fabs(p.x), 1, 1e-9);
    EXPECT_NEAR(std::fabs(p.y), 1, 1e-9);
    EXPECT_NEAR(std::fabs(p.z), 1, 1e-9);
  }
}

TEST(DualConvexHull, OfATetrahedronIsTheReflectedTetrahedron) {
  Mesh m = tetrahedron_mesh();
  const Mesh t = tetrahedron_mesh();
  dual_convex_hull(m);
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{4, 6, 4, 1, 0}));
  // Planes v_i . x = 3 (through v_i, normal v_i / sqrt 3) meet at -3 v_j.
  for (VertexId v : t.vertices()) EXPECT_TRUE(has_vertex_at(m, t.position(v) * -3.0));
}

// Each estimate is the face count of the run: a cap per cut edge or vertex, a cap in place of
// each cut face, 2V - 4 hull triangles for points in convex position, a face per hull vertex
// (for cuts that do not overlap).
TEST(Conical, EstimatesAreTheFacesTheyMake) {
  expect_exact_estimates({
      {"cut-edges", cube_mesh(), "edges=0;3"},
      {"cut-edges", prism_mesh(6), "edges=0,offset=0.2"},
      {"cut-vertices", cube_mesh(), "vertices=all"},
      {"cut-vertices", octahedron_mesh(), "vertices=0;1"},
      {"cut-faces", cube_mesh(), "faces=0"},
      {"cut-faces", prism_mesh(5), "faces=0;1,offset=0.1"},
      {"convex-hull", cube_mesh(), ""},
      {"convex-hull", octahedron_mesh(), ""},
      {"dual-convex-hull", octahedron_mesh(), ""},
      {"dual-convex-hull", tetrahedron_mesh(), ""},
  });
  // Where a cut takes off another's seed, that one is skipped: the estimate is then a bound.
  const auto [estimate, made] = estimated_and_made(op("cut-edges"), prism_mesh(6), "edges=all,offset=0.2");
  EXPECT_EQ(estimate, 8 + 18);
  EXPECT_LT(made, estimate);
}

}  // namespace
}  // namespace topmod::testing
