#pragma once
// Meshes, expected-shape arithmetic and the common checks shared by the tests of the
// remeshing schemes (tests/remesh).
//
// A Shape is what a scheme's specification (docs/operators.md section 4) predicts
// about its output: V, E, F, components, genus, and the face-degree and valence
// histograms, written as functions of the input's Shape. The tests compute the
// expectation from the input's measured statistics and compare it with the output's.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "dlfl/mesh.h"
#include "dlfl/stats.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

using Histogram = std::map<uint32_t, size_t>;

struct Shape {
  long V = 0, E = 0, F = 0, components = 0, genus = 0;
  Histogram degrees, valences;
  bool operator==(const Shape&) const = default;
};

inline std::ostream& operator<<(std::ostream& o, const Histogram& h) {
  o << "{";
  for (auto [k, n] : h) o << " " << k << ":" << n;
  return o << " }";
}
inline std::ostream& operator<<(std::ostream& o, const Shape& s) {
  return o << "V=" << s.V << " E=" << s.E << " F=" << s.F << " components=" << s.components << " genus=" << s.genus
           << " degrees=" << s.degrees << " valences=" << s.valences;
}

inline Shape shape_of(const Mesh& m) {
  const MeshStats st = compute_stats(m);
  Shape s;
  s.V = long(st.vertices);
  s.E = long(st.edges);
  s.F = long(st.faces);
  s.components = long(st.components);
  s.genus = st.genus;
  s.degrees = st.face_degrees;
  s.valences = st.valences;
  return s;
}

// h with every key k replaced by f(k) (counts of equal images add up).
inline Histogram remap(const Histogram& h, const std::function<uint32_t(uint32_t)>& f) {
  Histogram out;
  for (auto [k, n] : h) out[f(k)] += n;
  return out;
}
inline Histogram operator+(Histogram a, const Histogram& b) {
  for (auto [k, n] : b) a[k] += n;
  return a;
}
inline Histogram single(uint32_t key, long count) {
  Histogram h;
  if (count > 0) h[key] = size_t(count);
  return h;
}

// `in` with new counts and histograms (components and genus kept).
inline Shape with_counts(const Shape& in, long V, long E, long F, Histogram degrees, Histogram valences) {
  Shape s = in;
  s.V = V;
  s.E = E;
  s.F = F;
  s.degrees = std::move(degrees);
  s.valences = std::move(valences);
  return s;
}

// The dual (docs/operators.md 0.5): V' = F, E' = E, F' = V, degrees and valences swap.
inline Shape dual_shape(const Shape& s) {
  Shape d = s;
  d.V = s.F;
  d.F = s.V;
  d.degrees = s.valences;
  d.valences = s.degrees;
  return d;
}

// ---- meshes ---------------------------------------------------------------------

// Two n-gons glued along their boundary: valence-2 vertices.
inline Mesh sheet_mesh(int n) {
  std::vector<Vec3> pos;
  std::vector<uint32_t> front, back;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    pos.push_back({std::cos(a), std::sin(a), 0.0});
    front.push_back(uint32_t(i));
    back.push_back(uint32_t((n - i) % n));
  }
  return make_mesh(pos, {front, back});
}

// A cube and a tetrahedron in one mesh (two components).
inline Mesh two_components() {
  return make_mesh({{1, 1, 1},
                    {1, 1, -1},
                    {-1, 1, -1},
                    {-1, 1, 1},
                    {1, -1, 1},
                    {1, -1, -1},
                    {-1, -1, -1},
                    {-1, -1, 1},
                    {4, 1, 1},
                    {4, -1, -1},
                    {2, 1, -1},
                    {2, -1, 1}},
                   {{0, 1, 2, 3},
                    {4, 5, 1, 0},
                    {5, 6, 2, 1},
                    {6, 7, 3, 2},
                    {7, 4, 0, 3},
                    {7, 6, 5, 4},
                    {8, 9, 10},
                    {8, 10, 11},
                    {8, 11, 9},
                    {9, 11, 10}});
}

// Every mesh a scheme is tried on.
inline std::vector<NamedMesh> scheme_fixture() {
  return {{"cube", cube_mesh()},
          {"tetrahedron", tetrahedron_mesh()},
          {"torus", torus_mesh(4, 4)},
          {"genus3", genus3_mesh()},
          {"heptagonal-prism", prism_mesh(7)},
          {"hexagonal-prism", prism_mesh(6)},
          {"hexagon-sheet", sheet_mesh(6)},
          {"cube-with-digon", digon_cube_mesh()},
          {"one-vertex-torus", one_vertex_torus()},
          {"two-components", two_components()}};
}

