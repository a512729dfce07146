// The primitives: exact counts, histograms, genus, validity, outward orientation and
// vertex positions. Expected counts come from the formulas in ops/primitives.h and
// agree with the original's sample meshes (assets/topmod, its README table).
#include "ops/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "dlfl/geometry.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

using Histogram = std::map<uint32_t, size_t>;

Vec3 vertex_mean(const Mesh& m) {
  Vec3 c;
  for (VertexId v : m.vertices()) c += m.position(v);
  return c / double(m.num_vertices());
}

// Every face's normal points away from the solid's centre (convex solids only), and
// the enclosed volume is positive.
void expect_outward(const Mesh& m) {
  const Vec3 centre = vertex_mean(m);
  size_t inward = 0;
  for (FaceId f : m.faces())
    if (dot(face_normal(m, f), centroid(m, f) - centre) <= 0) ++inward;
  EXPECT_EQ(inward, 0u) << "faces whose normal points towards the centre";
  EXPECT_GT(signed_volume(m), 0.0);
}

void expect_on_unit_sphere(const Mesh& m) {
  double worst = 0;
  for (VertexId v : m.vertices()) worst = std::max(worst, std::abs(length(m.position(v)) - 1.0));
  EXPECT_LT(worst, 1e-12);
}

std::vector<double> edge_lengths(const Mesh& m) {
  std::vector<double> out;
  for (EdgeId e : m.edges()) out.push_back(distance(m.position(m.edge_vertex(e, 0)), m.position(m.edge_vertex(e, 1))));
  std::sort(out.begin(), out.end());
  return out;
}

void expect_all_edges(const Mesh& m, double len) {
  for (double l : edge_lengths(m)) EXPECT_NEAR(l, len, 1e-12);
}

struct Expect {
  Counts counts;
  Histogram degrees, valences;
};

void expect_mesh(const Mesh& m, const Expect& x) {
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), x.counts);
  MeshStats s = compute_stats(m);
  EXPECT_EQ(s.face_degrees, x.degrees);
  EXPECT_EQ(s.valences, x.valences);
  EXPECT_EQ(s.point_spheres, 0u);
}

TEST(Primitives, PointSphere) {
  Mesh m = make_point_sphere({1, 2, 3});
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{1, 0, 1, 1, 0}));
  MeshStats s = compute_stats(m);
  EXPECT_EQ(s.point_spheres, 1u);
  EXPECT_EQ(m.position(VertexId(0)), Vec3(1, 2, 3));
  EXPECT_TRUE(m.is_point_sphere(FaceId(0)));
}

TEST(Primitives, Tetrahedron) {
  Mesh m = make_tetrahedron();
  expect_mesh(m, {{4, 6, 4, 1, 0}, {{3, 4}}, {{3, 4}}});
  expect_outward(m);
  expect_all_edges(m, 2 * std::sqrt(2.0));
  // Inscribed in the cube: every vertex is a cube corner.
  for (VertexId v : m.vertices())
    for (int a = 0; a < 3; ++a) EXPECT_EQ(std::abs(m.position(v)[a]), 1.0);
}

// The original's cube.obj, as it lists its vertices and faces (1-based there).
const std::vector<Vec3> kCubeObjVertices{{1, 1, 1},  {1, 1, -1},  {-1, 1, -1},  {-1, 1, 1},
                                         {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}};
const std::vector<std::vector<uint32_t>> kCubeObjFaces{{1, 2, 3, 4}, {5, 6, 2, 1}, {6, 7, 3, 2},
                                                       {7, 8, 4, 3}, {8, 5, 1, 4}, {8, 7, 6, 5}};

std::vector<std::vector<uint32_t>> face_vertex_lists(const Mesh& m, uint32_t base = 0) {
  std::vector<std::vector<uint32_t>> out;
  for (FaceId f : m.faces()) {
    std::vector<uint32_t> vs;
    for (VertexId v : face_vertices(m, f)) vs.push_back(rank_of(m, v) + base);
    out.push_back(vs);
  }
  return out;
}

