// Selection operations, with counts derived from the meshes' structure.
#include "doc/selection.h"

#include <gtest/gtest.h>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

Selection faces(std::vector<uint32_t> ids) {
  Selection s;
  for (uint32_t i : ids) s.faces.push_back(FaceId(i));
  return s;
}
std::vector<uint32_t> ids(const std::vector<FaceId>& fs) {
  std::vector<uint32_t> v;
  for (FaceId f : fs) v.push_back(f.idx);
  std::sort(v.begin(), v.end());
  return v;
}

// The cube: face 0 on top (y = 1), face 5 at the bottom, faces 1..4 around.
TEST(Selection, AllNoneInverse) {
  Mesh m = cube_mesh();
  EXPECT_EQ(select_all(m, Selection{}).faces.size(), 6u);
  Selection v;
  v.mode = SelectionMode::Vertices;
  EXPECT_EQ(select_all(m, v).vertices.size(), 8u);
  EXPECT_TRUE(select_none(faces({0, 1})).empty());
  EXPECT_EQ(ids(select_inverse(m, faces({0, 5})).faces), (std::vector<uint32_t>{1, 2, 3, 4}));
}

TEST(Selection, GrowAndShrinkOnTheCube) {
  Mesh m = cube_mesh();
  // The top face's neighbours across edges are the four side faces.
  EXPECT_EQ(ids(select_grow(m, faces({0})).faces), (std::vector<uint32_t>{0, 1, 2, 3, 4}));
  // Shrinking that drops the sides (each touches the unselected bottom).
  EXPECT_EQ(ids(select_shrink(m, faces({0, 1, 2, 3, 4})).faces), (std::vector<uint32_t>{0}));
  // A closed mesh's full selection does not shrink.
  EXPECT_EQ(select_shrink(m, faces({0, 1, 2, 3, 4, 5})).faces.size(), 6u);
  // Order of picking is kept, growth follows.
  EXPECT_EQ(select_grow(m, faces({3})).faces.front(), FaceId(3));
  // Vertices: vertex 0 has valence 3.
  Selection v;
  v.mode = SelectionMode::Vertices;
  v.vertices = {VertexId(0)};
  EXPECT_EQ(select_grow(m, v).vertices.size(), 4u);
  EXPECT_TRUE(select_shrink(m, select_grow(m, v)).vertices.empty() ||
              select_shrink(m, select_grow(m, v)).vertices.size() < 4u);
  // Edges: an edge touches 2 + 2 others at its ends (valence 3).
  Selection e;
  e.mode = SelectionMode::Edges;
  e.edges = {EdgeId(0)};
  EXPECT_EQ(select_grow(m, e).edges.size(), 5u);
}

TEST(Selection, ConnectedSelectsWholeComponents) {
  Mesh m = cube_mesh();
  m.create_vertex({5, 5, 5});  // a second component: a point-sphere
  EXPECT_EQ(select_connected(m, faces({2})).faces.size(), 6u);
  Selection s = faces({6});  // the point-sphere's face
  EXPECT_EQ(ids(select_connected(m, s).faces), (std::vector<uint32_t>{6}));
}

TEST(Selection, EdgeLoopsAndRingsOnATorusGrid) {
  // A 6 x 4 torus of quads, all vertices of valence 4: every loop closes after 6 or 4
  // edges, and the ring through an edge runs the other way round.
  const int n = 6, k = 4;
  Mesh m = torus_mesh(n, k);
  for (EdgeId e : m.edges()) {
    const auto loop = edge_loop(m, e), ring = edge_ring(m, e);
    EXPECT_EQ(loop.size() * ring.size(), size_t(n * k)) << e.idx;
    EXPECT_EQ(loop.size() + ring.size(), size_t(n + k)) << e.idx;
    EXPECT_EQ(loop.front().idx <= m.edge_capacity(), true);
    // Consecutive loop edges share a vertex; ring edges share none.
    for (size_t i = 0; i + 1 < loop.size(); ++i) {
      const VertexId a0 = m.edge_vertex(loop[i], 0), a1 = m.edge_vertex(loop[i], 1);
      const VertexId b0 = m.edge_vertex(loop[i + 1], 0), b1 = m.edge_vertex(loop[i + 1], 1);
      EXPECT_TRUE(a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1);
    }
    Selection s;
    s.mode = SelectionMode::Edges;
    s.edges = {e};
    EXPECT_EQ(select_face_loop(m, s).faces.size(), ring.size());
  }
}

