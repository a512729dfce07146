// Basic editing operators (operators.md 1.5-1.17): exact counts, validate() after every
// application, genus, geometry, and refusals that leave the mesh unchanged.
#include "ops/basics.h"

#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "ops/local_meshes.h"
#include "ops/local_operators.h"

namespace topmod::testing {
namespace {

const OperatorSpec& op(const std::string& name) { return local_op(name); }

// Distinct faces on the two sides of e.
int adjacent_triangles(const Mesh& m, EdgeId e) {
  FaceId a = m.face(m.side(e, 0)), b = m.face(m.side(e, 1));
  int t = m.degree(a) == 3;
  if (b != a) t += m.degree(b) == 3;
  return t;
}

// ---- collapse-edge ----------------------------------------------------------------------------

TEST(CollapseEdge, CubeEdgeMergesItsEndsAtTheMidpoint) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 0);
  VertexId v1 = m.edge_vertex(e, 0), v2 = m.edge_vertex(e, 1);
  const Vec3 mid = (m.position(v1) + m.position(v2)) * 0.5;
  const uint32_t d1 = m.valence(v1), d2 = m.valence(v2);
  auto r = collapse_edge(m, e);
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{7, 11, 6, 1, 0}));
  EXPECT_EQ(r.vertex, v1);
  EXPECT_FALSE(m.is_alive(v2));
  EXPECT_EQ(m.position(v1), mid);
  EXPECT_EQ(m.valence(v1), d1 + d2 - 2);
  // The two faces of the edge lose a corner: 4 quads and 2 triangles.
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 2}, {4, 4}}));
}

TEST(CollapseEdge, TrianglesNextToTheEdgeVanish) {
  Mesh m = tetrahedron_mesh();
  auto r = collapse_edge(m, edge_by_rank(m, 0));
  ASSERT_VALID(m);
  EXPECT_EQ(r.removed_2gons, 2);
  // Two triangles become 2-gons and are removed: 4/6/4 -> 3/3/2.
  EXPECT_EQ(counts(m), (Counts{3, 3, 2, 1, 0}));
}

TEST(CollapseEdge, EveryFixtureMeshKeepsItsGenus) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    for (uint32_t rank : {0u, 3u, 7u}) {
      Mesh m = m0;
      EdgeId e = edge_by_rank(m, rank % m.num_edges());
      const Counts c = counts(m);
      const int t = adjacent_triangles(m, e);
      collapse_edge(m, e);
      ASSERT_VALID(m);
      EXPECT_EQ(counts(m), (Counts{c.V - 1, c.E - 1 - t, c.F - t, c.components, c.genus}));
    }
  }
}

TEST(CollapseEdge, RepeatedCollapsesStayValid) {
  Mesh m = torus_mesh(6, 6);
  for (int i = 0; i < 12; ++i) {
    EdgeId e = edge_by_rank(m, uint32_t(5 * i) % m.num_edges());
    if (!can_collapse_edge(m, e)) continue;
    collapse_edge(m, e);
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m).genus, 1);
  }
}

TEST(CollapseEdge, AParallelEdgeIn2gonIsMergedIntoTheCollapse) {
  // The cube with edge 0-1 doubled: face 0 splits off the 2-gon (v0 v1).
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  auto d = m.insert_edge(m.corner_at(top, 0), m.corner_at(top, 1));
  ASSERT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
  collapse_edge(m, d.edge);
  ASSERT_VALID(m);
  // As collapsing the single edge: the 2-gon goes with its parallel edge.
  EXPECT_EQ(counts(m), (Counts{7, 11, 6, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 2}, {4, 4}}));
}