// A scheme under test: how to run it and what its specification predicts.
struct SchemeCase {
  std::string name;
  std::function<Mesh(const Mesh&)> run;
  std::function<Shape(const Shape&)> expect;
};

// The common checks: valid, exact shape, genus and components unchanged.
inline void expect_scheme_shape(const SchemeCase& sc, const NamedMesh& in) {
  SCOPED_TRACE(sc.name + " on " + in.name);
  const Shape before = shape_of(in.mesh);
  const Mesh out = sc.run(in.mesh);
  ASSERT_VALID(out);
  const Shape after = shape_of(out);
  const Shape want = sc.expect(before);
  EXPECT_EQ(after, want);
  EXPECT_EQ(after.genus, before.genus);
  EXPECT_EQ(after.components, before.components);
}

// Outward orientation survives: on meshes that enclose a positive volume, so does
// the result (a scheme that turned its faces round would give a negative volume).
inline void expect_scheme_keeps_orientation(const SchemeCase& sc) {
  for (const NamedMesh& in : {NamedMesh{"cube", cube_mesh()}, NamedMesh{"genus3", genus3_mesh()},
                              NamedMesh{"torus", torus_mesh(6, 5)}, NamedMesh{"prism", prism_mesh(7)}}) {
    SCOPED_TRACE(sc.name + " on " + in.name);
    ASSERT_GT(signed_volume(in.mesh), 0.0);
    EXPECT_GT(signed_volume(sc.run(in.mesh)), 0.0);
  }
}

// Applies the scheme level after level from `start` until the mesh has more than
// `face_limit` faces (at least two levels), checking every level.
inline void expect_scheme_iterates(const SchemeCase& sc, const std::string& start_name, Mesh mesh,
                                   long face_limit = 100000) {
  int level = 0;
  Shape before = shape_of(mesh);
  while (level < 2 || before.F <= face_limit) {
    SCOPED_TRACE(sc.name + " from " + start_name + ", level " + std::to_string(level + 1));
    mesh = sc.run(mesh);
    ASSERT_VALID(mesh);
    const Shape after = shape_of(mesh);
    ASSERT_EQ(after, sc.expect(before));
    ASSERT_EQ(after.genus, before.genus);
    before = after;
    ++level;
  }
}

// The level test of one scheme of `cases` (found by name): iterated from the cube and
// from the genus-3 plate past 100k faces.
inline void expect_scheme_levels(const std::vector<SchemeCase>& cases, const std::string& name) {
  for (const SchemeCase& sc : cases)
    if (sc.name == name) {
      expect_scheme_iterates(sc, "cube", cube_mesh());
      expect_scheme_iterates(sc, "genus3", genus3_mesh());
      return;
    }
  FAIL() << "no scheme " << name;
}

// The names of `cases` without the parameter variants (names with a space), one level
// test each, so that they can run in parallel.
inline std::vector<std::string> names_without_variants(const std::vector<SchemeCase>& cases) {
  std::vector<std::string> names;
  for (const SchemeCase& sc : cases)
    if (sc.name.find(' ') == std::string::npos) names.push_back(sc.name);
  return names;
}