TEST(Primitives, CubeHasTheSampleOrder) {
  Mesh m = make_cube();
  expect_mesh(m, {{8, 12, 6, 1, 0}, {{4, 6}}, {{3, 8}}});
  expect_outward(m);
  expect_all_edges(m, 2.0);
  std::vector<Vec3> pos;
  for (VertexId v : m.vertices()) pos.push_back(m.position(v));
  EXPECT_EQ(pos, kCubeObjVertices);
  EXPECT_EQ(face_vertex_lists(m, 1), kCubeObjFaces);
  // Faces 0 and 1 share the edge between vertices 0 and 1.
  bool shared = false;
  for (CornerId c : m.face_corners(face_by_rank(m, 0)))
    if (m.face(m.mate(c)) == face_by_rank(m, 1)) shared = true;
  EXPECT_TRUE(shared);
}

// A cross-check against the project's copy of the sample file, when it is there.
TEST(Primitives, CubeMatchesAssetsCubeObj) {
  std::ifstream in(asset("topmod/cube.obj"));
  if (!in) in.open(asset("cube.obj"));
  if (!in) GTEST_SKIP() << "assets/topmod/cube.obj is not there";
  std::vector<Vec3> pos;
  std::vector<std::vector<uint32_t>> faces;
  std::string line;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Vec3 p;
      ls >> p.x >> p.y >> p.z;
      pos.push_back(p);
    } else if (tag == "f") {
      std::vector<uint32_t> f;
      std::string tok;
      while (ls >> tok) f.push_back(uint32_t(std::stoul(tok.substr(0, tok.find('/')))));
      faces.push_back(f);
    }
  }
  Mesh m = make_cube();
  std::vector<Vec3> mine;
  for (VertexId v : m.vertices()) mine.push_back(m.position(v));
  EXPECT_EQ(mine, pos);
  EXPECT_EQ(face_vertex_lists(m, 1), faces);
}

TEST(Primitives, Octahedron) {
  Mesh m = make_octahedron();
  expect_mesh(m, {{6, 12, 8, 1, 0}, {{3, 8}}, {{4, 6}}});
  expect_outward(m);
  expect_on_unit_sphere(m);
  expect_all_edges(m, std::sqrt(2.0));
}

TEST(Primitives, Dodecahedron) {
  Mesh m = make_dodecahedron();
  expect_mesh(m, {{20, 30, 12, 1, 0}, {{5, 12}}, {{3, 20}}});
  expect_outward(m);
  const double phi = (1 + std::sqrt(5.0)) / 2;
  expect_all_edges(m, 2 / phi);
  for (VertexId v : m.vertices()) EXPECT_NEAR(length(m.position(v)), std::sqrt(3.0), 1e-12);
  // Every face is planar: its vertices are at one distance along its normal.
  for (FaceId f : m.faces()) {
    const Vec3 n = face_normal(m, f), c = centroid(m, f);
    for (const Vec3& p : face_positions(m, f)) EXPECT_NEAR(dot(p - c, n), 0.0, 1e-12);
  }
}

TEST(Primitives, Icosahedron) {
  Mesh m = make_icosahedron();
  expect_mesh(m, {{12, 30, 20, 1, 0}, {{3, 20}}, {{5, 12}}});
  expect_outward(m);
  expect_all_edges(m, 2.0);
}

TEST(Primitives, SoccerBall) {
  Mesh m = make_soccer_ball();
  expect_mesh(m, {{60, 90, 32, 1, 0}, {{5, 12}, {6, 20}}, {{3, 60}}});
  expect_outward(m);
  // Cut at the thirds of the icosahedron's edges of length 2: regular faces of side 2/3.
  expect_all_edges(m, 2.0 / 3.0);
  // Every pentagon is surrounded by hexagons.
  for (FaceId f : m.faces()) {
    if (m.degree(f) != 5) continue;
    for (CornerId c : m.face_corners(f)) EXPECT_EQ(m.degree(m.face(m.mate(c))), 6u);
  }
}

TEST(Primitives, SphericalCubeDefault) {
  Mesh m = make_spherical_cube();
  expect_mesh(m, {{98, 192, 96, 1, 0}, {{4, 96}}, {{3, 8}, {4, 90}}});
  expect_outward(m);
  expect_on_unit_sphere(m);
  // The first eight vertices are the cube's corners, pushed onto the sphere, in the cube's order.
  for (uint32_t i = 0; i < 8; ++i) {
    const Vec3 p = m.position(vertex_by_rank(m, i)), q = unit(kCubeObjVertices[i]);
    EXPECT_NEAR(distance(p, q), 0.0, 1e-12) << i;
  }
  // The valence-3 vertices are exactly those corners.
  for (VertexId v : m.vertices()) EXPECT_EQ(m.valence(v) == 3, rank_of(m, v) < 8);
}