TEST(CollapseEdge, RefusesAnEndWithASelfLoop) {
  Mesh m = cube_mesh();
  const VertexId v0 = VertexId(0);
  // A loop at v0 through faces 0 and 1 (a handle).
  m.insert_edge(m.corner_at(face_by_rank(m, 0), 0), m.corner_at(face_by_rank(m, 1), 3));
  ASSERT_VALID(m);
  EdgeId e;
  for (CornerId c : m.vertex_corners(v0))
    if (m.vertex(m.next(c)) != v0) e = m.edge(c);
  ASSERT_TRUE(e.valid());
  // Orient the pick so that v0 is the end to re-hang.
  CornerId s = m.side(e, 0);
  if (m.vertex(s) == v0) {
    // edge_vertex(e, 1) must be v0: the other end's side is the primary one; find an edge
    // whose primary side ends at v0.
    for (CornerId c : m.vertex_corners(v0)) {
      CornerId mt = m.mate(c);
      if (m.vertex(m.next(c)) != v0 && m.is_primary(mt)) e = m.edge(mt);
    }
  }
  ASSERT_EQ(m.edge_vertex(e, 1), v0);
  EXPECT_FALSE(can_collapse_edge(m, e));
  const Mesh before = m;
  EXPECT_THROW(collapse_edge(m, e), InvalidInput);
  EXPECT_TRUE(m == before);
}

TEST(CollapseEdge, RefusesADeadEdgeAndLeavesTheMeshAlone) {
  Mesh m = cube_mesh();
  const Mesh before = m;
  EXPECT_THROW(collapse_edge(m, EdgeId(9999)), InvalidInput);
  EXPECT_TRUE(m == before);
  EXPECT_REFUSED(op("collapse-edge"), m, "edge=12");  // the cube has edges 0..11
  EXPECT_REFUSED(op("collapse-edge"), m, "edge=x");
  EXPECT_REFUSED(op("collapse-edge"), m, "face=1");  // wrong element kind
  EXPECT_REFUSED(op("collapse-edge"), m, "");        // edge= is required
}

// ---- subdivide-edge -----------------------------------------------------------------------------

TEST(SubdivideEdge, SplitsIntoEqualPieces) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 2);
  const Vec3 p1 = m.position(m.edge_vertex(e, 0)), p2 = m.position(m.edge_vertex(e, 1));
  FaceId f1 = m.face(m.side(e, 0)), f2 = m.face(m.side(e, 1));
  auto r = subdivide_edges(m, {e}, {3});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{10, 14, 6, 1, 0}));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size(), 2u);
  EXPECT_NEAR_VEC(m.position(r[0][0]), p1 + (p2 - p1) / 3.0, 1e-12);
  EXPECT_NEAR_VEC(m.position(r[0][1]), p1 + (p2 - p1) * (2.0 / 3.0), 1e-12);
  for (VertexId v : r[0]) EXPECT_EQ(m.valence(v), 2u);
  EXPECT_EQ(m.degree(f1), 6u);
  EXPECT_EQ(m.degree(f2), 6u);
}

TEST(SubdivideEdge, AllEdgesOnEveryFixtureMesh) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    Mesh m = m0;
    const Counts c = counts(m);
    run_text(op("subdivide-edge"), m, "edges=all,n=4");
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), (Counts{c.V + 3 * c.E, 4 * c.E, c.F, c.components, c.genus}));
    EXPECT_EQ(valences(m).at(2), size_t(3 * c.E));
  }
}

TEST(SubdivideEdge, RefusesBadPieceCounts) {
  Mesh m = cube_mesh();
  const Mesh before = m;
  EXPECT_THROW(subdivide_edges(m, {edge_by_rank(m, 0)}, {1}), InvalidInput);
  EXPECT_THROW(subdivide_edges(m, {edge_by_rank(m, 0), edge_by_rank(m, 0)}, {2}), InvalidInput);
  EXPECT_TRUE(m == before);
  EXPECT_REFUSED(op("subdivide-edge"), m, "edges=0,n=1");
  EXPECT_REFUSED(op("subdivide-edge"), m, "edges=0,n=2.5");
  EXPECT_REFUSED(op("subdivide-edge"), m, "edges=0;40");
}

// ---- splice-corners ------------------------------------------------------------------------------

