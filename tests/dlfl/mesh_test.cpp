// The four core operators, branch by branch, with exact counts.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

TEST(Builder, CubeHasExactCounts) {
  Mesh m = cube_mesh();
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(m.num_corners(), 24u);
  for (VertexId v : m.vertices()) EXPECT_EQ(m.valence(v), 3u);
  for (FaceId f : m.faces()) EXPECT_EQ(m.degree(f), 4u);
}

TEST(Builder, TorusHasGenusOne) {
  Mesh m = torus_mesh(5, 3);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{15, 30, 15, 1, 1}));
}

TEST(Builder, EdgesAreNumberedInOrderOfFirstAppearance) {
  Mesh m = cube_mesh();
  // Face 0 is (0 1 2 3): its four sides are the first four edges.
  std::vector<std::pair<uint32_t, uint32_t>> first;
  for (EdgeId e : m.edges()) {
    first.push_back({m.edge_vertex(e, 0).idx, m.edge_vertex(e, 1).idx});
    if (first.size() == 4) break;
  }
  EXPECT_EQ(first, (std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
}

TEST(CreateVertex, MakesAPointSphere) {
  Mesh m;
  auto r = m.create_vertex({1, 2, 3});
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{1, 0, 1, 1, 0}));
  EXPECT_TRUE(m.is_point_sphere(r.vertex));
  EXPECT_TRUE(m.is_point_sphere(r.face));
  EXPECT_EQ(m.position(r.vertex), Vec3(1, 2, 3));
  EXPECT_EQ(m.valence(r.vertex), 0u);
}

TEST(DeleteVertex, RefusesAVertexWithEdges) {
  Mesh m = cube_mesh();
  Mesh before = m;
  try {
    m.delete_vertex(VertexId(3));
    FAIL() << "expected a PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(m == before);
}

TEST(DeleteVertex, RemovesAPointSphereAndReusesItsSlots) {
  Mesh m = cube_mesh();
  Mesh before = m;
  auto r = m.create_vertex({5, 5, 5});
  m.delete_vertex(r.vertex);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  auto r2 = m.create_vertex({5, 5, 5});
  EXPECT_EQ(r2.vertex, r.vertex);
  EXPECT_EQ(r2.face, r.face);
  EXPECT_EQ(r2.corner, r.corner);
  (void)before;
}

TEST(InsertEdge, SplitsAFace) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  CornerId c1 = m.corner_at(f, 0), c2 = m.corner_at(f, 2);
  auto r = m.insert_edge(c1, c2);
  EXPECT_VALID(m);
  EXPECT_TRUE(r.split);
  EXPECT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
  EXPECT_EQ(m.degree(r.face), 3u);
  EXPECT_EQ(m.degree(r.other_face), 3u);
  // f keeps (c2 y.. c1*), the new face is (c1 x.. c2*).
  EXPECT_EQ(m.first_corner(r.other_face), c1);
  EXPECT_EQ(m.next(r.c1_copy), c2);
  EXPECT_EQ(m.next(r.c2_copy), c1);
  EXPECT_EQ(m.vertex(r.c1_copy), m.vertex(c1));
  EXPECT_EQ(m.edge(r.c1_copy), r.edge);
  EXPECT_EQ(m.edge(r.c2_copy), r.edge);
}

TEST(InsertEdge, SameCornerIsANoOp) {
  Mesh m = cube_mesh();
  Mesh before = m;
  auto r = m.insert_edge(m.corner_at(face_by_rank(m, 0), 1), m.corner_at(face_by_rank(m, 0), 1));
  EXPECT_FALSE(r.edge.valid());
  EXPECT_TRUE(m == before);
}

TEST(InsertEdge, AdjacentCornersMakeATwoGon) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  auto r = m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 1));
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
  EXPECT_EQ(m.degree(r.other_face), 2u);  // a 2-gon: a multi-edge with the cube's edge 0-1
  EXPECT_EQ(m.degree(r.face), 4u);
}