TEST(Selection, EdgeLoopStopsAtOtherValences) {
  // On the cube every vertex has valence 3: the loop is the edge alone.
  Mesh m = cube_mesh();
  EXPECT_EQ(edge_loop(m, EdgeId(0)).size(), 1u);
  // The ring goes round the cube: 4 parallel edges.
  EXPECT_EQ(edge_ring(m, EdgeId(0)).size(), 4u);
}

TEST(Selection, CheckerboardOnATorusGrid) {
  Mesh m = torus_mesh(6, 4);  // even sizes: a proper two-colouring exists
  Selection s = select_checkerboard(m, Selection{});
  EXPECT_EQ(s.faces.size(), 12u);
  std::vector<char> in(m.face_capacity(), 0);
  for (FaceId f : s.faces) in[f.idx] = 1;
  for (EdgeId e : m.edges()) {
    const FaceId a = m.face(m.side(e, 0)), b = m.face(m.side(e, 1));
    EXPECT_NE(in[a.idx], in[b.idx]) << "edge " << e.idx << " joins two faces of one colour";
  }
}

TEST(Selection, SimilarFindsFacesOfTheSameDegree) {
  Mesh m = cube_mesh();
  m.insert_edge(m.corner_at(FaceId(0), 0), m.corner_at(FaceId(0), 2));  // face 0 -> two triangles
  FaceId tri;
  for (FaceId f : m.faces())
    if (m.degree(f) == 3) tri = f;
  Selection s;
  s.faces = {tri};
  const Selection r = select_similar(m, s);
  EXPECT_EQ(r.faces.size(), 2u);
  for (FaceId f : r.faces) EXPECT_EQ(m.degree(f), 3u);
  Selection v;
  v.mode = SelectionMode::Vertices;
  v.vertices = {m.vertex(m.corner_at(FaceId(0), 0))};  // valence 4 now
  EXPECT_EQ(select_similar(m, v).vertices.size(), 2u);
}

TEST(Selection, ToggleAndPrune) {
  Mesh m = cube_mesh();
  Selection s;
  EXPECT_TRUE(s.toggle(FaceId(2)));
  EXPECT_TRUE(s.toggle(FaceId(4)));
  EXPECT_FALSE(s.toggle(FaceId(2)));
  EXPECT_EQ(s.faces, (std::vector<FaceId>{FaceId(4)}));
  s.faces.push_back(FaceId(1));
  m.delete_edge(EdgeId(0));  // frees face 1
  s.prune(m);
  EXPECT_EQ(s.faces, (std::vector<FaceId>{FaceId(4)}));
}

// ---- conversions between kinds ------------------------------------------------------------
// The cube's faces by their vertices (support/mesh_fixtures.cpp): f0 (0 1 2 3) on top,
// f1 (4 5 1 0), f2 (5 6 2 1), f3 (6 7 3 2), f4 (7 4 0 3), f5 (7 6 5 4).

// An edge (or corner's side) by its two end vertices, smaller first.
std::pair<uint32_t, uint32_t> ends(const Mesh& m, EdgeId e) {
  const uint32_t a = m.edge_vertex(e, 0).idx, b = m.edge_vertex(e, 1).idx;
  return {std::min(a, b), std::max(a, b)};
}
std::vector<std::pair<uint32_t, uint32_t>> edge_ends(const Mesh& m, const std::vector<EdgeId>& es) {
  std::vector<std::pair<uint32_t, uint32_t>> v;
  for (EdgeId e : es) v.push_back(ends(m, e));
  return v;
}
EdgeId edge_of(const Mesh& m, uint32_t a, uint32_t b) {
  for (EdgeId e : m.edges())
    if (ends(m, e) == std::pair{std::min(a, b), std::max(a, b)}) return e;
  return EdgeId();
}
template <class Id>
std::vector<uint32_t> raw(const std::vector<Id>& xs) {
  std::vector<uint32_t> v;
  for (Id x : xs) v.push_back(x.idx);
  return v;
}