TEST(SpliceCorners, CornersOfOppositeFacesMakeAHandle) {
  Mesh m = cube_mesh();
  CornerId c1 = m.corner_at(face_by_rank(m, 0), 0), c2 = m.corner_at(face_by_rank(m, 5), 0);
  const Vec3 mid = (m.position(m.vertex(c1)) + m.position(m.vertex(c2))) * 0.5;
  auto r = splice_corners(m, c1, c2);
  ASSERT_VALID(m);
  // V-1, F-1, E unchanged: genus 1.
  EXPECT_EQ(counts(m), (Counts{7, 12, 5, 1, 1}));
  EXPECT_FALSE(r.same_face);
  EXPECT_EQ(m.position(r.vertex), mid);
}

TEST(SpliceCorners, CornersOfOneFacePinchIt) {
  Mesh m = prism_mesh(7);
  FaceId top = face_by_rank(m, 1);
  ASSERT_EQ(m.degree(top), 7u);
  auto r = splice_corners(m, m.corner_at(top, 0), m.corner_at(top, 3));
  ASSERT_VALID(m);
  // V-1, F+1: the heptagon becomes a triangle and a quad sharing a vertex (the new
  // edge's two faces, a quad and a pentagon, each lose a corner).
  EXPECT_EQ(counts(m), (Counts{13, 21, 10, 1, 0}));
  EXPECT_TRUE(r.same_face);
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 1}, {4, 8}, {7, 1}}));
}

TEST(SpliceCorners, TwoComponentsFuse) {
  Mesh a = cube_mesh(), b = prism_mesh(5);
  PolygonMeshInput in;
  for (VertexId v : a.vertices()) in.positions.push_back(a.position(v));
  for (VertexId v : b.vertices()) in.positions.push_back(b.position(v) + Vec3(5, 0, 0));
  for (FaceId f : a.faces()) {
    auto vs = face_vertices(a, f);
    std::vector<uint32_t> idx;
    for (VertexId v : vs) idx.push_back(v.idx);
    in.add_face(idx.begin(), idx.end());
  }
  for (FaceId f : b.faces()) {
    auto vs = face_vertices(b, f);
    std::vector<uint32_t> idx;
    for (VertexId v : vs) idx.push_back(v.idx + 8);
    in.add_face(idx.begin(), idx.end());
  }
  Mesh m = build_polygon_mesh(in);
  ASSERT_EQ(counts(m), (Counts{18, 27, 13, 2, 0}));
  splice_corners(m, m.corner_at(face_by_rank(m, 0), 0), m.corner_at(face_by_rank(m, 7), 0));
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{17, 27, 12, 1, 0}));
}

TEST(SpliceCorners, NeighbouringVerticesLeaveTheirEdgeAsALoop) {
  Mesh m = cube_mesh();
  // Vertex 0 in face 0 and vertex 1 in face 2 (5 6 2 1): the edge 0-1 becomes a loop.
  FaceId f2 = face_by_rank(m, 2);
  ASSERT_EQ(m.vertex(m.corner_at(f2, 3)), VertexId(1));
  splice_corners(m, m.corner_at(face_by_rank(m, 0), 0), m.corner_at(f2, 3));
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{7, 12, 5, 1, 1}));
}

TEST(SpliceCorners, RefusesWhatItCannotIdentify) {
  Mesh m = cube_mesh();
  const Mesh before = m;
  FaceId f = face_by_rank(m, 0);
  EXPECT_THROW(splice_corners(m, m.corner_at(f, 0), m.corner_at(f, 0)), InvalidInput);
  EXPECT_THROW(splice_corners(m, m.corner_at(f, 0), m.corner_at(f, 1)), InvalidInput);
  EXPECT_TRUE(m == before);
  const OperatorSpec& s = op("splice-corners");
  EXPECT_REFUSED(s, m, "f1=0,c1=0,f2=0,c2=0");  // the same corner
  EXPECT_REFUSED(s, m, "f1=0,c1=0,f2=0,c2=1");  // joined by an edge
  EXPECT_REFUSED(s, m, "f1=0,c1=0,f2=1,c2=3");  // face 1's corner 3 is at the same vertex (0)
  EXPECT_REFUSED(s, m, "f1=0,c1=4,f2=5,c2=0");  // a quad has corners 0..3
  EXPECT_REFUSED(s, m, "f1=0,c1=0");            // c2 missing
}

