// wireframe, wireframe2, columns (operators.md 5.7-5.9).
#include "highgenus/wireframe.h"

#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "highgenus/rind.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

struct Named {
  const char* name;
  Mesh mesh;
};
std::vector<Named> inputs() {
  return {{"tetrahedron", make_tetrahedron()}, {"cube", make_cube()},
          {"octahedron", make_octahedron()},   {"dodecahedron", make_dodecahedron()},
          {"icosahedron", make_icosahedron()}, {"torus", torus_mesh(5, 4)}};
}

TEST(Wireframe, CountsAndGenusOfTheEdgeGraph) {
  for (auto& [name, base] : inputs()) {
    const long V = long(base.num_vertices()), E = long(base.num_edges());
    for (int variant = 0; variant < 2; ++variant) {
      Mesh m = base;
      if (variant == 0)
        wireframe(m);
      else
        wireframe2(m, {0.2, 0.3, true});
      EXPECT_TRUE(valid_and_subdivides(m)) << name;
      EXPECT_EQ(counts(m), (Counts{4 * E, 10 * E, 4 * E + 2 * V, 1, E - V + 1})) << name;
      const MeshStats st = compute_stats(m);
      EXPECT_EQ(st.valences.size(), 1u);
      EXPECT_EQ(st.valences.begin()->first, 5u) << name;
    }
  }
  Mesh cube = make_cube();
  wireframe(cube);
  EXPECT_EQ(counts(cube), (Counts{48, 120, 64, 1, 5}));
  Mesh dodeca = make_dodecahedron();
  wireframe(dodeca);
  EXPECT_EQ(counts(dodeca).genus, 11);
}

TEST(Wireframe, BeamWidthAndDepth) {
  const double w = 0.3, t = 0.2;
  auto fc = modified_corner_cutting_tagged(make_cube(), w);
  ASSERT_VALID(fc.mesh);
  EXPECT_EQ(counts(fc.mesh), (Counts{24, 48, 26, 1, 0}));
  // Every face-face point lies at distance w/2 from the lines of both edges of its old corner:
  // on the cube, at (1 - w/2) in two coordinates.
  for (FaceId h : fc.face_faces)
    for (VertexId v : face_vertices(fc.mesh, h)) {
      const Vec3 p = fc.mesh.position(v);
      int at_one = 0, inset = 0;
      for (int i = 0; i < 3; ++i) {
        at_one += std::fabs(std::fabs(p[i]) - 1) < 1e-12;
        inset += std::fabs(std::fabs(p[i]) - (1 - w / 2)) < 1e-12;
      }
      EXPECT_EQ(at_one, 1);
      EXPECT_EQ(inset, 2);
    }
  // wireframe2: the inner copy of each point lies at depth t along the beam's side walls.
  Mesh m = make_cube();
  wireframe2(m, {t, w, true});
  ASSERT_VALID(m);
  // The shell keeps the face-copy points as vertices 0..23 and their copies as 24..47.
  for (uint32_t i = 0; i < 24; ++i) {
    const Vec3 p = m.position(VertexId(i)), q = m.position(VertexId(24 + i));
    EXPECT_NEAR(distance(p, q), t, 1e-12);
    EXPECT_EQ(p, fc.mesh.position(VertexId(i)));
    // The inner copy is nearer the centre.
    EXPECT_LT(length(q), length(p));
  }
}

