// The toolkit under the conversion schemes (remesh/conversion_kit.h): the dense view
// of a mesh, the batched corner normals, the O(n) honeycomb mask.
#include "remesh/conversion_kit.h"

#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "remesh/scheme_fixtures.h"

namespace topmod::testing {
namespace {

TEST(DenseView, MatchesTheMeshAndSkipsDeadSlotsAndPointSpheres) {
  Mesh m = genus3_mesh();
  // Leave dead slots behind: insert an edge and delete it again, delete a point-sphere.
  const FaceId f = face_by_rank(m, 3);
  const CornerId c = m.first_corner(f);
  auto r = m.insert_edge(c, m.next(m.next(c)));
  m.delete_edge(r.edge);
  auto ps = m.create_vertex({9, 9, 9});
  m.delete_vertex(ps.vertex);
  m.create_vertex({7, 7, 7});
  ASSERT_VALID(m);
  const DenseMesh d = dense_view(m);
  EXPECT_EQ(d.nv, m.num_vertices() - 1);
  EXPECT_EQ(d.ne, m.num_edges());
  EXPECT_EQ(d.nf, m.num_faces() - 1);
  EXPECT_EQ(d.nc, 2 * m.num_edges());
  ASSERT_EQ(d.ps_pos.size(), 1u);
  EXPECT_EQ(d.ps_pos[0], Vec3(7, 7, 7));
  for (uint32_t x = 0; x < d.nc; ++x) {
    const CornerId oc = d.orig_corner[x];
    EXPECT_EQ(d.orig_corner[d.nx[x]], m.next(oc));
    EXPECT_EQ(d.orig_corner[d.pv[x]], m.prev(oc));
    EXPECT_EQ(d.orig_corner[d.mt[x]], m.mate(oc));
    EXPECT_EQ(d.mt[d.mt[x]], x);
    EXPECT_EQ(d.ed[d.mt[x]], d.ed[x]);
    EXPECT_NE(d.primary[x], d.primary[d.mt[x]]);
    EXPECT_EQ(d.p(x), m.position(m.vertex(oc)));
    EXPECT_EQ(d.orig_face[d.fc[x]], m.face(oc));
    EXPECT_EQ(d.orig_corner[d.next_around(x)], m.next_around_vertex(oc));
    EXPECT_EQ(d.vt[d.nx[d.mt[x]]], d.vt[x]) << "sides face each other";
  }
  for (uint32_t f2 = 0; f2 < d.nf; ++f2) EXPECT_EQ(d.degree(f2), m.degree(d.orig_face[f2]));
}

// Corner normals of faces with concave and winged corners, batched, equal the core's.
TEST(FaceCornerGeometry, AgreesWithCornerNormal) {
  // An L-shaped prism (one reflex corner per cap) and a cube with a vertex in the
  // middle of one edge (a winged corner in each of the two faces at that edge).
  const std::vector<Vec3> l = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  std::vector<Vec3> pos = l;
  for (const Vec3& p : l) pos.push_back(p + Vec3{0, 0, 1});
  std::vector<std::vector<uint32_t>> faces = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (uint32_t i = 0; i < 6; ++i) faces.push_back({i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6});
  const Mesh lprism = make_mesh(pos, faces);
  const Mesh winged = make_mesh(
      {{1, 1, 1}, {1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}, {1, 1, 0}},
      {{0, 8, 1, 2, 3}, {4, 5, 1, 8, 0}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}, {7, 6, 5, 4}});
  int concave = 0, wing = 0;
  for (const Mesh* m : {&lprism, &winged}) {
    ASSERT_VALID(*m);
    const DenseMesh d = dense_view(*m);
    conversion_kit::FaceCornerGeometry g;
    for (uint32_t f = 0; f < d.nf; ++f) {
      g.compute(d, f);
      Vec3 sum;
      for (uint32_t k = 0; k < d.degree(f); ++k) {
        const Vec3 want = corner_normal(*m, d.orig_corner[d.face_begin[f] + k]);
        EXPECT_NEAR(distance(g.normal[k], want), 0.0, 1e-15);
        sum += want;
        concave += g.concave[k];
        wing += g.winged[k];
      }
      EXPECT_NEAR(distance(g.mean_normal(), sum / double(d.degree(f))), 0.0, 1e-15);
    }
  }
  EXPECT_EQ(concave, 2);  // the reflex corner of each L cap
  EXPECT_EQ(wing, 2);     // the mid-edge vertex in each of its two faces
}

TEST(HoneycombMask, EqualsTheDirectSumForEveryDegree) {
  conversion_kit::HoneycombMask mask;  // one mask for all degrees: its tables must follow n
  for (size_t n : {1, 2, 3, 4, 4, 5, 9, 3, 6, 7, 8, 2}) {
    std::vector<Vec3> m(n);
    for (size_t i = 0; i < n; ++i)
      m[i] = {std::cos(double(i) * 1.3) + 0.1 * double(i), std::sin(double(i)), 0.5 * double(i * i)};
    std::vector<Vec3> q;
    mask.apply(m, q);
    ASSERT_EQ(q.size(), n);
    // n = 1 is the identity; otherwise the weights of 4.8 summed term by term.
    const std::vector<Vec3> want = n == 1 ? m : honeycomb_direct(m);
    for (size_t i = 0; i < n; ++i) EXPECT_NEAR(distance(q[i], want[i]), 0.0, 1e-12) << "n = " << n << ", i = " << i;
  }
}

}  // namespace
}  // namespace topmod::testing