// ---- connect-edges ------------------------------------------------------------------------------

TEST(ConnectEdges, SidesOfTwoFacesGetAQuad) {
  Mesh m = cube_mesh();
  auto r = run_text(op("connect-edges"), m, "f1=0,c1=0,f2=5,c2=2");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 14, 6, 1, 1}));
  ASSERT_EQ(r.edges.size(), 2u);
  // The bridging quad (v c1, v nx c1, v c2, v nx c2) uses both new edges.
  FaceId q = m.face(m.side(r.edges[0], 0));
  if (m.degree(q) != 4) q = m.face(m.side(r.edges[0], 1));
  EXPECT_EQ(m.degree(q), 4u);
}

TEST(ConnectEdges, OnEveryFixtureMesh) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    Mesh m = m0;
    const Counts c = counts(m);
    FaceId a = face_by_rank(m, 0), b = face_by_rank(m, uint32_t(m.num_faces() - 1));
    connect_edges(m, m.first_corner(a), m.first_corner(b));
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), (Counts{c.V, c.E + 2, c.F, c.components, c.genus + 1}));
  }
}

TEST(ConnectEdges, RefusesConsecutiveSides) {
  Mesh m = cube_mesh();
  EXPECT_REFUSED(op("connect-edges"), m, "f1=0,c1=0,f2=0,c2=1");
  EXPECT_REFUSED(op("connect-edges"), m, "f1=0,c1=2,f2=0,c2=2");
  EXPECT_REFUSED(op("connect-edges"), m, "f1=9,c1=0,f2=0,c2=2");
}

// ---- cleanup-2gons, valence-2 vertices ------------------------------------------------------------

TEST(Cleanup2gons, RemovesEvery2gon) {
  Mesh m = cube_mesh();
  // Two 2-gons: doubled edges along two corners of the top face.
  FaceId top = face_by_rank(m, 0);
  m.insert_edge(m.corner_at(top, 0), m.corner_at(top, 1));
  m.insert_edge(m.corner_at(face_by_rank(m, 5), 0), m.corner_at(face_by_rank(m, 5), 1));
  ASSERT_EQ(degrees(m).at(2), 2u);
  auto r = run_text(op("cleanup-2gons"), m, "");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 6}}));
  EXPECT_EQ(r.message, "2 2-gon(s) removed");
}

TEST(RemoveValence2, UndoesEdgeSubdivision) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    Mesh m = m0;
    subdivide_edges(m,
                    [&] {
                      std::vector<EdgeId> es;
                      for (EdgeId e : m.edges()) es.push_back(e);
                      return es;
                    }(),
                    {3});
    EXPECT_EQ(remove_valence2_vertices(m), 2 * m0.num_edges());
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), counts(m0));
    EXPECT_EQ(degrees(m), degrees(m0));
    EXPECT_EQ(valences(m), valences(m0));
    for (VertexId v : m0.vertices()) EXPECT_EQ(m.position(v), m0.position(v));
  }
}

TEST(RemoveValence2, LeavesA2gonSpikeAlone) {
  // A dangling 2-gon: a sheet of two points has two vertices of valence 2 whose
  // neighbours in a face coincide.
  Mesh m;
  auto a = m.create_vertex({0, 0, 0}), b = m.create_vertex({1, 0, 0});
  m.insert_edge(a.corner, b.corner);
  m.insert_edge(a.corner, b.corner);
  const Mesh before = m;
  EXPECT_EQ(remove_valence2_vertices(m), 0u);
  EXPECT_TRUE(m == before);
}