// Faces as cycles of vertex numbers, each rotated to start at its smallest, sorted.
std::vector<std::vector<uint32_t>> vertex_cycles(const Mesh& m) {
  std::vector<std::vector<uint32_t>> out;
  for (FaceId f : m.faces()) {
    std::vector<uint32_t> c;
    for (CornerId x : m.face_corners(f)) c.push_back(m.vertex(x).idx);
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// wireframe writes its result in one pass; it must be what the steps of 5.7 give one by one:
// the face-copy mesh, its shell, every copy moved to depth t along its beam sides' meeting
// line, and a tunnel (with cleanup) through every face face. Same vertices, same positions,
// same faces.
TEST(Wireframe, SameAsFaceCopyShellAndTunnels) {
  const double w = 0.3, t = 0.2;
  for (auto& [name, base] : inputs()) {
    const FaceCopyResult fc = modified_corner_cutting_tagged(base, w);
    const Mesh& a = fc.mesh;
    ShellResult sh = make_shell(a);
    for (FaceId h : fc.face_faces)
      for (CornerId c : a.face_corners(h)) {
        const Vec3 v0 = a.position(a.vertex(c));
        const Vec3 v1 = a.position(a.vertex(a.next(c))), v2 = a.position(a.vertex(a.prev(c)));
        const Vec3 v3 = a.position(a.vertex(a.next(a.next(a.mate(c)))));
        const Vec3 v4 = a.position(a.vertex(a.prev(a.mate(a.prev(c)))));
        const Vec3 n1 = unit(cross(v1 - v0, v3 - v0)), k2 = unit(cross(n1, v1 - v0));
        const Vec3 n3 = unit(cross(v2 - v0, v4 - v0)), k4 = unit(cross(v2 - v0, n3));
        sh.mesh.set_position(sh.copy_vertex[a.vertex(c).idx], v0 - unit(cross(k2, k4)) * t);
      }
    for (FaceId h : fc.face_faces) punch_tunnel(sh.mesh, h, sh.copy_face[h.idx], true);
    ASSERT_VALID(sh.mesh);
    Mesh m = base;
    wireframe2(m, {t, w, true});
    ASSERT_EQ(m.num_vertices(), sh.mesh.num_vertices()) << name;
    for (VertexId v : m.vertices()) EXPECT_LT(distance(m.position(v), sh.mesh.position(v)), 1e-12) << name;
    EXPECT_EQ(vertex_cycles(m), vertex_cycles(sh.mesh)) << name;
  }
}

TEST(Wireframe, RefusesBadInput) {
  Mesh m = make_cube();
  const Mesh before = m;
  EXPECT_THROW(wireframe(m, {1.5, true}), InvalidInput);
  EXPECT_THROW(wireframe2(m, {0.2, -0.1, true}), InvalidInput);
  EXPECT_EQ(m, before);
  Mesh p = make_point_sphere();
  EXPECT_THROW(wireframe(p), InvalidInput);
}

TEST(Columns, CountsAndGenus) {
  for (auto& [name, base] : inputs()) {
    const long V = long(base.num_vertices()), E = long(base.num_edges());
    for (int sm : {3, 4, 5, 8}) {
      Mesh m = base;
      columns(m, {0.1, sm});
      EXPECT_TRUE(valid_and_subdivides(m)) << name << " m=" << sm;
      const Counts c = counts(m);
      EXPECT_EQ(c.V, 2 * sm * E) << name;
      EXPECT_EQ(c.E - c.F, (2 * sm + 2) * E - 2 * V) << name;
      EXPECT_EQ(c.components, 1);
      EXPECT_EQ(c.genus, E - V + 1) << name;
      if (sm == 4) {
        EXPECT_EQ(c.E, 18 * E);
        EXPECT_EQ(c.F, 8 * E + 2 * V);
      }
    }
  }
  Mesh cube = make_cube();
  columns(cube);
  EXPECT_EQ(counts(cube), (Counts{96, 216, 112, 1, 5}));
}

TEST(Columns, CrossSectionsHaveTheRequestedRadius) {
  const Mesh base = make_cube();
  Mesh m = base;
  const double r = 0.2;
  columns(m, {r, 6});
  ASSERT_VALID(m);
  // Every vertex lies at distance r from the line of one cube edge.
  for (VertexId v : m.vertices()) {
    const Vec3 p = m.position(v);
    double best = 1e300;
    for (EdgeId e : base.edges()) {
      const Vec3 a = base.position(base.edge_vertex(e, 0)), b = base.position(base.edge_vertex(e, 1));
      const Vec3 u = unit(b - a), d = p - a;
      const double along = dot(d, u);
      if (along < 0 || along > distance(a, b)) continue;
      best = std::min(best, length(d - u * along));
    }
    EXPECT_NEAR(best, r, 1e-9);
  }
}

TEST(Columns, RefusesBadInput) {
  Mesh m = make_cube();
  const Mesh before = m;
  EXPECT_THROW(columns(m, {0.2, 2}), InvalidInput);
  EXPECT_THROW(columns(m, {0.2, 101}), InvalidInput);
  EXPECT_THROW(columns(m, {0.0, 4}), InvalidInput);
  EXPECT_THROW(columns(m, {1.2, 4}), InvalidInput);
  EXPECT_EQ(m, before);
}

}  // namespace
}  // namespace topmod::testing
