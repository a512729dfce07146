// rind-scaling and rind-thickness (operators.md 5.6).
#include "highgenus/rind.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "io/mesh_io.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

// Faces of the octahedron no two of which share an edge: the four with an even number of
// positive coordinates in their centroid (alternate faces).
std::vector<FaceId> alternate_octahedron_faces(const Mesh& m) {
  std::vector<FaceId> out;
  for (FaceId f : m.faces()) {
    const Vec3 c = centroid(m, f);
    if ((c.x > 0) + (c.y > 0) + (c.z > 0) == 3 || (c.x > 0) + (c.y > 0) + (c.z > 0) == 1) out.push_back(f);
  }
  return out;
}

bool share_edge(const Mesh& m, FaceId a, FaceId b) {
  for (CornerId c : m.face_corners(a))
    if (m.face(m.mate(c)) == b) return true;
  return false;
}

TEST(Rind, ShellWithoutHolesIsTwoSpheres) {
  Mesh m = make_cube();
  rind_scaling(m, {});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{16, 24, 12, 2, 0}));
  Mesh t = make_cube();
  rind_thickness(t, {});
  EXPECT_EQ(counts(t), (Counts{16, 24, 12, 2, 0}));
}

TEST(Rind, KPunchedFacesGiveGenusKMinusOne) {
  const Mesh base = make_octahedron();
  const std::vector<FaceId> alt = alternate_octahedron_faces(base);
  ASSERT_EQ(alt.size(), 4u);
  for (size_t i = 0; i < alt.size(); ++i)
    for (size_t j = i + 1; j < alt.size(); ++j) ASSERT_FALSE(share_edge(base, alt[i], alt[j]));
  for (size_t k = 1; k <= 4; ++k) {
    for (bool scaling : {true, false}) {
      Mesh m = base;
      const std::vector<FaceId> punch(alt.begin(), alt.begin() + long(k));
      if (scaling)
        rind_scaling(m, punch);
      else
        rind_thickness(m, punch, {0.2, true});
      EXPECT_TRUE(valid_and_subdivides(m));
      // Each tunnel E + 3, F + 1 on the 12/24/16 shell.
      EXPECT_EQ(counts(m), (Counts{12, 24 + 3 * long(k), 16 + long(k), 1, long(k) - 1})) << k;
    }
  }
  // On a torus (g = 1): genus 2g + k - 1.
  Mesh t = torus_mesh(6, 4);
  rind_thickness(t, {face_by_rank(t, 0), face_by_rank(t, 9)}, {0.1, true});
  EXPECT_TRUE(valid_and_subdivides(t));
  EXPECT_EQ(counts(t).genus, 2 + 2 - 1);
}

TEST(Rind, CleanupRemovesTheWallBetweenAdjacentTunnels) {
  const Mesh base = make_cube();
  const FaceId a = face_by_rank(base, 0), b = face_by_rank(base, 1);
  ASSERT_TRUE(share_edge(base, a, b));
  Mesh with = base, without = base;
  auto r = rind_thickness(with, {a, b}, {0.3, true});
  rind_thickness(without, {a, b}, {0.3, false});
  EXPECT_TRUE(valid_and_subdivides(with));
  EXPECT_TRUE(valid_and_subdivides(without));
  // Without cleanup: two tunnels of 4: 16/32/16, genus 1.
  EXPECT_EQ(counts(without), (Counts{16, 32, 16, 1, 1}));
  // Cleanup: the quad wall goes, E - 4, F - 2, genus - 1.
  EXPECT_EQ(r.walls_removed, 1);
  EXPECT_EQ(counts(with), (Counts{16, 28, 14, 1, 0}));
}

// The rind's vertices are numbered originals first, then their copies: a tunnel face is a
// face with vertices of both halves, a face of the shell has one half only.
std::set<uint32_t> faces_joining_the_halves(const Mesh& m, uint32_t originals) {
  std::set<uint32_t> out;
  for (FaceId f : m.faces()) {
    bool inner = false, outer = false;
    for (VertexId v : face_vertices(m, f)) (v.idx < originals ? outer : inner) = true;
    if (inner && outer) out.insert(f.idx);
  }
  return out;
}