TEST(Primitives, SphericalCubeOtherSizes) {
  for (int n : {1, 2, 3, 5, 8}) {
    SCOPED_TRACE(n);
    Mesh m = make_spherical_cube({.n = n});
    const long q = 6L * n * n;
    Histogram valences{{3, 8}};
    if (n > 1) valences[4] = size_t(q + 2 - 8);
    expect_mesh(m, {{q + 2, 2 * q, q, 1, 0}, {{4, size_t(q)}}, valences});
    expect_outward(m);
    expect_on_unit_sphere(m);
  }
}

TEST(Primitives, SphericalCubeRefusesABadSize) {
  EXPECT_THROW(make_spherical_cube({.n = 0}), InvalidInput);
  EXPECT_THROW(make_spherical_cube({.n = 65}), InvalidInput);
}

// Geodesic dome of class (h, k): T = h^2 + hk + k^2; V = 10T + 2, E = 30T, F = 20T;
// the 12 icosahedron vertices keep valence 5, every other vertex has valence 6.
void expect_dome(int h, int k) {
  SCOPED_TRACE(::testing::Message() << "class (" << h << "," << k << ")");
  Mesh m = make_geodesic_dome({.h = h, .k = k});
  const long T = long(h) * h + long(h) * k + long(k) * k;
  Histogram valences{{5, 12}};
  if (T > 1) valences[6] = size_t(10 * T + 2 - 12);
  expect_mesh(m, {{10 * T + 2, 30 * T, 20 * T, 1, 0}, {{3, size_t(20 * T)}}, valences});
  expect_outward(m);
  expect_on_unit_sphere(m);
  // The valence-5 vertices sit exactly at the icosahedron's vertices.
  Mesh ico = make_icosahedron();
  for (VertexId v : m.vertices()) {
    if (m.valence(v) != 5) continue;
    double best = 1e9;
    for (VertexId w : ico.vertices()) best = std::min(best, distance(m.position(v), unit(ico.position(w))));
    EXPECT_LT(best, 1e-12);
  }
}

TEST(Primitives, GeodesicDomeDefaultIsClass33) {
  Mesh m = make_geodesic_dome();
  EXPECT_EQ(counts(m), (Counts{272, 810, 540, 1, 0}));
  expect_dome(3, 3);
}

TEST(Primitives, GeodesicDomeAllClasses) {
  for (auto [h, k] : std::vector<std::pair<int, int>>{
           {1, 0}, {0, 1}, {2, 0}, {3, 0}, {5, 0}, {1, 1}, {2, 2}, {4, 4}, {2, 1}, {1, 2}, {3, 1}, {3, 2}, {5, 3}})
    expect_dome(h, k);
}

TEST(Primitives, GeodesicDomeClassOneZeroIsTheIcosahedron) {
  Mesh m = make_geodesic_dome({.h = 1, .k = 0});
  Mesh ico = make_icosahedron();
  std::vector<double> a = edge_lengths(m), b = edge_lengths(ico);
  ASSERT_EQ(a.size(), b.size());
  const double scale = 1.0 / length(ico.position(VertexId(0)));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i] * scale, 1e-12);
}

// (h, k) and (k, h) are mirror images: the same edge lengths.
TEST(Primitives, GeodesicDomeMirrorClassesHaveTheSameEdges) {
  for (auto [h, k] : std::vector<std::pair<int, int>>{{2, 1}, {3, 1}, {4, 3}}) {
    std::vector<double> a = edge_lengths(make_geodesic_dome({.h = h, .k = k}));
    std::vector<double> b = edge_lengths(make_geodesic_dome({.h = k, .k = h}));
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
  }
}

