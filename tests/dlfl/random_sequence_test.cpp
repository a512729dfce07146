// Seeded random sequences of core operations: validate() after every one, the
// Euler-Poincare formula and each operator's exact effect on V/E/F/components/genus,
// and undoing the whole sequence in reverse restoring the start exactly.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// What is needed to undo one core operation.
struct JournalEntry {
  enum Kind { kCreateVertex, kDeleteVertex, kInsertEdge, kDeleteEdge } kind;
  VertexId vertex;           // create: the new vertex; delete: the deleted one
  Vec3 position;             // delete-vertex
  EdgeId edge;               // insert: the new edge
  DeleteEdgeResult deleted;  // delete-edge
  bool cleanup = false;
};

// The exact state a user can observe: live elements by number, each face as its
// cycle of corners (with vertex at each), positions.
struct Snapshot {
  std::vector<uint32_t> vertices, edges, faces;
  std::map<uint32_t, std::vector<std::pair<uint32_t, uint32_t>>> face_cycles;  // face -> (corner, vertex), rotated
  std::map<uint32_t, Vec3> positions;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Mesh& m) {
  Snapshot s;
  for (VertexId v : m.vertices()) {
    s.vertices.push_back(v.idx);
    s.positions[v.idx] = m.position(v);
  }
  for (EdgeId e : m.edges()) s.edges.push_back(e.idx);
  for (FaceId f : m.faces()) {
    s.faces.push_back(f.idx);
    std::vector<std::pair<uint32_t, uint32_t>> cyc;
    for (CornerId c : m.face_corners(f)) cyc.push_back({c.idx, m.vertex(c).idx});
    std::rotate(cyc.begin(), std::min_element(cyc.begin(), cyc.end()), cyc.end());
    s.face_cycles[f.idx] = cyc;
  }
  return s;
}

template <class Id>
Id random_live(const Mesh& m, std::mt19937_64& rng, size_t capacity) {
  std::uniform_int_distribution<uint32_t> pick(0, uint32_t(capacity - 1));
  for (;;) {
    Id id(pick(rng));
    if (m.is_alive(id)) return id;
  }
}

void undo(Mesh& m, const JournalEntry& j) {
  switch (j.kind) {
    case JournalEntry::kCreateVertex:
      m.delete_vertex(j.vertex);
      break;
    case JournalEntry::kDeleteVertex: {
      auto r = m.create_vertex(j.position);
      ASSERT_EQ(r.vertex, j.vertex) << "re-creating a vertex must reuse its slot";
      break;
    }
    case JournalEntry::kInsertEdge:
      m.delete_edge(j.edge, false);
      break;
    case JournalEntry::kDeleteEdge: {
      // Point-spheres removed by cleanup come back first, in reverse order of removal.
      if (j.cleanup)
        for (int i = j.deleted.point_spheres - 1; i >= 0; --i) {
          auto r = m.create_vertex(j.deleted.point_sphere_positions[i]);
          ASSERT_EQ(r.vertex, j.deleted.point_sphere_vertices[i]);
        }
      auto r = m.insert_edge(j.deleted.restore_c1, j.deleted.restore_c2);
      ASSERT_TRUE(r.edge.valid());
      break;
    }
  }
}

