// Every scheme of the subdivision half of the catalogue on every fixture mesh: exact
// V', E', F', face-degree and valence histograms from docs/operators.md section 4,
// genus and components unchanged, validate() true; then iterated until the mesh
// passes 100k faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "dlfl/errors.h"
#include "remesh/dense_mesh.h"
#include "remesh/dual.h"
#include "remesh/face_copy.h"
#include "remesh/scheme_fixtures.h"
#include "remesh/subdivision.h"
#include "remesh/triangulation.h"
#include "remesh/truncation.h"

namespace topmod::testing {
namespace {

struct In {
  long V, E, F;
  Hist D, Val;  // face degrees, valences
};
In in_of(const Mesh& m) {
  const MeshStats& s = stats_of(m);
  return {long(s.vertices), long(s.edges), long(s.faces), s.face_degrees, s.valences};
}

bool has_degree_below(const Mesh& m, uint32_t d) {
  for (FaceId f : m.faces())
    if (m.degree(f) < d) return true;
  return false;
}

// Face-copy schemes (4, 4.14-4.16): face faces n_f, E quads, vertex faces d_v, valence 4.
Expected face_copy(const In& i) {
  Expected x{2 * i.E, 4 * i.E, i.F + i.E + i.V, i.D, {}};
  add(x.degrees, 4, size_t(i.E));
  add(x.degrees, i.Val);
  add(x.valences, 4, size_t(2 * i.E));
  return x;
}

// Doo-Sabin with its check: the 2-gon face faces (old 2-gons) and vertex faces
// (valence-2 vertices) are not made, so each of them loses one edge and one face,
// and each point in such a 2-gon loses one edge.
Expected doo_sabin_checked(const Mesh& m) {
  const In i = in_of(m);
  Expected x = face_copy(i);
  long removed = 0;
  if (i.D.count(2)) removed += long(i.D.at(2));
  if (i.Val.count(2)) removed += long(i.Val.at(2));
  x.E -= removed;
  x.F -= removed;
  x.degrees.erase(2);
  x.valences.clear();
  for (FaceId f : m.faces())
    for (CornerId c : m.face_corners(f)) {
      uint32_t val = 4;
      if (m.degree(f) == 2) --val;
      if (m.valence(m.vertex(c)) == 2) --val;
      add(x.valences, val, 1);
    }
  return x;
}

struct Scheme {
  std::string name;
  std::function<Mesh(const Mesh&)> run;
  std::function<Expected(const Mesh&)> expect;
  uint32_t min_degree = 1;  // faces below this degree are refused
};

std::vector<Scheme> schemes() {
  std::vector<Scheme> s;
  s.push_back({"dual (accurate)", [](const Mesh& m) { return dual(m); },
               [](const Mesh& m) {
                 const In i = in_of(m);
                 return Expected{i.F, i.E, i.V, i.Val, i.D};
               }});
  s.push_back({"dual (fast)", [](const Mesh& m) { return dual(m, {.fast = true}); },
               [](const Mesh& m) {
                 const In i = in_of(m);
                 return Expected{i.F, i.E, i.V, i.Val, i.D};
               }});
  auto quads = [](const Mesh& m) {  // 4.11, 4.12
    const In i = in_of(m);
    Expected x{i.V + i.E + i.F, 4 * i.E, 2 * i.E, {{4, size_t(2 * i.E)}}, i.Val};
    add(x.valences, 4, size_t(i.E));
    add(x.valences, i.D);
    return x;
  };
  s.push_back({"linear-vertex-insertion", linear_vertex_insertion, quads});
  s.push_back({"catmull-clark", catmull_clark, quads});
  s.push_back({"loop", loop, [](const Mesh& m) {  // 4.22: central n-gons + 2E triangles
                 const In i = in_of(m);
                 Expected x{i.V + i.E, 4 * i.E, i.F + 2 * i.E, i.D, i.Val};
                 add(x.degrees, 3, size_t(2 * i.E));
                 add(x.valences, 6, size_t(i.E));
                 return x;
               }});
  auto sqrt3_shape = [](const Mesh& m) {  // 4.4, 4.2: triangles, old d_v, centroid 2n_f
    const In i = in_of(m);
    Expected x{i.V + i.F, 3 * i.E, 2 * i.E, {{3, size_t(2 * i.E)}}, i.Val};
    add(x.valences, remap(i.D, [](uint32_t n) { return 2 * n; }));
    return x;
  };
  s.push_back({"sqrt3", sqrt3, sqrt3_shape});
  s.push_back({"dual-vertex-truncation", dual_vertex_truncation, sqrt3_shape});
  s.push_back({"root3", root3, sqrt3_shape, 2});
  s.push_back({"stellate", stellate, [](const Mesh& m) {  // 4.5: old 2d_v, centroid n_f
                 const In i = in_of(m);
                 Expected x{i.V + i.F, 3 * i.E, 2 * i.E, {{3, size_t(2 * i.E)}}, remap(i.Val, [](uint32_t d) {
                              return 2 * d;
                            })};
                 add(x.valences, i.D);
                 return x;
               }});
  s.push_back({"triangulate", triangulate, [](const Mesh& m) {  // 4.3
                 const In i = in_of(m);
                 Expected x{i.V, i.E, i.F, {}, {}};
                 for (auto [n, cnt] : i.D) {
                   if (n == 3) {
                     add(x.degrees, 3, cnt);
                     continue;
                   }
                   x.V += long(cnt);
                   x.E += long(n * cnt);
                   x.F += long((n - 1) * cnt);
                   add(x.degrees, 3, n * cnt);
                   add(x.valences, n, cnt);  // the apexes
                 }
                 // An old vertex gains one edge per corner in a fanned face.
                 for (VertexId v : m.vertices()) {
                   uint32_t d = m.valence(v);
                   for (CornerId c : m.vertex_corners(v)) d += m.degree(m.face(c)) != 3;
                   add(x.valences, d, 1);
                 }
                 return x;
               }});
  s.push_back({"honeycomb", honeycomb, [](const Mesh& m) {  // 4.8
                 const In i = in_of(m);
                 Expected x{2 * i.E, 3 * i.E, i.F + i.V, i.D, {{3, size_t(2 * i.E)}}};
                 add(x.degrees, remap(i.Val, [](uint32_t d) { return 2 * d; }));
                 return x;
               }});
  s.push_back(
      {"vertex-truncation", [](const Mesh& m) { return vertex_truncation(m); },
       [](const Mesh& m) {  // 4.9
         const In i = in_of(m);
         Expected x{2 * i.E, 3 * i.E, i.F + i.V, remap(i.D, [](uint32_t n) { return 2 * n; }), {{3, size_t(2 * i.E)}}};
         add(x.degrees, i.Val);
         return x;
       }});
  s.push_back({"simplest", simplest, [](const Mesh& m) {  // 4.17
                 const In i = in_of(m);
                 Expected x{i.E, 2 * i.E, i.F + i.V, i.D, {{4, size_t(i.E)}}};
                 add(x.degrees, i.Val);
                 return x;
               }});
  s.push_back({"doo-sabin", [](const Mesh& m) { return doo_sabin(m); }, doo_sabin_checked, 2});
  s.push_back({"doo-sabin (no check)", [](const Mesh& m) { return doo_sabin(m, {.check = false}); },
               [](const Mesh& m) { return face_copy(in_of(m)); }, 2});
  s.push_back({"corner-cutting", [](const Mesh& m) { return corner_cutting(m); },
               [](const Mesh& m) { return face_copy(in_of(m)); }, 3});
  s.push_back({"modified-corner-cutting", [](const Mesh& m) { return modified_corner_cutting(m); },
               [](const Mesh& m) { return face_copy(in_of(m)); }, 3});
  s.push_back({"doo-sabin-bc", doo_sabin_bc, [](const Mesh& m) {  // 4.30
                 const In i = in_of(m);
                 Expected x{4 * i.E, 7 * i.E, i.F + i.V + 2 * i.E, remap(i.D, [](uint32_t n) { return 2 * n; }), {}};
                 add(x.degrees, 4, size_t(2 * i.E));
                 add(x.degrees, i.Val);
                 // Points of the midpoints' (removed) 2-gon vertex faces lose an edge.
                 add(x.valences, 3, size_t(2 * i.E));
                 add(x.valences, 4, size_t(2 * i.E));
                 return x;
               }});
  s.push_back({"doo-sabin-bc-new", [](const Mesh& m) { return doo_sabin_bc_new(m); },
               [](const Mesh& m) {  // 4.31: inner 2n_f-gons, two pentagons per edge
                 const In i = in_of(m);
                 Expected x{i.V + 4 * i.E, 7 * i.E, i.F + 2 * i.E, remap(i.D, [](uint32_t n) { return 2 * n; }), i.Val};
                 add(x.degrees, 5, size_t(2 * i.E));
                 add(x.valences, 3, size_t(4 * i.E));
                 return x;
               }});
  s.push_back({"dome", [](const Mesh& m) { return dome(m); }, [](const Mesh& m) {  // 4.32
                 const In i = in_of(m);
                 Expected x{i.V + 59 * i.E, 116 * i.E, i.F + 56 * i.E, remap(i.D, [](uint32_t n) { return 4 * n; }),
                            remap(i.Val, [](uint32_t d) { return 2 * d; })};
                 add(x.degrees, 4, size_t(56 * i.E));
                 // Edge-split points and rings 1..6 have valence 4, the cap ring 3.
                 add(x.valences, 4, size_t(3 * i.E + 6 * 4 * 2 * i.E));
                 add(x.valences, 3, size_t(4 * 2 * i.E));
                 return x;
               }});
  return s;
}

std::vector<NamedMesh> fixtures() {
  return {{"cube", cube_mesh()},     {"tetrahedron", tetrahedron_mesh()}, {"torus", torus_mesh()},
          {"genus3", genus3_mesh()}, {"hexagonal prism", prism_mesh(6)},  {"cube with a 2-gon", digon_cube_mesh()}};
}

TEST(Fixtures, NewMeshesHaveTheirShape) {
  EXPECT_EQ(counts(genus3_mesh()), (Counts{64, 136, 68, 1, 3}));
  EXPECT_EQ(counts(prism_mesh(6)), (Counts{12, 18, 8, 1, 0}));
  EXPECT_EQ(counts(digon_cube_mesh()), (Counts{8, 13, 7, 1, 0}));
  EXPECT_VALID(genus3_mesh());
  EXPECT_VALID(digon_cube_mesh());
}

TEST(Schemes, ExactShapeOnEveryFixture) {
  for (const Scheme& s : schemes())
    for (const NamedMesh& fx : fixtures()) {
      const std::string what = s.name + " on " + fx.name;
      const Mesh before = fx.mesh;
      if (has_degree_below(fx.mesh, s.min_degree)) {
        EXPECT_THROW(s.run(fx.mesh), InvalidInput) << what;
        continue;
      }
      const Mesh out = s.run(fx.mesh);
      expect_shape(fx.mesh, out, s.expect(fx.mesh), what);
      EXPECT_TRUE(fx.mesh == before) << what << ": the input changed";
    }
}

TEST(Schemes, ConversionsProduceWhatTheyPromise) {
  for (const NamedMesh& fx : fixtures()) {
    SCOPED_TRACE(fx.name);
    auto all_degrees = [](const Mesh& m, uint32_t d) {
      for (FaceId f : m.faces())
        if (m.degree(f) != d) return false;
      return true;
    };
    auto all_valences = [](const Mesh& m, uint32_t d) {
      for (VertexId v : m.vertices())
        if (m.valence(v) != d) return false;
      return true;
    };
    EXPECT_TRUE(all_degrees(sqrt3(fx.mesh), 3));
    EXPECT_TRUE(all_degrees(triangulate(fx.mesh), 3));
    EXPECT_TRUE(all_degrees(stellate(fx.mesh), 3));
    EXPECT_TRUE(all_degrees(catmull_clark(fx.mesh), 4));
    EXPECT_TRUE(all_degrees(linear_vertex_insertion(fx.mesh), 4));
    EXPECT_TRUE(all_valences(simplest(fx.mesh), 4));
    EXPECT_TRUE(all_valences(doo_sabin(fx.mesh, {.check = false}), 4));
    EXPECT_TRUE(all_valences(honeycomb(fx.mesh), 3));
    EXPECT_TRUE(all_valences(vertex_truncation(fx.mesh), 3));
    if (!has_degree_below(fx.mesh, 3)) {
      EXPECT_TRUE(all_valences(doo_sabin(fx.mesh), 4));
      EXPECT_TRUE(all_valences(corner_cutting(fx.mesh), 4));
      // The dual triangulations: dual of a triangle mesh is all valence 3.
      EXPECT_TRUE(all_valences(dual(sqrt3(fx.mesh)), 3));
      EXPECT_TRUE(all_valences(dual(triangulate(fx.mesh)), 3));
      EXPECT_TRUE(all_valences(dual(stellate(fx.mesh)), 3));
    }
  }
}

TEST(Schemes, CubeExamplesOfTheSpecification) {
  const Mesh c = cube_mesh();
  EXPECT_EQ(counts(dual(c)), (Counts{6, 12, 8, 1, 0}));
  EXPECT_EQ(counts(root3(c)), (Counts{14, 36, 24, 1, 0}));
  EXPECT_EQ(counts(triangulate(c)), (Counts{14, 36, 24, 1, 0}));
  EXPECT_EQ(counts(sqrt3(c)), (Counts{14, 36, 24, 1, 0}));
  EXPECT_EQ(counts(dual_vertex_truncation(c)), (Counts{14, 36, 24, 1, 0}));
  EXPECT_EQ(counts(stellate(c)), (Counts{14, 36, 24, 1, 0}));
  EXPECT_EQ(counts(honeycomb(c)), (Counts{24, 36, 14, 1, 0}));
  EXPECT_EQ(counts(vertex_truncation(c)), (Counts{24, 36, 14, 1, 0}));
  EXPECT_EQ(counts(linear_vertex_insertion(c)), (Counts{26, 48, 24, 1, 0}));
  EXPECT_EQ(counts(catmull_clark(c)), (Counts{26, 48, 24, 1, 0}));
  EXPECT_EQ(counts(doo_sabin(c)), (Counts{24, 48, 26, 1, 0}));
  EXPECT_EQ(counts(corner_cutting(c)), (Counts{24, 48, 26, 1, 0}));
  EXPECT_EQ(counts(modified_corner_cutting(c)), (Counts{24, 48, 26, 1, 0}));
  EXPECT_EQ(counts(simplest(c)), (Counts{12, 24, 14, 1, 0}));
  EXPECT_EQ(counts(loop(c)), (Counts{20, 48, 30, 1, 0}));
  EXPECT_EQ(counts(doo_sabin_bc(c)), (Counts{48, 84, 38, 1, 0}));
  EXPECT_EQ(counts(doo_sabin_bc_new(c)), (Counts{56, 84, 30, 1, 0}));
  EXPECT_EQ(counts(dome(c)), (Counts{716, 1392, 678, 1, 0}));
  // A triangle mesh is returned unchanged by triangulate.
  EXPECT_EQ(counts(triangulate(tetrahedron_mesh())), (Counts{4, 6, 4, 1, 0}));
}

// Doo-Sabin's check glues away the 2-gons of its result (one per 2-gon face and per
// valence-2 vertex of the input): each takes one edge and one face with it, and no vertex
// moves. On the cube with split edges (12 valence-2 vertices) and on the cube with a 2-gon,
// in storage order or after edits (operators append their corners out of face order).
TEST(Schemes, DooSabinCheckGluesAwayTheTwoGons) {
  Mesh edited = split_all_edges(cube_mesh(), 2);
  edited.insert_edge(edited.first_corner(FaceId(0)), edited.next(edited.next(edited.first_corner(FaceId(0)))));
  for (const Mesh& m : {split_all_edges(cube_mesh(), 2), digon_cube_mesh(), edited}) {
    const Mesh all = doo_sabin(m, {.check = false});
    const Mesh glued = doo_sabin(m, {.check = true});
    EXPECT_VALID(glued);
    long digons = 0;
    for (FaceId f : all.faces()) digons += all.degree(f) == 2;
    ASSERT_GT(digons, 0);
    EXPECT_EQ(counts(glued),
              (Counts{long(all.num_vertices()), long(all.num_edges()) - digons, long(all.num_faces()) - digons, 1, 0}));
    for (FaceId f : glued.faces()) EXPECT_NE(glued.degree(f), 2u);
    std::vector<Vec3> a, g;
    for (VertexId v : all.vertices()) a.push_back(all.position(v));
    for (VertexId v : glued.vertices()) g.push_back(glued.position(v));
    EXPECT_EQ(g, a);
  }
}

TEST(Schemes, CatmullClarkTwiceOnTheCube) {
  // What `topmod-cli --primitive cube --op catmull-clark:levels=2 --stats` reports.
  const Mesh m = catmull_clark(catmull_clark(cube_mesh()));
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{98, 192, 96, 1, 0}));
  EXPECT_EQ(compute_stats(m).face_degrees, (Hist{{4, 96}}));
}