TEST(Primitives, GeodesicDomeRefusesClassZero) {
  try {
    make_geodesic_dome({.h = 0, .k = 0});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("h + k"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_geodesic_dome({.h = 33, .k = 0}), InvalidInput);
  EXPECT_THROW(make_geodesic_dome({.h = 1, .k = -1}), InvalidInput);
}

// The dual: V = 20T, E = 30T, F = 10T + 2 with 12 pentagons; every vertex of valence 3.
void expect_fullerene(int h, int k) {
  SCOPED_TRACE(::testing::Message() << "class (" << h << "," << k << ")");
  Mesh m = make_buckminsterfullerene({.h = h, .k = k});
  const long T = long(h) * h + long(h) * k + long(k) * k;
  Histogram degrees{{5, 12}};
  if (T > 1) degrees[6] = size_t(10 * T - 10);
  expect_mesh(m, {{20 * T, 30 * T, 10 * T + 2, 1, 0}, degrees, {{3, size_t(20 * T)}}});
  expect_outward(m);
  expect_on_unit_sphere(m);
}

TEST(Primitives, BuckminsterfullereneDefault) {
  Mesh m = make_buckminsterfullerene();
  EXPECT_EQ(counts(m), (Counts{540, 810, 272, 1, 0}));
  EXPECT_EQ(compute_stats(m).face_degrees, (Histogram{{5, 12}, {6, 260}}));
  expect_fullerene(3, 3);
}

TEST(Primitives, BuckminsterfullereneOtherClasses) {
  for (auto [h, k] : std::vector<std::pair<int, int>>{{1, 0}, {1, 1}, {2, 0}, {2, 1}, {4, 0}}) expect_fullerene(h, k);
}

// The dual of the dome has a vertex per dome face, at that face's projected centroid.
TEST(Primitives, BuckminsterfullereneVerticesAreDomeFaceCentroids) {
  Mesh dome = make_geodesic_dome({.h = 2, .k = 1});
  Mesh m = make_buckminsterfullerene({.h = 2, .k = 1});
  ASSERT_EQ(m.num_vertices(), dome.num_faces());
  uint32_t r = 0;
  for (FaceId f : dome.faces()) {
    EXPECT_NEAR(distance(m.position(vertex_by_rank(m, r)), unit(centroid(dome, f))), 0.0, 1e-12);
    ++r;
  }
}

// Distance of p from the core circle (radius R in the xz plane).
double from_core(const Vec3& p, double R) { return std::hypot(std::hypot(p.x, p.z) - R, p.y); }

Vec3 core_point(const Vec3& p, double R) {
  const double s = std::hypot(p.x, p.z);
  return {p.x / s * R, 0, p.z / s * R};
}

// Every face's normal points away from the polygonal core: the mean of the centres of
// the cross-sections its vertices belong to (for R > r, a vertex's nearest core point).
void expect_torus_outward(const Mesh& m, double R) {
  size_t inward = 0;
  for (FaceId f : m.faces()) {
    Vec3 core;
    for (const Vec3& p : face_positions(m, f)) core += core_point(p, R);
    core /= double(m.degree(f));
    if (dot(face_normal(m, f), centroid(m, f) - core) <= 0) ++inward;
  }
  EXPECT_EQ(inward, 0u);
  EXPECT_GT(signed_volume(m), 0.0);
}

TEST(Primitives, TorusDefault) {
  Mesh m = make_torus();
  expect_mesh(m, {{64, 128, 64, 1, 1}, {{4, 64}}, {{4, 64}}});
  expect_torus_outward(m, 4.0);
  for (VertexId v : m.vertices()) EXPECT_NEAR(from_core(m.position(v), 4.0), 2.0, 1e-12);
  // Below the smooth torus's volume 2 pi^2 R r^2, which the polygons lie inside of.
  EXPECT_LT(signed_volume(m), 2 * M_PI * M_PI * 4.0 * 4.0);
}

TEST(Primitives, TorusTriangulated) {
  TorusParams p;
  p.triangulate = true;
  Mesh m = make_torus(p);
  expect_mesh(m, {{64, 192, 128, 1, 1}, {{3, 128}}, {{6, 64}}});
  expect_torus_outward(m, 4.0);
}

void expect_torus(const TorusParams& p) {
  SCOPED_TRACE(::testing::Message() << "S=" << p.segments << " m=" << p.section_vertices << " k=" << p.partial_twists
                                    << " T=" << p.twists);
  Mesh m = make_torus(p);
  const long n = long(p.segments) * p.section_vertices;
  expect_mesh(m, {{n, 2 * n, n, 1, 1}, {{4, size_t(n)}}, {{4, size_t(n)}}});
  expect_torus_outward(m, p.radius);
  for (VertexId v : m.vertices()) EXPECT_NEAR(from_core(m.position(v), p.radius), p.section_radius, 1e-12);
}

TEST(Primitives, TorusSizesAndTwists) {
  for (int S : {3, 5, 12})
    for (int mm : {3, 4, 7})
      for (int kp : {0, 1, mm - 1}) {
        TorusParams p;
        p.segments = S;
        p.section_vertices = mm;
        p.partial_twists = kp;
        p.rotation_degrees = 30;
        p.radius = 3;
        p.section_radius = 1;
        expect_torus(p);
      }
  TorusParams p;
  p.segments = 24;
  p.twists = 1;
  p.partial_twists = 5;
  expect_torus(p);
}

// The angle of a vertex within its cross-section (measured from the y axis towards
// the outside of the core circle).
double section_angle(const Vec3& p, double R) { return std::atan2(std::hypot(p.x, p.z) - R, p.y); }

// A twist turns each section by the same step relative to the one before it,
// including the closing step from the last section back to the first: along every
// edge between two sections the angle within the section changes by
// -(T + k/m) 2 pi / S. Closing without the k-step shift would be off by 2 pi k/m there.
TEST(Primitives, TorusTwistClosesEvenly) {
  for (auto [T, kp] : std::vector<std::pair<int, int>>{{0, 3}, {0, 7}, {1, 0}, {2, 5}}) {
    SCOPED_TRACE(::testing::Message() << "T=" << T << " k=" << kp);
    TorusParams p;
    p.segments = 16;
    p.twists = T;
    p.partial_twists = kp;
    Mesh m = make_torus(p);
    EXPECT_VALID(m);
    const double step = -(T + kp / 8.0) * 2 * M_PI / 16;
    size_t across = 0;
    for (EdgeId e : m.edges()) {
      VertexId a = m.edge_vertex(e, 0), b = m.edge_vertex(e, 1);
      uint32_t sa = rank_of(m, a) / 8, sb = rank_of(m, b) / 8;
      if (sa == sb) continue;
      if (sb != (sa + 1) % 16) {
        std::swap(a, b);
        std::swap(sa, sb);
      }
      ASSERT_EQ(sb, (sa + 1) % 16);
      ++across;
      double d = section_angle(m.position(b), 4.0) - section_angle(m.position(a), 4.0) - step;
      d = std::remainder(d, 2 * M_PI);
      EXPECT_NEAR(d, 0.0, 1e-9) << "between sections " << sa << " and " << sb;
    }
    EXPECT_EQ(across, 128u);
  }
}

TEST(Primitives, TorusRefusesBadParameters) {
  TorusParams p;
  p.partial_twists = 8;  // m = 8: 0..7
  try {
    make_torus(p);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("partial-twists"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0..7"), std::string::npos) << e.what();
  }
  p = {};
  p.segments = 2;
  EXPECT_THROW(make_torus(p), InvalidInput);
  p = {};
  p.section_radius = 0;
  EXPECT_THROW(make_torus(p), InvalidInput);
}

// ---- registry entries -------------------------------------------------------------------

Registry primitives_registry() {
  Registry reg;
  register_primitive_operators(reg);
  return reg;
}

TEST(PrimitiveOperators, EveryPrimitiveIsRegisteredAndReplacesTheMesh) {
  Registry reg = primitives_registry();
  const std::map<std::string, Counts> expected{{"point-sphere", {1, 0, 1, 1, 0}},
                                               {"tetrahedron", {4, 6, 4, 1, 0}},
                                               {"cube", {8, 12, 6, 1, 0}},
                                               {"octahedron", {6, 12, 8, 1, 0}},
                                               {"dodecahedron", {20, 30, 12, 1, 0}},
                                               {"icosahedron", {12, 30, 20, 1, 0}},
                                               {"soccer-ball", {60, 90, 32, 1, 0}},
                                               {"spherical-cube", {98, 192, 96, 1, 0}},
                                               {"geodesic-dome", {272, 810, 540, 1, 0}},
                                               {"buckminsterfullerene", {540, 810, 272, 1, 0}},
                                               {"torus", {64, 128, 64, 1, 1}}};
  EXPECT_EQ(reg.all().size(), expected.size());
  for (const auto& [name, c] : expected) {
    SCOPED_TRACE(name);
    const OperatorSpec* spec = reg.find(name);
    ASSERT_NE(spec, nullptr);
    EXPECT_TRUE(spec->creates_mesh);
    EXPECT_EQ(spec->category, "Primitives");
    Mesh m = torus_mesh(3, 3);  // whatever was there is replaced
    run_operator(*spec, m, parse_params(*spec, m, {}));
    EXPECT_VALID(m);
    EXPECT_EQ(counts(m), c);
  }
}

TEST(PrimitiveOperators, ParametersReachTheConstruction) {
  Registry reg = primitives_registry();
  Mesh m;
  const OperatorSpec* dome = reg.find("geodesic-dome");
  run_operator(*dome, m, parse_params(*dome, m, {{"h", "2"}, {"k", "1"}}));
  EXPECT_EQ(counts(m), (Counts{72, 210, 140, 1, 0}));
  const OperatorSpec* torus = reg.find("torus");
  run_operator(*torus, m,
               parse_params(*torus, m, {{"segments", "5"}, {"cross-section-vertices", "3"}, {"triangulate", "true"}}));
  EXPECT_EQ(counts(m), (Counts{15, 45, 30, 1, 1}));
  const OperatorSpec* ps = reg.find("point-sphere");
  run_operator(*ps, m, parse_params(*ps, m, {{"x", "1.5"}, {"z", "-2"}}));
  EXPECT_EQ(m.position(vertex_by_rank(m, 0)), Vec3(1.5, 0, -2));
  EXPECT_EQ(reg.find("buckyball"), reg.find("buckminsterfullerene"));
  EXPECT_EQ(reg.find("truncated-icosahedron"), reg.find("soccer-ball"));
}

TEST(PrimitiveOperators, RefusalsNameTheParameterAndLeaveTheMesh) {
  Registry reg = primitives_registry();
  Mesh m = make_cube();
  const Mesh before = m;
  const OperatorSpec* sc = reg.find("spherical-cube");
  try {
    parse_params(*sc, m, {{"n", "0"}});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("n=0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1..64"), std::string::npos) << e.what();
  }
  // The partial twist's bound depends on another parameter: the construction refuses it.
  const OperatorSpec* torus = reg.find("torus");
  ParamValues v = parse_params(*torus, m, {{"cross-section-vertices", "4"}, {"partial-twists", "4"}});
  EXPECT_THROW(run_operator(*torus, m, v), InvalidInput);
  EXPECT_TRUE(m == before);
  const OperatorSpec* dome = reg.find("geodesic-dome");
  EXPECT_THROW(run_operator(*dome, m, parse_params(*dome, m, {{"h", "0"}, {"k", "0"}})), InvalidInput);
  EXPECT_TRUE(m == before);
}

// The estimate, from the parameters alone, is the primitive's face count.
TEST(PrimitiveOperators, EstimatesAreTheFacesTheyMake) {
  Registry reg = primitives_registry();
  const std::vector<std::pair<std::string, std::map<std::string, std::string>>> cases = {
      {"point-sphere", {}},
      {"tetrahedron", {}},
      {"cube", {}},
      {"octahedron", {}},
      {"dodecahedron", {}},
      {"icosahedron", {}},
      {"soccer-ball", {}},
      {"spherical-cube", {{"n", "3"}}},
      {"geodesic-dome", {{"h", "2"}, {"k", "1"}}},
      {"buckminsterfullerene", {{"h", "1"}, {"k", "3"}}},
      {"torus", {{"segments", "5"}, {"cross-section-vertices", "3"}}},
      {"torus", {{"segments", "7"}, {"triangulate", "true"}}},
  };
  for (const auto& [name, args] : cases) {
    SCOPED_TRACE(name);
    const OperatorSpec* spec = reg.find(name);
    ASSERT_TRUE(spec && spec->estimate_faces);
    const Mesh before = make_cube();  // the estimate does not depend on what is replaced
    const ParamValues v = parse_params(*spec, before, args);
    Mesh m = before;
    run_operator(*spec, m, v);
    EXPECT_EQ(spec->estimate_faces(before, v), double(m.num_faces()));
  }
}

// Called from C++, a construction refuses with the parameter as data, under its own name.
TEST(PrimitiveOperators, ConstructionsRefuseWithTheParameterAsData) {
  try {
    make_buckminsterfullerene({.h = 33, .k = 0});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "buckminsterfullerene: h=33 is invalid: expected an integer in 0..32");
    EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
    EXPECT_EQ(e.param, "h");
  }
  try {
    make_buckminsterfullerene({.h = 0, .k = 0});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "buckminsterfullerene: h=0, k=0 is invalid: h + k must be at least 1");
  }
  try {
    make_torus({.section_vertices = 5, .partial_twists = 5});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "torus: partial-twists=5 is invalid: expected an integer in 0..4");
    EXPECT_EQ(e.op, "torus");
    EXPECT_EQ(e.value, "5");
  }
}

}  // namespace
}  // namespace topmod::testing