// Expects f() to throw an InvalidInput whose message contains `what`.
template <class F>
void expect_invalid_input(F&& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "expected an InvalidInput naming " << what;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

// The cube with texture coordinate (x, z) of its vertex at every corner.
inline Mesh cube_textured_by_xz() {
  Mesh m = cube_mesh();
  m.enable_texcoords();
  for (CornerId c : m.corners()) {
    const Vec3 p = m.position(m.vertex(c));
    m.set_texcoord(c, {p.x, p.z});
  }
  return m;
}

// On a result of cube_textured_by_xz(): texture coordinates interpolated like the
// positions, so every corner of a face in the plane y = 1 has texture coordinate (x, z)
// of its vertex (and there is such a face).
inline void expect_texcoords_follow_positions_on_top(const Mesh& out) {
  ASSERT_TRUE(out.has_texcoords());
  int checked = 0;
  for (FaceId f : out.faces()) {
    bool on_top = true;
    for (CornerId c : out.face_corners(f)) on_top &= std::fabs(out.position(out.vertex(c)).y - 1) < 1e-12;
    if (!on_top) continue;
    for (CornerId c : out.face_corners(f)) {
      const Vec3 p = out.position(out.vertex(c));
      EXPECT_NEAR(out.texcoord(c).u, p.x, 1e-12);
      EXPECT_NEAR(out.texcoord(c).v, p.z, 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// The tests every family of SchemeCases has: Family.ExactShapeOnEveryFixtureMesh,
// Family.KeepsOutwardOrientation and one FamilyLevels test per scheme (parameter
// variants left out), so that the level tests can run in parallel.
#define TOPMOD_SCHEME_FAMILY_TESTS(Family, cases)                                                             \
  TEST(Family, ExactShapeOnEveryFixtureMesh) {                                                                \
    const auto meshes = scheme_fixture();                                                                     \
    for (const SchemeCase& sc : cases())                                                                      \
      for (const NamedMesh& nm : meshes) expect_scheme_shape(sc, nm);                                         \
  }                                                                                                           \
  TEST(Family, KeepsOutwardOrientation) {                                                                     \
    for (const SchemeCase& sc : cases()) expect_scheme_keeps_orientation(sc);                                 \
  }                                                                                                           \
  class Family##Levels : public ::testing::TestWithParam<std::string> {};                                     \
  TEST_P(Family##Levels, IterateFromCubeAndGenus3PastOneHundredThousandFaces) {                               \
    expect_scheme_levels(cases(), GetParam());                                                                \
  }                                                                                                           \
  INSTANTIATE_TEST_SUITE_P(EveryScheme, Family##Levels, ::testing::ValuesIn(names_without_variants(cases())), \
                           scheme_test_name)

// The honeycomb mask of docs/operators.md 4.8 written out term by term, O(n^2) (n >= 2).
inline std::vector<Vec3> honeycomb_direct(const std::vector<Vec3>& m) {
  const size_t n = m.size();
  const double a = 1 / std::sqrt(2.0) - 0.25 + 5.0 / (4.0 * double(n));
  std::vector<Vec3> q(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const double w =
          i == j ? a
                 : (1 - a) * (3 + 2 * std::cos(2 * M_PI * (double(i) - double(j)) / double(n))) / (3 * double(n) - 5);
      q[i] += m[j] * w;
    }
  return q;
}

// A scheme's name as a test name: "dual-1264" -> "dual_1264".
inline std::string scheme_test_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string n;
  for (char c : p.param) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

// Whether some vertex of m lies within 1e-9 of p.
inline bool has_vertex_at(const Mesh& m, const Vec3& p, double tol = 1e-9) {
  for (VertexId v : m.vertices())
    if (distance(m.position(v), p) < tol) return true;
  return false;
}

// The valence of the vertex at p (0 when there is none).
inline uint32_t valence_at(const Mesh& m, const Vec3& p, double tol = 1e-9) {
  for (VertexId v : m.vertices())
    if (distance(m.position(v), p) < tol) return m.valence(v);
  return 0;
}

// ---- expected shapes of the subdivision-family schemes ------------------------------
// Derived from the formulas of docs/operators.md section 4 as functions of the input's
// counts and histograms (never from a scheme's output).

using Hist = Histogram;

struct Expected {
  long V = 0, E = 0, F = 0;
  Hist degrees, valences;
};

inline void add(Hist& h, uint32_t key, size_t n) {
  if (n) h[key] += n;
}
inline void add(Hist& h, const Hist& o) {
  for (auto [k, n] : o) add(h, k, n);
}
inline std::string text(const Hist& h) {
  std::string s = "{";
  for (auto [k, n] : h) s += " " + std::to_string(k) + ":" + std::to_string(n);
  return s + " }";
}

// compute_stats() of a mesh, remembered for the last mesh asked about (the iterated
// tests ask for the same big mesh's statistics several times).
inline const MeshStats& stats_of(const Mesh& m) {
  thread_local const Mesh* last = nullptr;
  thread_local size_t v = 0, e = 0, f = 0;
  thread_local MeshStats s;
  if (last != &m || v != m.num_vertices() || e != m.num_edges() || f != m.num_faces()) {
    s = compute_stats(m);
    last = &m;
    v = m.num_vertices(), e = m.num_edges(), f = m.num_faces();
  }
  return s;
}

// Checks validity, counts, histograms, and unchanged genus and components.
inline void expect_shape(const Mesh& in, const Mesh& out, const Expected& x, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_VALID(out);
  const MeshStats a = stats_of(in), b = compute_stats(out);
  EXPECT_EQ(long(b.vertices), x.V);
  EXPECT_EQ(long(b.edges), x.E);
  EXPECT_EQ(long(b.faces), x.F);
  EXPECT_EQ(b.genus, a.genus);
  EXPECT_EQ(b.components, a.components);
  EXPECT_EQ(b.face_degrees, x.degrees) << "got " << text(b.face_degrees) << " expected " << text(x.degrees);
  EXPECT_EQ(b.valences, x.valences) << "got " << text(b.valences) << " expected " << text(x.valences);
}

}  // namespace topmod::testing