TEST(InsertEdge, MergeOnOneComponentAddsAHandle) {
  Mesh m = cube_mesh();
  // Faces 0 (top, y=1) and 5 (bottom, y=-1) are opposite.
  FaceId top = face_by_rank(m, 0), bottom = face_by_rank(m, 5);
  auto r = m.insert_edge(m.corner_at(top, 0), m.corner_at(bottom, 0));
  EXPECT_VALID(m);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(counts(m), (Counts{8, 13, 5, 1, 1}));
  EXPECT_EQ(m.degree(top), 10u);
  EXPECT_FALSE(m.is_alive(bottom));
}

TEST(InsertEdge, MergeAcrossComponentsJoinsThem) {
  Mesh m = copies(cube_mesh(), 2, {5, 0, 0});  // two cubes, two components
  EXPECT_EQ(counts(m), (Counts{16, 24, 12, 2, 0}));
  auto r = m.insert_edge(m.corner_at(face_by_rank(m, 1), 0), m.corner_at(face_by_rank(m, 9), 0));
  EXPECT_VALID(m);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(counts(m), (Counts{16, 25, 11, 1, 0}));
}

TEST(InsertEdge, PointSphereJoinsTheFaceAsADanglingEdge) {
  Mesh m = cube_mesh();
  auto p = m.create_vertex({0, 2, 0});
  FaceId top = face_by_rank(m, 0);
  auto r = m.insert_edge(m.corner_at(top, 0), p.corner);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 13, 6, 1, 0}));
  EXPECT_EQ(m.degree(top), 6u);  // 4 corners + the copy + the point-sphere's corner
  EXPECT_EQ(r.c2_copy, p.corner);
  EXPECT_EQ(m.valence(p.vertex), 1u);
  EXPECT_FALSE(m.is_alive(p.face));
}

TEST(InsertEdge, TwoPointSpheresMakeAnEdgeSphere) {
  Mesh m;
  auto a = m.create_vertex({0, 0, 0});
  auto b = m.create_vertex({1, 0, 0});
  m.insert_edge(a.corner, b.corner);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{2, 1, 1, 1, 0}));
  EXPECT_EQ(m.degree(a.face), 2u);
}

TEST(InsertEdge, SelfLoopInsideAFace) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  auto p = m.create_vertex({0, 2, 0});
  m.insert_edge(m.corner_at(top, 0), p.corner);  // dangling edge: p appears once in top
  // top is now, from its first corner, (c0 c1 c2 c3 c0* p): a loop from c0 to c0*
  // (two corners of vertex 0 in one face) splits off a face.
  CornerId c0 = m.corner_at(top, 0);
  CornerId c0b = m.corner_at(top, 4);
  ASSERT_EQ(m.vertex(c0), m.vertex(c0b));
  auto r = m.insert_edge(c0, c0b);
  EXPECT_VALID(m);
  EXPECT_TRUE(m.is_self_loop(r.edge));
  EXPECT_EQ(counts(m), (Counts{9, 14, 7, 1, 0}));
}

TEST(DeleteEdge, IsTheExactInverseOfASplit) {
  Mesh m = cube_mesh();
  Mesh before = m;
  FaceId f = face_by_rank(m, 2);
  auto r = m.insert_edge(m.corner_at(f, 1), m.corner_at(f, 3));
  auto d = m.delete_edge(r.edge);
  EXPECT_VALID(m);
  EXPECT_FALSE(d.split);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(corner_cycles(m), corner_cycles(before));
  // The restore corners put the same edge back into the same slots.
  auto r2 = m.insert_edge(d.restore_c1, d.restore_c2);
  EXPECT_EQ(r2.edge, r.edge);
  EXPECT_EQ(r2.other_face, r.other_face);
}

TEST(DeleteEdge, IsTheExactInverseOfAHandle) {
  Mesh m = cube_mesh();
  Mesh before = m;
  auto r = m.insert_edge(m.corner_at(face_by_rank(m, 0), 0), m.corner_at(face_by_rank(m, 5), 2));
  auto d = m.delete_edge(r.edge);
  EXPECT_VALID(m);
  EXPECT_TRUE(d.split);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(corner_cycles(m), corner_cycles(before));
}

