// MeshDelta: the recorded difference between two states of a mesh. Applying it goes
// back exactly (Mesh::operator==: every slot, link, free list and counter), applying it
// again goes forward; long random sequences of core operations, attribute changes,
// growth and compaction are undone and redone step by step; local edits cost bytes in
// proportion to what they touched, not to the mesh.
#include "dlfl/mesh_delta.h"

#include <gtest/gtest.h>

#include <random>

#include "dlfl/errors.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

template <class Id>
Id random_live(const Mesh& m, std::mt19937& rng, size_t capacity) {
  for (;;) {
    Id id(uint32_t(rng() % capacity));
    if (m.is_alive(id)) return id;
  }
}

// One random change of any kind the mesh allows. Returns a short name for messages.
std::string random_change(Mesh& m, std::mt19937& rng) {
  const int kind = int(rng() % 20);
  if (kind < 6) {  // insert an edge: a split (same face) or a merge / handle
    const CornerId a = random_live<CornerId>(m, rng, m.corner_capacity());
    CornerId b = random_live<CornerId>(m, rng, m.corner_capacity());
    if (kind < 3) b = m.next(m.next(a));
    if (a == b) return "none";
    m.insert_edge(a, b);
    return "insert-edge";
  }
  if (kind < 10) {
    if (m.num_edges() < 12) return "none";
    m.delete_edge(random_live<EdgeId>(m, rng, m.edge_capacity()), rng() % 2 == 0);
    return "delete-edge";
  }
  switch (kind) {
    case 10:
      m.create_vertex({double(rng() % 7), 0.5, -1});
      return "create-vertex";
    case 11:
      for (VertexId v : m.vertices())
        if (m.is_point_sphere(v)) {
          m.delete_vertex(v);
          return "delete-vertex";
        }
      return "none";
    case 12:
      m.set_position(random_live<VertexId>(m, rng, m.vertex_capacity()), {0.25, double(rng() % 9), 3});
      return "move";
    case 13:
      if (m.has_texcoords()) {
        if (rng() % 3 == 0) {
          m.disable_texcoords();
          return "disable-texcoords";
        }
      } else {
        m.enable_texcoords();
      }
      m.set_texcoord(random_live<CornerId>(m, rng, m.corner_capacity()), {0.5, double(rng() % 4)});
      return "texcoord";
    case 14:
      m.enable_normals();
      m.set_normal(random_live<CornerId>(m, rng, m.corner_capacity()), {0, 0, double(rng() % 3)});
      return "normal";
    case 15: {
      const uint32_t mat = m.add_material("mat" + std::to_string(rng() % 4));
      m.set_material(random_live<FaceId>(m, rng, m.face_capacity()), mat);
      return "material";
    }
    case 16:
      m.set_boundary(random_live<FaceId>(m, rng, m.face_capacity()), rng() % 2 == 0);
      return "boundary";
    case 17:
      m.set_first_corner(random_live<CornerId>(m, rng, m.corner_capacity()));
      return "reorder";
    case 18:
      if (rng() % 3 != 0) return "none";
      m.compact();  // shrinks every array and empties the free lists
      return "compact";
    default:
      m.reserve(m.vertex_capacity() + 100, m.face_capacity() + 100, m.corner_capacity() + 400);  // capacity only
      return "reserve";
  }
}

TEST(MeshDelta, EqualMeshesGiveAnEmptyDelta) {
  const Mesh a = torus_mesh(6, 5);
  Mesh b = a;
  MeshDelta d = MeshDelta::between(a, b);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(d.changed_bytes(), 0u);
  d.apply(b);
  EXPECT_TRUE(b == a);
  EXPECT_TRUE(MeshDelta().empty());
}

TEST(MeshDelta, ApplyGoesBackAndApplyingAgainGoesForward) {
  const Mesh before = cube_mesh();
  Mesh m = before;
  // Face 0 is (0 1 2 3): corners 0 and 2 of it are opposite, so this splits it.
  m.insert_edge(m.corner_at(FaceId(0), 0), m.corner_at(FaceId(0), 2));
  const Mesh after = m;
  MeshDelta d = MeshDelta::between(before, after);
  EXPECT_FALSE(d.empty());
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  d.apply(m);
  EXPECT_TRUE(m == after);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
}