// Level after level from the cube and the genus-3 slab until the mesh passes 100k faces
// (at least two levels; a level whose predicted size exceeds 1.5M faces is not run, and
// schemes that stop growing, such as triangulate on a triangle mesh, stop after three).
TEST(Schemes, IteratedStaysValidAndExact) {
  for (const Scheme& s : schemes()) {
    for (const NamedMesh& fx : {NamedMesh{"cube", cube_mesh()}, NamedMesh{"genus3", genus3_mesh()}}) {
      Mesh m = fx.mesh;
      int level = 0;
      size_t largest = m.num_faces();
      while (m.num_faces() <= 100000) {
        const Expected x = s.expect(m);
        if (level >= 2 && x.F > 1500000) break;
        Mesh next = s.run(m);
        expect_shape(m, next, x, s.name + " level " + std::to_string(level + 1) + " from " + fx.name);
        if (::testing::Test::HasFailure()) return;
        const bool grew = next.num_faces() > largest;
        largest = std::max(largest, next.num_faces());
        m = std::move(next);
        ++level;
        // dual and triangulate (after its first level) do not grow: a few levels suffice.
        if (!grew && level >= 3) break;
      }
      EXPECT_GE(level, 2) << s.name;
    }
  }
}

}  // namespace
}  // namespace topmod::testing