TEST(DeleteEdge, DanglingEdgeWithAndWithoutCleanup) {
  for (bool cleanup : {false, true}) {
    Mesh m = cube_mesh();
    auto p = m.create_vertex({0, 2, 0});
    auto r = m.insert_edge(m.corner_at(face_by_rank(m, 0), 0), p.corner);
    auto d = m.delete_edge(r.edge, cleanup);
    EXPECT_VALID(m);
    EXPECT_EQ(d.point_spheres, 1);
    if (cleanup)
      EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
    else
      EXPECT_EQ(counts(m), (Counts{9, 12, 7, 2, 0}));
  }
}

TEST(DeleteEdge, LoneEdgeLeavesTwoPointSpheres) {
  Mesh m;
  auto a = m.create_vertex({0, 0, 0});
  auto b = m.create_vertex({1, 0, 0});
  auto r = m.insert_edge(a.corner, b.corner);
  auto d = m.delete_edge(r.edge, false);
  EXPECT_VALID(m);
  EXPECT_EQ(d.point_spheres, 2);
  EXPECT_EQ(counts(m), (Counts{2, 0, 2, 2, 0}));
  EXPECT_TRUE(m.is_point_sphere(a.vertex));
  EXPECT_TRUE(m.is_point_sphere(b.vertex));
  Mesh m2 = m;
  m2.delete_edge(m2.insert_edge(a.corner, b.corner).edge, true);
  EXPECT_VALID(m2);
  EXPECT_EQ(counts(m2), (Counts{0, 0, 0, 0, 0}));
}

TEST(DeleteEdge, MultiEdgeRemovesTheTwoGon) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  auto r = m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 1));
  m.delete_edge(r.edge);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
}

TEST(DeleteEdge, OrdinaryEdgeMergesTwoFaces) {
  Mesh m = cube_mesh();
  auto d = m.delete_edge(edge_by_rank(m, 0));
  EXPECT_VALID(m);
  EXPECT_FALSE(d.split);
  EXPECT_EQ(counts(m), (Counts{8, 11, 5, 1, 0}));
  EXPECT_EQ(m.degree(d.face), 6u);
}

TEST(DeleteEdge, RefusesADeadEdge) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 0);
  m.delete_edge(e);
  Mesh before = m;
  EXPECT_THROW(m.delete_edge(e), PreconditionError);
  EXPECT_TRUE(m == before);
}

TEST(Compact, RenumbersInStorageOrder) {
  Mesh m = cube_mesh();
  auto p = m.create_vertex({3, 3, 3});
  m.delete_edge(edge_by_rank(m, 0));
  m.delete_vertex(p.vertex);
  Counts c = counts(m);
  m.compact();
  EXPECT_VALID(m);
  EXPECT_TRUE(m.is_compact());
  EXPECT_EQ(counts(m), c);
  EXPECT_EQ(m.corner_capacity(), m.num_corners());
}

TEST(Compact, KeepsEveryAttributeWithItsElement) {
  Mesh m = torus_mesh(6, 5);
  m.enable_texcoords();
  m.enable_normals();
  const uint32_t red = m.add_material("red");
  // Values that name their element, so that one moved with another kind's map shows.
  for (CornerId c : m.corners()) {
    m.set_texcoord(c, {double(c.idx), 0.5});
    m.set_normal(c, {0, 0, double(c.idx)});
  }
  for (FaceId f : m.faces()) {
    if (f.idx % 3 == 0) m.set_material(f, red);
    if (f.idx % 4 == 1) m.set_boundary(f, true);
  }
  for (uint32_t i = 0; i < 6; ++i) m.delete_edge(edge_by_rank(m, 3 * i));
  ASSERT_FALSE(m.is_compact());
  const Mesh before = m;
  const Mesh::CompactMap map = m.compact();
  EXPECT_VALID(m);
  ASSERT_TRUE(m.is_compact());
  for (CornerId c : before.corners()) {
    const CornerId d(map.corners[c.idx]);
    EXPECT_EQ(m.texcoord(d), before.texcoord(c)) << "corner " << c.idx;
    EXPECT_EQ(m.normal(d), before.normal(c)) << "corner " << c.idx;
    EXPECT_EQ(m.vertex(d).idx, map.vertices[before.vertex(c).idx]);
    EXPECT_EQ(m.face(d).idx, map.faces[before.face(c).idx]);
    EXPECT_EQ(m.next(d).idx, map.corners[before.next(c).idx]);
  }
  for (FaceId f : before.faces()) {
    const FaceId g(map.faces[f.idx]);
    EXPECT_EQ(m.material(g), before.material(f)) << "face " << f.idx;
    EXPECT_EQ(m.is_boundary(g), before.is_boundary(f)) << "face " << f.idx;
    EXPECT_EQ(m.first_corner(g).idx, map.corners[before.first_corner(f).idx]);
  }
  for (VertexId v : before.vertices()) EXPECT_EQ(m.position(VertexId(map.vertices[v.idx])), before.position(v));
}