// Cleanup deletes tunnel quads after they were made; the result names the faces that remain,
// each once: exactly the faces joining the two halves.
TEST(Rind, TunnelFacesAfterCleanupAreTheLiveOnes) {
  const Mesh cube = make_cube(), octa = make_octahedron();
  struct Case {
    const Mesh* mesh;
    std::vector<uint32_t> ranks;
    size_t tunnel_faces;
  };
  // Cube, faces 0 and 1 (sharing an edge): 8 quads, the wall's two go: 16/28/14 of which the
  // 8 unpunched shell faces are not tunnel faces. Five faces: only face 5 and its copy stay,
  // joined by 4 walls (8/12/6). Octahedron, two faces sharing an edge: 6 - 2 = 4.
  for (const Case& c : std::vector<Case>{{&cube, {0, 1}, 6},
                                         {&cube, {0, 1, 2}, 6},
                                         {&cube, {0, 1, 2, 3, 4}, 4},
                                         {&octa, {0, 1}, 4},
                                         {&octa, {0, 2}, 6}}) {
    std::vector<FaceId> punch;
    for (uint32_t k : c.ranks) punch.push_back(face_by_rank(*c.mesh, k));
    for (bool scaling : {true, false}) {
      Mesh m = *c.mesh;
      const RindResult r = scaling ? rind_scaling(m, punch) : rind_thickness(m, punch, {0.3, true});
      ASSERT_VALID(m);
      std::set<uint32_t> named;
      for (FaceId f : r.tunnel_faces) {
        EXPECT_TRUE(m.is_alive(f)) << c.ranks.size() << " faces";
        named.insert(f.idx);
      }
      EXPECT_EQ(named.size(), r.tunnel_faces.size()) << "a face named twice";
      EXPECT_EQ(r.tunnel_faces.size(), c.tunnel_faces) << c.ranks.size() << " faces";
      EXPECT_EQ(named, faces_joining_the_halves(m, uint32_t(c.mesh->num_vertices())));
    }
  }
  // Without cleanup nothing is deleted: all 24 quads of six tunnels, in the order made.
  Mesh m = cube;
  std::vector<FaceId> all;
  for (FaceId f : cube.faces()) all.push_back(f);
  const RindResult r = rind_scaling(m, all, {0.9, false});
  ASSERT_EQ(r.tunnel_faces.size(), 24u);
  for (FaceId f : r.tunnel_faces) EXPECT_TRUE(m.is_alive(f));
  EXPECT_EQ(counts(m), (Counts{16, 48, 24, 1, 5}));
}

// Punching every face with cleanup would delete every wall and so the whole rind: refused,
// the mesh left as it was, byte for byte. On two cubes, all faces of one of them is enough.
TEST(Rind, RefusesToPunchEveryFaceOfAComponentWithCleanup) {
  const Mesh two = copies(make_cube(), 2, {5, 0, 0});
  // Each mesh with the number of its first faces to punch (the first cube's six on two).
  for (const auto& [base, n] : std::vector<std::pair<Mesh, size_t>>{
           {make_cube(), 6}, {make_octahedron(), 8}, {torus_mesh(6, 4), 24}, {genus3_mesh(), 68}, {two, 6}}) {
    ASSERT_LE(n, base.num_faces());
    std::vector<FaceId> punch;
    for (FaceId f : base.faces())
      if (punch.size() < n) punch.push_back(f);
    const std::string bytes = write_dlfl_text(base);
    Mesh m = base;
    EXPECT_THROW(rind_scaling(m, punch), InvalidInput);
    EXPECT_THROW(rind_thickness(m, punch, {0.2, true}), InvalidInput);
    EXPECT_EQ(m, base);
    EXPECT_EQ(write_dlfl_text(m), bytes);
    // One face fewer leaves something, and without cleanup every face can go.
    Mesh fewer = base;
    const std::vector<FaceId> but_one(punch.begin(), punch.end() - 1);
    rind_scaling(fewer, but_one);
    EXPECT_TRUE(validate(fewer).ok());
    EXPECT_GT(fewer.num_faces(), 0u);
    Mesh kept = base;
    rind_thickness(kept, punch, {0.2, false});
    EXPECT_TRUE(validate(kept).ok());
  }
}