TEST(MeshDelta, RandomSequencesUndoToTheStartAndRedoToTheEnd) {
  for (uint32_t seed : {1u, 2u, 3u, 4u}) {
    Mesh m = torus_mesh(6, 5);
    std::mt19937 rng(seed);
    std::vector<Mesh> states{m};
    Mesh shadow = m;                // follows m through record() and copy_changes()
    std::vector<MeshDelta> deltas;  // deltas[i] takes states[i + 1] to states[i]
    std::vector<std::string> names;
    int compacts = 0, texcoord_toggles = 0;
    while (deltas.size() < 250) {
      const std::string name = random_change(m, rng);
      if (name == "none") continue;
      ASSERT_VALID(m);
      compacts += name == "compact";
      texcoord_toggles += name == "disable-texcoords";
      deltas.push_back(seed % 2 ? MeshDelta::between(states.back(), m) : MeshDelta::record(shadow, m));
      if (seed % 2 == 0) {
        ASSERT_TRUE(shadow == m) << "record() brings the shadow to the present";
      }
      states.push_back(m);
      names.push_back(name);
    }
    // The sequence exercised what it is meant to.
    EXPECT_GT(compacts, 0) << "seed " << seed;
    EXPECT_GT(texcoord_toggles, 0) << "seed " << seed;
    for (size_t i = deltas.size(); i-- > 0;) {
      deltas[i].apply(m);
      ASSERT_TRUE(m == states[i]) << "seed " << seed << " undoing step " << i << " (" << names[i] << ")";
      ASSERT_VALID(m);
      if (seed % 2 == 0) {
        deltas[i].copy_changes(m, shadow);
        ASSERT_TRUE(shadow == m) << "seed " << seed << " shadow after undoing step " << i;
      }
    }
    for (size_t i = 0; i < deltas.size(); ++i) {
      deltas[i].apply(m);
      ASSERT_TRUE(m == states[i + 1]) << "seed " << seed << " redoing step " << i << " (" << names[i] << ")";
      if (seed % 2 == 0) {
        deltas[i].copy_changes(m, shadow);
        ASSERT_TRUE(shadow == m) << "seed " << seed << " shadow after redoing step " << i;
      }
    }
    ASSERT_VALID(m);
  }
}

TEST(MeshDelta, ALocalEditCostsWhatItTouchedNotTheMesh) {
  Mesh m = torus_mesh(100, 100);  // 10,000 quads: 40,000 corner records of 20 bytes
  const Mesh before = m;
  const FaceId f(5000);
  m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 2));
  MeshDelta d = MeshDelta::between(before, m);
  // The mesh's storage is about 1.6 MB. The split changes the two corners it links
  // (next/prev of them and their neighbours, the face field of the corners moving to
  // the new face, 4 corners at most near each other), face 5000's record and appends
  // 2 corners and 1 face (tails of `after` only: the delta holds `before`'s side, which
  // has no tail). Each changed element is one run of at most two 64-byte lines.
  EXPECT_LE(d.changed_bytes(), 10 * 2 * MeshDelta::kLineBytes);
  EXPECT_LE(d.memory_bytes(), 4096u);
  d.apply(m);
  EXPECT_TRUE(m == before);
  // Turned around, the delta holds the appended slots of `after`: 2 corner records,
  // 1 face record, at least.
  EXPECT_GE(d.changed_bytes(), 2 * sizeof(Mesh::CornerRecord) + sizeof(Mesh::FaceRecord));
  EXPECT_LE(d.changed_bytes(),
            10 * 2 * MeshDelta::kLineBytes + 2 * sizeof(Mesh::CornerRecord) + sizeof(Mesh::FaceRecord));
}