TEST(SplitValence2, SlidesBothCopiesApart) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 0);
  const VertexId u = m.edge_vertex(e, 0), w = m.edge_vertex(e, 1);
  auto s = subdivide_edges(m, {e}, {2});
  const VertexId v = s[0][0];
  const Vec3 o = m.position(v);
  auto made = split_valence2_vertices(m, {0.25});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{10, 14, 6, 1, 0}));
  ASSERT_EQ(made.size(), 1u);
  // The two copies sit 0.25 from the old point, one toward each end of the edge.
  const Vec3 pu = m.position(u), pw = m.position(w);
  const Vec3 a = m.position(v), b = m.position(made[0]);
  EXPECT_NEAR(distance(a, o), 0.25, 1e-12);
  EXPECT_NEAR(distance(b, o), 0.25, 1e-12);
  // Both stay on the edge, on either side of the old point.
  EXPECT_NEAR(distance(a, pu) + distance(a, pw), distance(pu, pw), 1e-12);
  EXPECT_NEAR(distance(b, pu) + distance(b, pw), distance(pu, pw), 1e-12);
  EXPECT_NEAR(distance(a, b), 0.5, 1e-12);
  // Relative offset: a tenth of each edge (1 here).
  Mesh m2 = cube_mesh();
  auto s2 = subdivide_edges(m2, {edge_by_rank(m2, 0)}, {2});
  const Vec3 o2 = m2.position(s2[0][0]);
  auto made2 = split_valence2_vertices(m2, {});
  EXPECT_NEAR(distance(m2.position(s2[0][0]), o2), 0.1, 1e-12);
  EXPECT_NEAR(distance(m2.position(made2[0]), o2), 0.1, 1e-12);
  EXPECT_REFUSED(op("split-valence2-vertices"), m2, "offset=101");
}

// ---- subdivide-face / triangulate-face ----------------------------------------------------------------

TEST(SubdivideFace, OneCubeFaceIntoQuads) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  const Vec3 c = centroid(m, f);
  auto r = subdivide_faces(m, {f}, {true});
  ASSERT_VALID(m);
  // V+n+1, E+2n, F+n-1; the four neighbours gain a corner.
  EXPECT_EQ(counts(m), (Counts{13, 20, 9, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 5}, {5, 4}}));
  ASSERT_EQ(r.centers.size(), 1u);
  EXPECT_EQ(m.position(r.centers[0]), c);
  EXPECT_EQ(m.valence(r.centers[0]), 4u);
  EXPECT_EQ(r.faces.size(), 4u);
  for (FaceId q : r.faces) EXPECT_EQ(m.degree(q), 4u);
  for (VertexId e : r.edge_points) EXPECT_EQ(m.valence(e), 3u);
}

TEST(SubdivideFace, OneCubeFaceIntoTriangles) {
  Mesh m = cube_mesh();
  auto r = run_text(op("triangulate-face"), m, "faces=0");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 16, 9, 1, 0}));
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 4}, {4, 5}}));
  EXPECT_EQ(r.faces.size(), 4u);
}

TEST(SubdivideFace, SharedEdgesAreSplitOnce) {
  Mesh m = cube_mesh();
  // Faces 0 and 1 share an edge: 7 distinct edges, two centres.
  subdivide_faces(m, {face_by_rank(m, 0), face_by_rank(m, 1)});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8 + 7 + 2, 12 + 7 + 8, 6 + 6, 1, 0}));
}

TEST(SubdivideFace, AllFacesOfEveryFixtureMesh) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    const Counts c = counts(m0);
    Mesh q = m0;
    run_text(op("subdivide-face"), q, "faces=all");
    ASSERT_VALID(q);
    // Linear vertex insertion: V+E+F, 4E, 2E, all quads.
    EXPECT_EQ(counts(q), (Counts{c.V + c.E + c.F, 4 * c.E, 2 * c.E, c.components, c.genus}));
    EXPECT_EQ(degrees(q), (std::map<uint32_t, size_t>{{4, size_t(2 * c.E)}}));
    Mesh t = m0;
    run_text(op("subdivide-face"), t, "faces=all,use-quads=false");
    ASSERT_VALID(t);
    EXPECT_EQ(counts(t), (Counts{c.V + c.F, 3 * c.E, 2 * c.E, c.components, c.genus}));
  }
}

