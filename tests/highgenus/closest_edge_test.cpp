// closest-edge's indexed pair search against the all-pairs search it replaces: the same pairs
// in the same order, and the same meshes, on meshes where many pairs tie.
#include "highgenus/closest_edge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "highgenus/torus.h"
#include "io/mesh_io.h"
#include "ops/elementary.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

// The all-pairs search: every candidate of every pair of faces, sorted by distance (stable, so
// ties stay in the order of the loops), then joined greedily while the mesh changes, each edge
// looked up at the time of its join.
struct Reference {
  std::vector<EdgePair> pairs;  // those joined, in order
  MultiFaceHandleResult result;
};
Reference all_pairs_closest_edge(Mesh& m, const std::vector<FaceId>& faces) {
  const ClosestEdgeFrame frame = closest_edge_frame(m, faces);
  std::vector<EdgePair> all;
  for (size_t i = 0; i < faces.size(); ++i)
    for (size_t j = i + 1; j < faces.size(); ++j)
      for (CornerId ca : m.face_corners(faces[i]))
        for (CornerId cb : m.face_corners(faces[j]))
          if (spans_joining_quad(m, frame, i, ca, j, cb))
            all.push_back({ca, cb, distance(side_midpoint(m, ca), side_midpoint(m, cb))});
  std::stable_sort(all.begin(), all.end(),
                   [](const EdgePair& x, const EdgePair& y) { return x.distance < y.distance; });
  Reference ref;
  std::set<uint32_t> taken;
  std::vector<EdgeId> made;
  for (const EdgePair& p : all) {
    const EdgeId ea = m.edge(p.a), eb = m.edge(p.b);
    if (taken.count(ea.idx) || taken.count(eb.idx)) continue;
    taken.insert({ea.idx, eb.idx});
    ref.pairs.push_back(p);
    const ConnectSidesResult cs = connect_sides(m, p.a, p.b, true);
    for (EdgeId e : {cs.first, cs.second})
      if (e.valid()) made.push_back(e);
    ++ref.result.connections;
  }
  // Every normal computed afresh each time.
  for (EdgeId e : made) {
    if (!m.is_alive(e)) continue;
    const FaceId a = m.face(m.side(e, 0)), b = m.face(m.side(e, 1));
    if (a != b && length(face_normal(m, a) - face_normal(m, b)) < 1e-5)
      m.delete_edge(e, true);
    else
      ref.result.edges.push_back(e);
  }
  std::set<uint32_t> quads;
  for (EdgeId e : ref.result.edges)
    for (int s = 0; s < 2; ++s) {
      const FaceId f = m.face(m.side(e, s));
      if (m.degree(f) == 4 && quads.insert(f.idx).second) ref.result.faces.push_back(f);
    }
  return ref;
}

std::vector<FaceId> all_faces(const Mesh& m) {
  std::vector<FaceId> out;
  for (FaceId f : m.faces()) out.push_back(f);
  return out;
}

// Every third face, and every face of some other stride, so that partners are not neighbours.
std::vector<FaceId> every(const Mesh& m, size_t stride) {
  std::vector<FaceId> out;
  size_t k = 0;
  for (FaceId f : m.faces())
    if (k++ % stride == 0) out.push_back(f);
  return out;
}

// A subdivided cube with its vertices moved by a fixed pseudo-random amount: few exact ties,
// faces slightly bent.
Mesh jittered(int n) {
  Mesh m = make_spherical_cube({.n = n});
  uint32_t state = 12345;
  auto next = [&] {
    state = state * 1103515245u + 12345u;
    return double((state >> 8) & 0xffff) / 65536.0 - 0.5;
  };
  for (VertexId v : m.vertices()) m.set_position(v, m.position(v) + Vec3{next(), next(), next()} * 0.02);
  return m;
}

void expect_same_as_all_pairs(const Mesh& base, const std::vector<FaceId>& faces, const std::string& name) {
  Mesh ref_mesh = base;
  const Reference ref = all_pairs_closest_edge(ref_mesh, faces);
  const std::vector<EdgePair> pairs = closest_edge_pairs(base, faces);
  ASSERT_EQ(pairs.size(), ref.pairs.size()) << name;
  ASSERT_FALSE(pairs.empty()) << name;
  for (size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_EQ(pairs[k].a, ref.pairs[k].a) << name << " pair " << k;
    EXPECT_EQ(pairs[k].b, ref.pairs[k].b) << name << " pair " << k;
    EXPECT_EQ(pairs[k].distance, ref.pairs[k].distance) << name << " pair " << k;
  }
  Mesh m = base;
  const MultiFaceHandleResult r = multi_face_handle(m, faces, {.method = MultiFaceHandleMethod::ClosestEdge});
  EXPECT_EQ(write_dlfl_text(m), write_dlfl_text(ref_mesh)) << name;
  EXPECT_EQ(m, ref_mesh) << name;
  EXPECT_EQ(r.connections, ref.result.connections) << name;
  EXPECT_EQ(r.edges, ref.result.edges) << name;
  EXPECT_EQ(r.faces, ref.result.faces) << name;
  EXPECT_TRUE(validate(m).ok()) << name;
}

TEST(ClosestEdge, IndexedSearchMatchesAllPairs) {
  CreateTorusParams tp;
  tp.segments = 12;
  tp.section_vertices = 15;
  const Mesh torus = create_torus(tp).mesh;
  const Mesh sub = make_spherical_cube({.n = 6});
  const Mesh g3 = genus3_mesh();
  const Mesh rough = jittered(5);
  const Mesh ico = make_icosahedron();
  const Mesh ball = make_soccer_ball();
  for (const auto& [name, mesh, faces] : std::vector<std::tuple<std::string, const Mesh*, std::vector<FaceId>>>{
           {"icosahedron", &ico, all_faces(ico)},
           {"soccer ball", &ball, all_faces(ball)},
           {"cube 6x6", &sub, all_faces(sub)},
           {"cube 6x6, every third", &sub, every(sub, 3)},
           {"genus 3", &g3, all_faces(g3)},
           {"genus 3, every second", &g3, every(g3, 2)},
           {"torus 12x15", &torus, all_faces(torus)},
           {"jittered cube", &rough, all_faces(rough)},
           {"jittered cube, every fifth", &rough, every(rough, 5)}})
    expect_same_as_all_pairs(*mesh, faces, name);
}

// Progress rises from 0 to 1 (search up to one half, joins after); a stop asked during the
// search or during the joins throws Cancelled and leaves the mesh as it was.
TEST(ClosestEdge, ReportsProgressAndStopsWhenAsked) {
  const Mesh base = make_spherical_cube({.n = 6});
  const std::vector<FaceId> faces = all_faces(base);
  const MultiFaceHandleParams p{.method = MultiFaceHandleMethod::ClosestEdge};
  std::vector<double> seen;
  OperatorContext watch{[&](double f) {
    seen.push_back(f);
    return true;
  }};
  Mesh m = base;
  multi_face_handle(m, faces, p, watch);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0);
  EXPECT_LE(seen.back(), 1);
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](double f) { return f < 0.5; }));
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](double f) { return f >= 0.75; }));
  for (double stop_at : {0.0, 0.5, 0.75}) {
    Mesh c = base;
    const OperatorContext stop{[stop_at](double f) { return f < stop_at; }};
    EXPECT_THROW(multi_face_handle(c, faces, p, stop), Cancelled) << stop_at;
    EXPECT_EQ(c, base) << stop_at;
  }
}

}  // namespace
}  // namespace topmod::testing