TEST(MeshDelta, EnablingTexcoordsHoldsTheNewArrayOnlyOnTheWayForward) {
  Mesh m = torus_mesh(10, 10);
  const Mesh before = m;
  m.enable_texcoords();
  const Mesh after = m;
  MeshDelta d = MeshDelta::between(before, after);
  // Going back needs no bytes: `before` has no texcoord array at all.
  EXPECT_EQ(d.changed_bytes(), 0u);
  EXPECT_FALSE(d.empty());
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_FALSE(m.has_texcoords());
  // Going forward needs the whole array: one Vec2 per corner slot.
  EXPECT_EQ(d.changed_bytes(), m.corner_capacity() * sizeof(Vec2));
  d.apply(m);
  EXPECT_TRUE(m == after);
  EXPECT_TRUE(m.has_texcoords());
}

TEST(MeshDelta, CompactionIsUndoneToTheSameSlotsAndFreeLists) {
  Mesh m = torus_mesh(8, 8);
  std::vector<EdgeId> es;
  for (EdgeId e : m.edges()) es.push_back(e);
  for (size_t i = 0; i < es.size(); i += 13)
    if (m.is_alive(es[i])) m.delete_edge(es[i]);  // frees faces and corners
  ASSERT_FALSE(m.is_compact());
  const Mesh before = m;
  m.compact();
  ASSERT_TRUE(m.is_compact());
  MeshDelta d = MeshDelta::between(before, m);
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_EQ(m.free_faces(), before.free_faces());
  EXPECT_EQ(m.free_corners(), before.free_corners());
  EXPECT_VALID(m);
}

TEST(MeshDelta, MaterialNamesAndBoundaryMarksComeBack) {
  Mesh m = cube_mesh();
  const Mesh before = m;
  m.set_material(FaceId(2), m.add_material("red"));
  m.set_boundary(FaceId(4), true);
  MeshDelta d = MeshDelta::between(before, m);
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_EQ(m.material_names().size(), 1u);
  EXPECT_FALSE(m.has_materials());
  EXPECT_FALSE(m.has_boundary_marks());
  d.apply(m);
  EXPECT_EQ(m.material(FaceId(2)), 1u);
  EXPECT_EQ(m.material_names().back(), "red");
  EXPECT_TRUE(m.is_boundary(FaceId(4)));
}

TEST(MeshDelta, RecordKeepsAShadowCopyInStepWithoutCopying) {
  Mesh m = torus_mesh(20, 20);
  Mesh shadow = m;
  const Mesh before = m;
  m.set_position(VertexId(7), {9, 9, 9});
  m.set_position(VertexId(300), {-1, 2, -3});
  MeshDelta d = MeshDelta::record(shadow, m);
  EXPECT_TRUE(shadow == m);
  // Two positions of 24 bytes, one run each.
  EXPECT_GE(d.changed_bytes(), 2u);
  EXPECT_LE(d.changed_bytes(), 2 * sizeof(Vec3));
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_FALSE(shadow == m);
  d.copy_changes(m, shadow);  // after an apply: the shadow follows the mesh
  EXPECT_TRUE(shadow == m);
  d.apply(m);
  d.copy_changes(m, shadow);
  EXPECT_EQ(m.position(VertexId(300)), (Vec3{-1, 2, -3}));
  EXPECT_TRUE(shadow == m);
  // The shadow must be in the state the delta leads to: here both are at its start.
  Mesh grown = m;
  grown.create_vertex({0, 0, 0});
  EXPECT_THROW(d.copy_changes(m, grown), PreconditionError);
}

TEST(MeshDelta, ApplyingToAMeshOfOtherSizesIsRefusedAndChangesNothing) {
  const Mesh a = cube_mesh();
  Mesh b = a;
  b.create_vertex({1, 2, 3});
  MeshDelta d = MeshDelta::between(a, b);
  Mesh wrong = a;  // the delta starts from b, not from a
  try {
    d.apply(wrong);
    FAIL() << "applied to a mesh of other sizes";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("corner array"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(wrong == a);
  // The delta is still usable on the right mesh.
  d.apply(b);
  EXPECT_TRUE(b == a);
}

}  // namespace
}  // namespace topmod::testing