TEST(SubdivideFace, CentreTakesTheMeanAttributes) {
  Mesh m = cube_mesh();
  m.enable_texcoords();
  FaceId f = face_by_rank(m, 2);
  int i = 0;
  Vec2 mean;
  for (CornerId c : m.face_corners(f)) {
    m.set_texcoord(c, {double(i), double(i * i)});
    mean += Vec2(double(i), double(i * i)) / 4.0;
    ++i;
  }
  auto r = subdivide_faces(m, {f}, {true});
  for (CornerId c : m.vertex_corners(r.centers[0])) EXPECT_EQ(m.texcoord(c), mean);
}

TEST(SubdivideFace, Refusals) {
  Mesh m = cube_mesh();
  EXPECT_REFUSED(op("subdivide-face"), m, "faces=6");
  EXPECT_REFUSED(op("subdivide-face"), m, "faces=0;0");
  EXPECT_REFUSED(op("subdivide-face"), m, "faces=0,use-quads=maybe");
  EXPECT_REFUSED(op("triangulate-face"), m, "faces=-1");
}

// ---- reorder-face, reverse-orientation ------------------------------------------------------------------

TEST(ReorderFace, MovesTheFirstCornerOnly) {
  Mesh m = cube_mesh();
  const auto cycles = corner_cycles(m);
  FaceId f = face_by_rank(m, 3);
  CornerId c = m.corner_at(f, 2);
  run_text(op("reorder-face"), m, "f1=3,c1=2");
  ASSERT_VALID(m);
  EXPECT_EQ(m.first_corner(f), c);
  EXPECT_EQ(corner_cycles(m), cycles);
  EXPECT_REFUSED(op("reorder-face"), m, "f1=3,c1=4");
}

TEST(ReverseOrientation, FlipsEveryFaceAndKeepsGeometry) {
  for (auto& [name, m0] : fixture_meshes()) {
    SCOPED_TRACE(name);
    Mesh m = m0;
    run_text(op("reverse-orientation"), m, "");
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), counts(m0));
    EXPECT_NEAR(signed_volume(m), -signed_volume(m0), 1e-9);
    // Same vertex and face numbers (the fixture meshes are compact); each face reads
    // backwards from the same first vertex.
    for (FaceId f : m0.faces()) {
      auto a = face_vertices(m0, f), b = face_vertices(m, f);
      ASSERT_EQ(a.size(), b.size());
      for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(b[i], a[(a.size() - i) % a.size()]);
      EXPECT_NEAR_VEC(face_normal(m, f), -face_normal(m0, f), 1e-12);
    }
    for (VertexId v : m0.vertices()) EXPECT_EQ(m.position(v), m0.position(v));
    reverse_orientation(m);
    for (FaceId f : m0.faces()) EXPECT_EQ(face_vertices(m, f), face_vertices(m0, f));
  }
}

TEST(ReverseOrientation, KeepsPointSpheresAndAttributes) {
  Mesh m = cube_mesh();
  m.create_vertex({3, 3, 3});
  m.enable_texcoords();
  for (CornerId c : m.corners()) m.set_texcoord(c, {double(m.vertex(c).idx), double(m.face(c).idx)});
  reverse_orientation(m);
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 12, 7, 2, 0}));
  for (CornerId c : m.corners()) EXPECT_EQ(m.texcoord(c), Vec2(double(m.vertex(c).idx), double(m.face(c).idx)));
}

// ---- planarize, spheralize, smooth ------------------------------------------------------------------------

double max_planarity_error(const Mesh& m) {
  double worst = 0;
  for (FaceId f : m.faces()) {
    const Vec3 c = centroid(m, f), n = face_normal(m, f);
    for (CornerId x : m.face_corners(f)) worst = std::max(worst, std::fabs(dot(m.position(m.vertex(x)) - c, n)));
  }
  return worst;
}