// ---- the arrays by tag ------------------------------------------------------------------

// A mesh with every array non-empty: attributes, marks and free slots of each kind.
Mesh mesh_with_every_array() {
  Mesh m = torus_mesh(6, 6);
  m.enable_texcoords();
  m.enable_normals();
  m.set_material(FaceId(2), m.add_material("red"));
  m.set_boundary(FaceId(5), true);
  m.set_face_group(FaceId(3), m.add_face_group({"body", "top"}));
  m.set_smoothing_group(FaceId(2), 1);
  const CreateVertexResult p = m.create_vertex({1, 2, 3});
  m.delete_vertex(p.vertex);
  m.delete_edge(edge_by_rank(m, 0));
  return m;
}

// The tags' arrays that differ between a and b (size or bytes).
std::set<MeshArray> differing_arrays(const Mesh& a, const Mesh& b) {
  std::set<MeshArray> out;
  for (int k = 0; k < kMeshArrays; ++k) {
    const Mesh::ArrayBytes x = a.array_bytes(MeshArray(k)), y = b.array_bytes(MeshArray(k));
    if (x.bytes != y.bytes || (x.bytes && std::memcmp(x.data, y.data, x.bytes) != 0)) out.insert(MeshArray(k));
  }
  return out;
}

TEST(MeshArrays, EachTagNamesItsArray) {
  const Mesh m = mesh_with_every_array();
  auto bytes = [](const auto& v) { return std::pair<const void*, size_t>(v.data(), v.size() * sizeof(v[0])); };
  const std::pair<const void*, size_t> expected[] = {
      bytes(m.corner_records()),        bytes(m.face_records()),
      bytes(m.vertex_corner_records()), bytes(m.positions()),
      bytes(m.texcoord_records()),      bytes(m.normal_records()),
      bytes(m.face_material_records()), bytes(m.face_boundary_records()),
      bytes(m.face_group_records()),    bytes(m.face_smoothing_records()),
      bytes(m.free_vertices()),         bytes(m.free_faces()),
      bytes(m.free_corners())};
  static_assert(std::size(expected) == kMeshArrays);
  std::set<std::string> names;
  for (int k = 0; k < kMeshArrays; ++k) {
    const Mesh::ArrayBytes b = m.array_bytes(MeshArray(k));
    EXPECT_EQ(static_cast<const void*>(b.data), expected[k].first) << "array " << k;
    EXPECT_EQ(b.bytes, expected[k].second) << "array " << k;
    EXPECT_GT(b.bytes, 0u) << "array " << k;
    names.insert(Mesh::array_name(MeshArray(k)));
  }
  EXPECT_EQ(names.size(), size_t(kMeshArrays));
  EXPECT_EQ(std::string(Mesh::array_name(MeshArray::kCorners)), "corner");
  EXPECT_EQ(&m.array<MeshArray::kNormals>(), &m.normal_records());
  EXPECT_EQ(&m.array<MeshArray::kFreeFaces>(), &m.free_faces());
}