TEST(SelectionConvert, FacesToTheirEdgesVerticesAndCornersInOrderEachOnce) {
  const Mesh m = cube_mesh();
  const Selection top_and_side = faces({0, 1});
  // Vertices in the order the faces are walked: f0's four, then f1's two new ones.
  EXPECT_EQ(raw(convert_selection(m, top_and_side, SelectionMode::Vertices).vertices),
            (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  // Edges: f0's four sides, then f1's three not shared with f0 (0-1 comes once).
  using E = std::vector<std::pair<uint32_t, uint32_t>>;
  EXPECT_EQ(edge_ends(m, convert_selection(m, top_and_side, SelectionMode::Edges).edges),
            (E{{0, 1}, {1, 2}, {2, 3}, {0, 3}, {4, 5}, {1, 5}, {0, 4}}));
  // Corners: all eight, each of its own face.
  const Selection corners = convert_selection(m, top_and_side, SelectionMode::Corners);
  ASSERT_EQ(corners.corners.size(), 8u);
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(m.face(corners.corners[i]).idx, i < 4 ? 0u : 1u);
  EXPECT_EQ(corners.mode, SelectionMode::Corners);
}

TEST(SelectionConvert, EdgesVerticesAndCornersToTheOtherKinds) {
  const Mesh m = cube_mesh();
  Selection edge;
  edge.mode = SelectionMode::Edges;
  edge.edges = {edge_of(m, 0, 1)};
  ASSERT_TRUE(edge.edges[0].valid());
  // The edge 0-1 lies between the top face and face 1.
  EXPECT_EQ(ids(convert_selection(m, edge, SelectionMode::Faces).faces), (std::vector<uint32_t>{0, 1}));
  std::vector<uint32_t> ends01 = raw(convert_selection(m, edge, SelectionMode::Vertices).vertices);
  std::sort(ends01.begin(), ends01.end());
  EXPECT_EQ(ends01, (std::vector<uint32_t>{0, 1}));
  const Selection sides = convert_selection(m, edge, SelectionMode::Corners);
  ASSERT_EQ(sides.corners.size(), 2u);
  EXPECT_NE(m.vertex(sides.corners[0]), m.vertex(sides.corners[1]));  // one side each way
  EXPECT_EQ(m.edge(sides.corners[0]), edge.edges[0]);
  EXPECT_EQ(m.edge(sides.corners[1]), edge.edges[0]);

  // Vertex 0 is a corner of f0, f1 and f4; its edges run to 1, 3 and 4.
  Selection vertex;
  vertex.mode = SelectionMode::Vertices;
  vertex.vertices = {VertexId(0)};
  EXPECT_EQ(ids(convert_selection(m, vertex, SelectionMode::Faces).faces), (std::vector<uint32_t>{0, 1, 4}));
  auto around = edge_ends(m, convert_selection(m, vertex, SelectionMode::Edges).edges);
  std::sort(around.begin(), around.end());
  EXPECT_EQ(around, (std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}, {0, 3}, {0, 4}}));
  EXPECT_EQ(convert_selection(m, vertex, SelectionMode::Corners).corners.size(), 3u);

  // A corner: its vertex, the edge its side belongs to, its face.
  Selection corner;
  corner.mode = SelectionMode::Corners;
  corner.corners = {m.first_corner(FaceId(0))};
  const CornerId c = corner.corners[0];
  EXPECT_EQ(convert_selection(m, corner, SelectionMode::Vertices).vertices, std::vector<VertexId>{m.vertex(c)});
  EXPECT_EQ(convert_selection(m, corner, SelectionMode::Edges).edges, std::vector<EdgeId>{m.edge(c)});
  EXPECT_EQ(convert_selection(m, corner, SelectionMode::Faces).faces, std::vector<FaceId>{FaceId(0)});
}