TEST(Planarize, FlattensABentFace) {
  Mesh m = cube_mesh();
  m.set_position(VertexId(0), {1.3, 1.2, 0.9});
  const double before = max_planarity_error(m);
  run_text(op("planarize"), m, "");
  ASSERT_VALID(m);
  EXPECT_LT(max_planarity_error(m), 0.5 * before);
  Mesh cube = cube_mesh();
  planarize(cube);
  for (VertexId v : cube.vertices()) EXPECT_NEAR_VEC(cube.position(v), cube_mesh().position(v), 1e-12);
}

TEST(Spheralize, PutsEveryVertexOnASphereAroundTheCentroid) {
  Mesh m = torus_mesh();
  transform(m, {}, {}, {{5, -2, 1}, {}, {1, 1, 1}});
  Vec3 c;
  for (VertexId v : m.vertices()) c += m.position(v) / double(m.num_vertices());
  run_text(op("spheralize"), m, "radius=2.5");
  for (VertexId v : m.vertices()) EXPECT_NEAR(distance(m.position(v), c), 2.5, 1e-12);
  EXPECT_REFUSED(op("spheralize"), m, "radius=0");
}

TEST(Smooth, RelaxesTangentiallyOnly) {
  Mesh m = cube_mesh();
  auto r = subdivide_faces(m, {face_by_rank(m, 0)}, {true});
  const VertexId c = r.centers[0];
  m.set_position(c, {0.3, 1, 0.2});
  // The displaced centre slides back toward the mean of its four quads' centroids
  // (centre / 4 here), inside its plane y = 1.
  run_text(op("smooth"), m, "");
  ASSERT_VALID(m);
  const Vec3 p = m.position(c);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_LT(std::hypot(p.x, p.z), 0.5 * std::hypot(0.3, 0.2));
  Mesh cube = cube_mesh();
  smooth(cube);
  for (VertexId v : cube.vertices()) EXPECT_NEAR_VEC(cube.position(v), cube_mesh().position(v), 1e-12);
}

// ---- transform ----------------------------------------------------------------------------------------

TEST(Transform, RotatesXThenYAboutTheCentroid) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);  // the y = 1 face, centroid (0, 1, 0)
  const Mesh before = m;
  run_text(op("transform"), m, "faces=0,rotate=90;90;0");
  ASSERT_VALID(m);
  // Rx(90): (x,y,z) -> (x,-z,y); then Ry(90): (x,y,z) -> (z,y,-x).
  const Vec3 c{0, 1, 0};
  for (CornerId x : before.face_corners(top)) {
    const VertexId v = before.vertex(x);
    const Vec3 d = before.position(v) - c;
    const Vec3 rx{d.x, -d.z, d.y};
    const Vec3 ry{rx.z, rx.y, -rx.x};
    EXPECT_NEAR_VEC(m.position(v), c + ry, 1e-12);
  }
  // Vertices outside the selection stay.
  for (CornerId x : before.face_corners(face_by_rank(before, 5)))
    EXPECT_EQ(m.position(before.vertex(x)), before.position(before.vertex(x)));
}

TEST(Transform, ScalesAndTranslatesTheWholeMeshByDefault) {
  Mesh m = cube_mesh();
  run_text(op("transform"), m, "scale=1;2;3,translate=1;0;-1");
  for (VertexId v : m.vertices()) {
    const Vec3 p = cube_mesh().position(v);
    EXPECT_NEAR_VEC(m.position(v), Vec3(p.x + 1, 2 * p.y, 3 * p.z - 1), 1e-12);
  }
  Mesh s = cube_mesh();
  run_text(op("transform"), s, "vertices=0;6,scale=2");
  // Centroid of vertices 0 (1,1,1) and 6 (-1,-1,-1) is the origin.
  EXPECT_NEAR_VEC(s.position(VertexId(0)), Vec3(2, 2, 2), 1e-12);
  EXPECT_NEAR_VEC(s.position(VertexId(6)), Vec3(-2, -2, -2), 1e-12);
  EXPECT_EQ(s.position(VertexId(1)), cube_mesh().position(VertexId(1)));
}