// Runs `steps` random operations, checking each one, then undoes them all.
void run_random_sequence(Mesh m, uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-2, 2);
  std::uniform_int_distribution<int> kind(0, 99);
  const Snapshot start = snapshot(m);
  std::vector<JournalEntry> journal;
  MeshStats before = compute_stats(m);
  int splits = 0, handles = 0, joins = 0, point_sphere_removals = 0;
  for (int step = 0; step < steps; ++step) {
    const int k = kind(rng);
    JournalEntry j{};
    if (k < 8 || m.num_faces() == 0) {
      j.kind = JournalEntry::kCreateVertex;
      j.vertex = m.create_vertex({coord(rng), coord(rng), coord(rng)}).vertex;
    } else if (k < 13) {
      // Delete some point-sphere, if there is one.
      VertexId ps;
      for (int tries = 0; tries < 20 && !ps.valid(); ++tries) {
        VertexId v = random_live<VertexId>(m, rng, m.vertex_capacity());
        if (m.is_point_sphere(v)) ps = v;
      }
      if (!ps.valid()) continue;
      j.kind = JournalEntry::kDeleteVertex;
      j.vertex = ps;
      j.position = m.position(ps);
      m.delete_vertex(ps);
    } else if (k < 60 || m.num_edges() == 0) {
      CornerId c1 = random_live<CornerId>(m, rng, m.corner_capacity());
      CornerId c2;
      if (k < 40) {
        // Within the face: a split.
        std::uniform_int_distribution<uint32_t> at(0, m.degree(m.face(c1)) - 1);
        c2 = m.corner_at(m.face(c1), at(rng));
      } else {
        c2 = random_live<CornerId>(m, rng, m.corner_capacity());
      }
      if (c1 == c2) continue;
      j.kind = JournalEntry::kInsertEdge;
      auto r = m.insert_edge(c1, c2);
      j.edge = r.edge;
    } else {
      EdgeId e = random_live<EdgeId>(m, rng, m.edge_capacity());
      // insert_edge never makes a one-corner face with an edge, so deleting an edge
      // with such a face on a side has no insert_edge inverse: skip it.
      if (m.degree(m.face(m.side(e, 0))) == 1 || m.degree(m.face(m.side(e, 1))) == 1) continue;
      j.kind = JournalEntry::kDeleteEdge;
      j.cleanup = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
      j.deleted = m.delete_edge(e, j.cleanup);
    }
    auto report = validate(m);
    ASSERT_TRUE(report.ok()) << "step " << step << " (seed " << seed << "):\n" << report.text();
    const MeshStats after = compute_stats(m);
    // Each operator's exact effect.
    const long dV = long(after.vertices) - long(before.vertices), dE = long(after.edges) - long(before.edges),
               dF = long(after.faces) - long(before.faces);
    switch (j.kind) {
      case JournalEntry::kCreateVertex:
        ASSERT_EQ(dV, 1);
        ASSERT_EQ(dE, 0);
        ASSERT_EQ(dF, 1);
        ASSERT_EQ(after.components, before.components + 1);
        break;
      case JournalEntry::kDeleteVertex:
        ASSERT_EQ(dV, -1);
        ASSERT_EQ(dE, 0);
        ASSERT_EQ(dF, -1);
        ASSERT_EQ(after.components + 1, before.components);
        break;
      case JournalEntry::kInsertEdge:
        ASSERT_EQ(dV, 0);
        ASSERT_EQ(dE, 1);
        ASSERT_TRUE(dF == 1 || dF == -1);
        if (dF == 1) {  // a split: nothing else changes
          ++splits;
          ASSERT_EQ(after.components, before.components);
          ASSERT_EQ(after.genus, before.genus);
        } else if (after.components == before.components) {  // a handle
          ++handles;
          ASSERT_EQ(after.genus, before.genus + 1);
        } else {  // a join: genera add
          ++joins;
          ASSERT_EQ(after.components + 1, before.components);
          ASSERT_EQ(after.genus, before.genus);
        }
        break;
      case JournalEntry::kDeleteEdge:
        ASSERT_EQ(dE, -1);
        ASSERT_EQ(dV, j.cleanup ? -j.deleted.point_spheres : 0);
        if (j.cleanup) point_sphere_removals += j.deleted.point_spheres;
        break;
    }
    journal.push_back(j);
    before = after;
  }
  ASSERT_GE(journal.size(), size_t(steps) / 2);
  if (steps >= 10000) {
    // Every branch was exercised.
    EXPECT_GT(splits, 0);
    EXPECT_GT(handles, 0);
    EXPECT_GT(joins, 0);
    EXPECT_GT(point_sphere_removals, 0);
  }
  for (size_t i = journal.size(); i-- > 0;) {
    undo(m, journal[i]);
    auto report = validate(m);
    ASSERT_TRUE(report.ok()) << "undo of step " << i << ":\n" << report.text();
  }
  EXPECT_TRUE(snapshot(m) == start) << "undoing every operation must restore the start exactly";
}

Mesh two_tetrahedra() {
  Mesh t = tetrahedron_mesh();
  PolygonMeshInput in;
  for (int k = 0; k < 2; ++k)
    for (VertexId v : t.vertices()) in.positions.push_back(t.position(v) + Vec3(3.0 * k, 0, 0));
  for (int k = 0; k < 2; ++k)
    for (FaceId f : t.faces()) {
      std::vector<uint32_t> vs;
      for (CornerId c : t.face_corners(f)) vs.push_back(t.vertex(c).idx + 4 * k);
      in.add_face(vs.begin(), vs.end());
    }
  return build_polygon_mesh(in);
}

TEST(RandomSequence, CubeTenThousandOperations) { run_random_sequence(cube_mesh(), 1, 10000); }
TEST(RandomSequence, TorusTenThousandOperations) { run_random_sequence(torus_mesh(4, 5), 2, 10000); }
TEST(RandomSequence, TwoComponentsTenThousandOperations) { run_random_sequence(two_tetrahedra(), 3, 10000); }
TEST(RandomSequence, FromNothingTenThousandOperations) { run_random_sequence(Mesh{}, 4, 10000); }
TEST(RandomSequence, ManySeedsShortSequences) {
  for (uint64_t seed = 10; seed < 40; ++seed) run_random_sequence(cube_mesh(), seed, 400);
}

}  // namespace
}  // namespace topmod::testing