TEST(MeshArrays, EqualityComparesEveryArray) {
  const Mesh base = mesh_with_every_array();
  ASSERT_TRUE(Mesh(base) == base);
  struct Variant {
    std::set<MeshArray> arrays;  // the arrays it changes, and no others
    Mesh mesh;
  };
  std::vector<Variant> variants;
  auto vary = [&](std::set<MeshArray> arrays, auto&& change) {
    Mesh m = base;
    change(m);
    variants.push_back({std::move(arrays), std::move(m)});
  };
  FaceId f;  // a face of the default material, unmarked
  for (FaceId g : base.faces())
    if (!f.valid() && base.degree(g) > 1 && base.material(g) == 0 && !base.is_boundary(g)) f = g;
  const CornerId c = base.first_corner(f);
  vary({MeshArray::kFaces}, [&](Mesh& m) { m.set_first_corner(m.next(c)); });
  vary({MeshArray::kPositions}, [&](Mesh& m) { m.set_position(m.vertex(c), {7, 7, 7}); });
  vary({MeshArray::kTexcoords}, [&](Mesh& m) { m.set_texcoord(c, {0.25, 0.75}); });
  vary({MeshArray::kNormals}, [&](Mesh& m) { m.set_normal(c, {0, 1, 0}); });
  vary({MeshArray::kFaceMaterials}, [&](Mesh& m) { m.set_material(f, 1); });
  vary({MeshArray::kFaceBoundary}, [&](Mesh& m) { m.set_boundary(f, true); });
  // Two far-apart edges deleted in either order: the same mesh but for the order of the
  // free lists. (A new vertex reuses the free vertex slot.)
  const EdgeId e1 = edge_by_rank(base, 10);
  auto touches = [&](EdgeId e) {
    std::set<uint32_t> s;
    for (int i = 0; i < 2; ++i) {
      s.insert(base.face(base.side(e, i)).idx);
      s.insert(uint32_t(base.face_capacity()) + base.edge_vertex(e, i).idx);  // vertices after the faces
    }
    return s;
  };
  EdgeId e2;
  for (EdgeId e : base.edges()) {
    std::set<uint32_t> both = touches(e1);
    const std::set<uint32_t> t = touches(e);
    both.insert(t.begin(), t.end());
    if (!e2.valid() && both.size() == touches(e1).size() + t.size()) e2 = e;
  }
  ASSERT_TRUE(e2.valid());
  Mesh one_two = base, two_one = base;
  one_two.delete_edge(e1);
  one_two.delete_edge(e2);
  two_one.delete_edge(e2);
  two_one.delete_edge(e1);
  variants.push_back({{MeshArray::kFreeFaces, MeshArray::kFreeCorners}, two_one});
  std::set<MeshArray> covered;
  for (const Variant& v : variants) {
    const Mesh& other = v.arrays.count(MeshArray::kFreeFaces) ? one_two : base;
    ASSERT_EQ(differing_arrays(v.mesh, other), v.arrays) << Mesh::array_name(*v.arrays.begin());
    EXPECT_FALSE(v.mesh == other) << Mesh::array_name(*v.arrays.begin());
    covered.insert(v.arrays.begin(), v.arrays.end());
  }
  EXPECT_EQ(covered.size(), 8u);
}

TEST(MeshArrays, MemoryCountsEveryArray) {
  Mesh m = torus_mesh(6, 6);
  // Each change brings in one array; the count grows by its capacity, and by the change
  // log's stamps of its first block and group when the change writes an element.
  struct Step {
    const char* what;
    std::function<void()> change;
    std::function<size_t()> bytes;
    size_t log = 0;
  };
  const size_t stamps = 2 * sizeof(uint64_t);
  const Step steps[] = {
      {"normals", [&] { m.enable_normals(); }, [&] { return m.normal_records().capacity() * sizeof(Vec3); }},
      {"texcoords", [&] { m.enable_texcoords(); }, [&] { return m.texcoord_records().capacity() * sizeof(Vec2); }},
      {"materials", [&] { m.set_material(FaceId(1), m.add_material("red")); },
       [&] { return m.face_material_records().capacity() * sizeof(uint32_t); }, stamps},
      {"boundary", [&] { m.set_boundary(FaceId(1), true); }, [&] { return m.face_boundary_records().capacity(); },
       stamps},
  };
  for (const Step& s : steps) {
    const size_t before = m.memory_bytes();
    s.change();
    EXPECT_GT(s.bytes(), 0u) << s.what;
    EXPECT_EQ(m.memory_bytes() - before, s.bytes() + s.log) << s.what;
  }
  size_t held = sizeof(Mesh);
  for (int k = 0; k < kMeshArrays; ++k) held += m.array_bytes(MeshArray(k)).bytes;
  EXPECT_GE(m.memory_bytes(), held);
}

}  // namespace
}  // namespace topmod::testing