TEST(Transform, Refusals) {
  Mesh m = cube_mesh();
  const OperatorSpec& t = op("transform");
  EXPECT_REFUSED(t, m, "scale=0");
  EXPECT_REFUSED(t, m, "rotate=1;2");
  EXPECT_REFUSED(t, m, "rotate=720;0;0");
  EXPECT_REFUSED(t, m, "vertices=8");
  EXPECT_REFUSED(t, m, "translate=a;b;c");
  const Mesh before = m;
  EXPECT_THROW(transform(m, {VertexId(99)}, {}, {}), InvalidInput);
  EXPECT_THROW(transform(m, {}, {}, {{}, {}, {1, 0, 1}}), InvalidInput);
  EXPECT_TRUE(m == before);
}

// Each estimate is the face count of the run (the counts of operators.md 1.5-1.17).
TEST(Registry, BasicsEstimateTheFacesTheyMake) {
  Mesh digons = cube_mesh();
  const FaceId top = face_by_rank(digons, 0);
  digons.insert_edge(digons.corner_at(top, 0), digons.corner_at(top, 1));
  Mesh split = cube_mesh();
  run_text(op("subdivide-edge"), split, "edges=0;5,n=3");
  // Splicing the ends of the edge 0-1 leaves it a self-loop.
  Mesh looped = cube_mesh();
  run_text(op("splice-corners"), looped, "f1=0,c1=0,f2=2,c2=3");
  std::string loop_arg;
  for (EdgeId e : looped.edges())
    if (looped.is_self_loop(e)) loop_arg = "edge=" + std::to_string(rank_of(looped, e));
  ASSERT_FALSE(loop_arg.empty());
  const std::vector<EstimateCase> cases = {
      {"collapse-edge", cube_mesh(), "edge=0"},
      {"collapse-edge", tetrahedron_mesh(), "edge=2"},
      {"collapse-edge", prism_mesh(3), "edge=0"},
      {"collapse-edge", looped, loop_arg},
      {"subdivide-edge", cube_mesh(), "edges=all,n=3"},
      {"splice-corners", cube_mesh(), "f1=0,c1=0,f2=5,c2=0"},
      {"splice-corners", prism_mesh(7), "f1=1,c1=0,f2=1,c2=3"},
      {"connect-edges", cube_mesh(), "f1=0,c1=0,f2=5,c2=2"},
      {"cleanup-2gons", digons, ""},
      {"remove-valence2-vertices", split, ""},
      {"split-valence2-vertices", split, ""},
      {"subdivide-face", cube_mesh(), "faces=0;1"},
      {"subdivide-face", prism_mesh(7), "faces=all,use-quads=false"},
      {"triangulate-face", prism_mesh(5), "faces=0;3"},
      {"reorder-face", cube_mesh(), "f1=0,c1=2"},
      {"reverse-orientation", cube_mesh(), ""},
      {"planarize", cube_mesh(), ""},
      {"spheralize", cube_mesh(), "radius=2"},
      {"smooth", cube_mesh(), ""},
      {"transform", cube_mesh(), "faces=0,scale=2"},
  };
  expect_exact_estimates(cases);
  std::set<std::string> covered;
  for (const EstimateCase& c : cases) covered.insert(c.op);
  for (const OperatorSpec& s : local_registry().all())
    if (s.category == "Basics") {
      EXPECT_TRUE(covered.count(s.name)) << s.name;
    }
}

TEST(Registry, BasicsAreRegisteredOnce) {
  for (const char* name : {"collapse-edge", "subdivide-edge", "splice-corners", "connect-edges", "cleanup-2gons",
                           "remove-valence2-vertices", "split-valence2-vertices", "subdivide-face", "triangulate-face",
                           "reorder-face", "reverse-orientation", "planarize", "spheralize", "smooth", "transform"}) {
    const OperatorSpec* s = local_registry().find(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->category, "Basics");
  }
}

}  // namespace
}  // namespace topmod::testing