TEST(Rind, ThicknessIsTheOffsetAlongTheVertexNormals) {
  const Mesh base = make_cube();
  Mesh m = base;
  rind_thickness(m, {}, {0.5, true});
  ASSERT_VALID(m);
  // The copy's vertices (8..15) moved by t' = t sqrt(3) against the normals (1,1,1)/sqrt 3:
  // every copy face lies at distance exactly t inside its original face's plane.
  for (uint32_t i = 0; i < 8; ++i) {
    const Vec3 p = base.position(VertexId(i)), q = m.position(VertexId(8 + i));
    EXPECT_NEAR(normal_offset(base, VertexId(i), 0.5), 0.5 * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(distance(q, p - vertex_normal(base, VertexId(i)) * (0.5 * std::sqrt(3.0))), 0, 1e-12);
    EXPECT_NEAR(std::fabs(q.x), 0.5, 1e-12);
    EXPECT_NEAR(std::fabs(q.y), 0.5, 1e-12);
    EXPECT_NEAR(std::fabs(q.z), 0.5, 1e-12);
  }
  // Negative thickness grows the original instead.
  Mesh o = base;
  rind_thickness(o, {}, {-0.5, true});
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(std::fabs(o.position(VertexId(i)).x), 1.5, 1e-12);
    EXPECT_EQ(o.position(VertexId(8 + i)), base.position(VertexId(i)));
  }
}

TEST(Rind, ScalingMovesTheCopyOrTheOriginal) {
  const Mesh base = make_cube();
  Mesh m = base;
  rind_scaling(m, {}, {0.5, true});
  for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(m.position(VertexId(8 + i)), base.position(VertexId(i)) * 0.5);
  Mesh o = base;
  rind_scaling(o, {}, {-0.5, true});
  for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(o.position(VertexId(i)), base.position(VertexId(i)) * 2.0);
  // The copy's faces are the originals reversed.
  for (uint32_t f = 0; f < 6; ++f) {
    auto a = face_vertices(m, FaceId(f)), b = face_vertices(m, FaceId(6 + f));
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(b[k].idx, a[(a.size() - k) % a.size()].idx + 8);
  }
}

TEST(Rind, RepeatedOnItsOwnResult) {
  Mesh m = make_octahedron();
  const std::vector<FaceId> alt = alternate_octahedron_faces(m);
  rind_thickness(m, {alt[0], alt[1]}, {0.2, true});
  ASSERT_EQ(counts(m).genus, 1);
  // The result has genus 1; a second rind with two punched faces (not sharing an edge)
  // gives 2g + k - 1 = 3.
  const FaceId f0 = face_by_rank(m, 0);
  FaceId f1;
  for (FaceId f : m.faces())
    if (f != f0 && !share_edge(m, f0, f) && !f1.valid()) f1 = f;
  ASSERT_TRUE(f1.valid());
  rind_scaling(m, {f0, f1}, {0.8, true});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m).components, 1);
  EXPECT_EQ(counts(m).genus, 3);
}

TEST(Rind, RefusesBadInputAndLeavesTheMeshUnchanged) {
  Mesh m = make_cube();
  const Mesh before = m;
  EXPECT_THROW(rind_thickness(m, {}, {1.5, true}), InvalidInput);
  EXPECT_THROW(rind_scaling(m, {}, {-1.01, true}), InvalidInput);
  EXPECT_THROW(rind_thickness(m, {face_by_rank(m, 0), face_by_rank(m, 0)}), InvalidInput);
  EXPECT_THROW(rind_thickness(m, {FaceId(99)}), InvalidInput);
  EXPECT_EQ(m, before);
  // 0 is documented as doing nothing.
  EXPECT_FALSE(rind_thickness(m, {face_by_rank(m, 0)}, {0.0, true}).applied);
  EXPECT_EQ(m, before);
}

}  // namespace
}  // namespace topmod::testing