TEST(SelectionConvert, AllFacesGiveEveryElementOnceAndBackAgain) {
  const Mesh m = torus_mesh(6, 5);
  const Selection all = select_all(m, Selection{});
  EXPECT_EQ(convert_selection(m, all, SelectionMode::Edges).edges.size(), m.num_edges());
  EXPECT_EQ(convert_selection(m, all, SelectionMode::Vertices).vertices.size(), m.num_vertices());
  EXPECT_EQ(convert_selection(m, all, SelectionMode::Corners).corners.size(), m.num_corners());
  // Every vertex touches a face: back to faces gives them all.
  const Selection verts = convert_selection(m, all, SelectionMode::Vertices);
  EXPECT_EQ(convert_selection(m, verts, SelectionMode::Faces).faces.size(), m.num_faces());
  // The same mode is the same selection; dead handles are skipped.
  EXPECT_EQ(convert_selection(m, all, SelectionMode::Faces), all);
  Selection dead = faces({0, 9999});
  EXPECT_EQ(convert_selection(m, dead, SelectionMode::Vertices).vertices.size(), m.degree(FaceId(0)));
}

// A face loop from faces: through a face and the next selected one across their shared
// edge. On a 6 x 5 torus of quads the loops run 6 faces one way and 5 the other, so the
// four neighbours of a face give loops of alternating lengths, each holding both faces.
TEST(SelectionFaceLoop, FromTwoNeighbouringFacesAndFromOne) {
  const Mesh m = torus_mesh(6, 5);
  const FaceId f(0);
  std::vector<size_t> lengths;
  for (CornerId c : m.face_corners(f)) {
    const FaceId g = m.face(m.mate(c));
    const Selection loop = select_face_loop(m, faces({f.idx, g.idx}));
    EXPECT_TRUE(loop.contains(f) && loop.contains(g));
    lengths.push_back(loop.faces.size());
  }
  ASSERT_EQ(lengths.size(), 4u);
  EXPECT_EQ(lengths[0], lengths[2]);
  EXPECT_EQ(lengths[1], lengths[3]);
  EXPECT_EQ(std::min(lengths[0], lengths[1]), 5u);
  EXPECT_EQ(std::max(lengths[0], lengths[1]), 6u);
  // One face alone: across its first edge, the same loop as with that neighbour.
  const FaceId first_neighbour = m.face(m.mate(m.first_corner(f)));
  EXPECT_EQ(ids(select_face_loop(m, faces({f.idx})).faces),
            ids(select_face_loop(m, faces({f.idx, first_neighbour.idx})).faces));
}

TEST(SelectionSimilar, FacesOfSimilarAreaAndOfTheSameColour) {
  // A pentagonal prism of radius 1 and height 1: its two pentagons (area 2.38) and five
  // side quads (2 sin 36 = 1.18 wide, area 1.18).
  const Mesh prism = prism_mesh(5);
  FaceId pentagon, quad;
  for (FaceId f : prism.faces()) (prism.degree(f) == 5 ? pentagon : quad) = f;
  EXPECT_EQ(select_similar_area(prism, faces({pentagon.idx})).faces.size(), 2u);
  EXPECT_EQ(select_similar_area(prism, faces({quad.idx})).faces.size(), 5u);
  EXPECT_EQ(select_similar_area(prism, faces({quad.idx, pentagon.idx})).faces.size(), 7u);

  Mesh cube = cube_mesh();
  const uint32_t red = cube.add_material("red");
  cube.set_material(FaceId(0), red);
  cube.set_material(FaceId(5), red);
  EXPECT_EQ(ids(select_same_material(cube, faces({5})).faces), (std::vector<uint32_t>{0, 5}));
  EXPECT_EQ(ids(select_same_material(cube, faces({2})).faces), (std::vector<uint32_t>{1, 2, 3, 4}));
}

}  // namespace
}  // namespace topmod::testing
