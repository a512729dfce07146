// Extrusions (operators.md section 2): exact counts on every fixture mesh, validate()
// after every application, genus, the positions the specification puts the new
// vertices at, and refusals that leave the mesh unchanged.
#include "ops/extrude.h"

#include <gtest/gtest.h>

#include <unordered_set>

#include "dlfl/geometry.h"
#include "ops/local_meshes.h"
#include "ops/local_operators.h"

namespace topmod::testing {
namespace {

const OperatorSpec& op(const std::string& name) { return local_op(name); }

Counts plus(const Counts& c, long dv, long de, long df, long dg = 0) {
  return {c.V + dv, c.E + de, c.F + df, c.components, c.genus + dg};
}

// Every extrusion on one face of every fixture mesh: V/E/F changes as functions of the
// face degree n, genus kept.
struct CountCase {
  std::string args;  // extra CLI arguments
  std::function<Counts(const Counts&, long n)> expect;
};

void expect_counts_on_fixtures(const std::string& name, const CountCase& cc) {
  for (auto& [mesh_name, m0] : fixture_meshes()) {
    for (uint32_t rank : {0u, 1u}) {
      SCOPED_TRACE(name + " " + cc.args + " on " + mesh_name + " face " + std::to_string(rank));
      Mesh m = m0;
      const long n = m.degree(face_by_rank(m, rank));
      run_text(op(name), m, "faces=" + std::to_string(rank) + (cc.args.empty() ? "" : "," + cc.args));
      ASSERT_VALID(m);
      EXPECT_EQ(counts(m), cc.expect(counts(m0), n));
    }
  }
}

TEST(Extrusions, CountsOnEveryFixtureMesh) {
  expect_counts_on_fixtures("extrude-cubical", {"", [](const Counts& c, long n) { return plus(c, n, 2 * n, n); }});
  expect_counts_on_fixtures("extrude-cubical",
                            {"segments=3", [](const Counts& c, long n) { return plus(c, 3 * n, 6 * n, 3 * n); }});
  expect_counts_on_fixtures("extrude-cubical", {"triangulate-new-faces=true",
                                                [](const Counts& c, long n) { return plus(c, n, 3 * n, 2 * n); }});
  expect_counts_on_fixtures("extrude-doo-sabin",
                            {"segments=2", [](const Counts& c, long n) { return plus(c, 2 * n, 4 * n, 2 * n); }});
  expect_counts_on_fixtures("extrude-octahedral",
                            {"", [](const Counts& c, long n) { return plus(c, n, 3 * n, 2 * n); }});
  expect_counts_on_fixtures("extrude-octahedral",
                            {"mesh-flat-edges=true", [](const Counts& c, long n) { return plus(c, n, 2 * n, n); }});
  expect_counts_on_fixtures("stellate-face", {"", [](const Counts& c, long n) { return plus(c, 1, n, n - 1); }});
  expect_counts_on_fixtures("double-stellate-face",
                            {"", [](const Counts& c, long n) { return plus(c, 1 + n, 4 * n, 3 * n - 1); }});
  expect_counts_on_fixtures("extrude-dodecahedral",
                            {"", [](const Counts& c, long n) { return plus(c, 3 * n, 5 * n, 2 * n); }});
  expect_counts_on_fixtures("extrude-dodecahedral",
                            {"segments=2", [](const Counts& c, long n) { return plus(c, 6 * n, 10 * n, 4 * n); }});
  // hexagonalize: the cap edges between the two steps go (E-n, F-n).
  expect_counts_on_fixtures("extrude-dodecahedral", {"segments=2,hexagonalize=true", [](const Counts& c, long n) {
                                                       return plus(c, 6 * n, 9 * n, 3 * n);
                                                     }});
  expect_counts_on_fixtures("extrude-icosahedral",
                            {"", [](const Counts& c, long n) { return plus(c, 3 * n, 9 * n, 6 * n); }});
  expect_counts_on_fixtures("extrude-dome",
                            {"", [](const Counts& c, long n) { return plus(c, 5 * n + 1, 11 * n, 6 * n - 1); }});
}

TEST(Extrusions, CubeExamplesOfTheSpecification) {
  const std::vector<std::pair<std::string, Counts>> cases = {
      {"extrude-cubical:faces=0", {12, 20, 10, 1, 0}},      {"extrude-doo-sabin:faces=0", {12, 20, 10, 1, 0}},
      {"extrude-octahedral:faces=0", {12, 24, 14, 1, 0}},   {"stellate-face:faces=0", {9, 16, 9, 1, 0}},
      {"double-stellate-face:faces=0", {13, 28, 17, 1, 0}}, {"extrude-dodecahedral:faces=0", {20, 32, 14, 1, 0}},
      {"extrude-icosahedral:faces=0", {20, 48, 30, 1, 0}},  {"extrude-dome:faces=0", {29, 56, 29, 1, 0}},
      {"extrude-cubical:faces=all", {32, 60, 30, 1, 0}},
  };
  for (const auto& [arg, expect] : cases) {
    SCOPED_TRACE(arg);
    Mesh m = cube_mesh();
    auto [name, raw] = split_op_argument(arg);
    run_operator(op(name), m, parse_params(op(name), m, raw));
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), expect);
  }
}

TEST(Extrusions, DodecahedralFaceKinds) {
  Mesh m = cube_mesh();
  auto r = extrude_dodecahedral(m, {face_by_rank(m, 0)});
  ASSERT_VALID(m);
  // 8 pentagons and the cap quad replace the top face.
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{4, 6}, {5, 8}}));
  EXPECT_EQ(m.degree(r[0].top_face), 4u);
  EXPECT_EQ(r[0].side_faces.size(), 8u);
  for (FaceId f : r[0].side_faces) EXPECT_EQ(m.degree(f), 5u);
}

TEST(Extrusions, IcosahedralFaceKinds) {
  Mesh m = cube_mesh();
  auto r = extrude_icosahedral(m, {face_by_rank(m, 0)});
  ASSERT_VALID(m);
  // 4 base-edge triangles + 20 stellation triangles, the cap quad.
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 24}, {4, 6}}));
  EXPECT_EQ(m.degree(r[0].top_face), 4u);
}

// ---- geometry ------------------------------------------------------------------------------------

TEST(ExtrudeCubical, MovesTheCapAlongTheNormal) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);  // y = 1, normal +y
  const std::vector<Vec3> p = face_positions(m, top);
  auto r = extrude_cubical(m, {top}, {.length = 1.5, .segments = 2});
  ASSERT_VALID(m);
  const std::vector<Vec3> q = face_positions(m, r[0].top_face);
  ASSERT_EQ(q.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR_VEC(q[i], p[i] + Vec3(0, 3.0, 0), 1e-12);
  EXPECT_NEAR_VEC(face_normal(m, r[0].top_face), Vec3(0, 1, 0), 1e-12);
  // The first ring's vertices have valence 4, the cap's 3; the side faces are outward quads.
  ASSERT_EQ(r[0].vertices.size(), 8u);
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(m.valence(r[0].vertices[i]), i < 4 ? 4u : 3u);
  for (FaceId f : r[0].side_faces) {
    EXPECT_EQ(m.degree(f), 4u);
    const Vec3 n = face_normal(m, f), c = centroid(m, f);
    EXPECT_NEAR(dot(n, Vec3(c.x, 0, c.z)), 1.0, 1e-12);  // points away from the y axis
  }
  EXPECT_GT(signed_volume(m), signed_volume(cube_mesh()));
}

TEST(ExtrudeCubical, ScalesAndRotatesAboutTheCentroid) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  const std::vector<Vec3> p = face_positions(m, top);
  const Vec3 c{0, 1, 0};
  auto r = extrude_cubical(m, {top}, {.length = 2.0, .rotation_degrees = 30, .scale = 0.5});
  ASSERT_VALID(m);
  const std::vector<Vec3> q = face_positions(m, r[0].top_face);
  const double a = 30 * M_PI / 180;
  for (size_t i = 0; i < 4; ++i) {
    // Right-handed about +y: (x, z) -> (x cos a + z sin a, -x sin a + z cos a).
    const Vec3 d = (p[i] - c) * 0.5;
    const Vec3 rd{d.x * std::cos(a) + d.z * std::sin(a), 0, -d.x * std::sin(a) + d.z * std::cos(a)};
    EXPECT_NEAR_VEC(q[i], c + rd + Vec3(0, 2, 0), 1e-12);
  }
}

TEST(ExtrudeDooSabin, AppliesTheMaskAndTheTwist) {
  // On a square the mask gives r_i = c + (p_i - c) / 2: weights 9/16, 3/16, 3/16, 1/16.
  for (double twist : {0.0, 1.0, 0.5}) {
    SCOPED_TRACE(twist);
    Mesh m = cube_mesh();
    FaceId top = face_by_rank(m, 0);
    const std::vector<Vec3> p = face_positions(m, top);
    const Vec3 c{0, 1, 0};
    auto r = extrude_doo_sabin(m, {top}, {.length = 1.0, .twist = twist});
    ASSERT_VALID(m);
    const std::vector<Vec3> q = face_positions(m, r[0].top_face);
    for (size_t i = 0; i < 4; ++i) {
      const Vec3 twisted = p[i] * (1 - twist) + p[(i + 1) % 4] * twist;
      EXPECT_NEAR_VEC(q[i], c + (twisted - c) * 0.5 + Vec3(0, 1, 0), 1e-12);
    }
  }
}

TEST(ExtrudeOctahedral, PointsOverTheEdgeMidpoints) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  const std::vector<Vec3> p = face_positions(m, top);
  auto r = extrude_octahedral(m, {top}, {.length = 0.5});
  ASSERT_VALID(m);
  const std::vector<Vec3> q = face_positions(m, r[0].top_face);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR_VEC(q[i], (p[i] + p[(i + 1) % 4]) * 0.5 + Vec3(0, 0.5, 0), 1e-12);
  for (FaceId f : r[0].side_faces) EXPECT_EQ(m.degree(f), 3u);
  // Each new vertex: 2 cap edges + 2 band edges to the edge's ends + ... valence 4.
  for (VertexId v : r[0].vertices) EXPECT_EQ(m.valence(v), 4u);
}

TEST(ExtrudeOctahedral, MeshFlatEdgesGivesNeighboursAVertex) {
  Mesh m = cube_mesh();
  extrude_octahedral(m, {face_by_rank(m, 0)}, {.mesh_flat_edges = true});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{12, 20, 10, 1, 0}));
  // The 4 side faces of the cube become pentagons; 4 vertex triangles; bottom and cap quads.
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 4}, {4, 2}, {5, 4}}));
}

TEST(StellateFace, ApexAboveTheCentroid) {
  Mesh m = prism_mesh(7);
  FaceId top = face_by_rank(m, 1);
  const Vec3 c = centroid(m, top);
  auto r = stellate_faces(m, {top}, {-0.75});
  ASSERT_VALID(m);
  ASSERT_EQ(r[0].vertices.size(), 1u);
  EXPECT_NEAR_VEC(m.position(r[0].vertices[0]), c + Vec3(0, 0, -0.75), 1e-12);
  EXPECT_EQ(m.valence(r[0].vertices[0]), 7u);
  EXPECT_EQ(r[0].side_faces.size(), 7u);
}

TEST(DoubleStellateFace, LiftsOnlyTheFirstApex) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  const std::vector<Vec3> p = face_positions(m, top);
  auto r = double_stellate_faces(m, {top}, {1.0});
  ASSERT_VALID(m);
  ASSERT_EQ(r[0].vertices.size(), 5u);
  EXPECT_NEAR_VEC(m.position(r[0].vertices[0]), Vec3(0, 2, 0), 1e-12);
  // Second-level apices at the centroids of the flat triangles (c, p_i, p_i+1).
  std::vector<Vec3> expected;
  for (size_t i = 0; i < 4; ++i) expected.push_back((Vec3(0, 1, 0) + p[i] + p[(i + 1) % 4]) / 3.0);
  for (size_t k = 1; k < 5; ++k) {
    double best = 1e9;
    for (const Vec3& e : expected) best = std::min(best, distance(e, m.position(r[0].vertices[k])));
    EXPECT_LT(best, 1e-12);
  }
  EXPECT_EQ(degrees(m), (std::map<uint32_t, size_t>{{3, 12}, {4, 5}}));
}

// All edges among the new faces have length L and each new face is planar.
void expect_regular_new_faces(const Mesh& m, const ExtrudeResult& r, uint32_t degree, double L) {
  std::vector<FaceId> fs = r.side_faces;
  fs.push_back(r.top_face);
  for (FaceId f : fs) {
    ASSERT_TRUE(m.is_alive(f));
    EXPECT_EQ(m.degree(f), degree);
    const std::vector<Vec3> p = face_positions(m, f);
    const Vec3 c = centroid(m, f), n = face_normal(m, f);
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_NEAR(distance(p[i], p[(i + 1) % p.size()]), L, 1e-9);
      EXPECT_NEAR(dot(p[i] - c, n), 0.0, 1e-9);
    }
  }
}

TEST(ExtrudeDodecahedral, APentagonGrowsIntoARegularDodecahedron) {
  // Dihedral angle of the dodecahedron: acos(-1/sqrt 5); the side faces tilt by
  // theta = asin(1/sqrt 5) from the base's outward in-plane normal.
  Mesh m = prism_mesh(5, 1.0, 1.0);
  FaceId top = face_by_rank(m, 1);
  const double L = 2 * std::sin(M_PI / 5);
  const Counts c0 = counts(m);
  const double theta = std::asin(1 / std::sqrt(5.0)) * 180 / M_PI;
  auto r = extrude_dodecahedral(m, {top}, {.angle_degrees = theta, .length1 = 1, .length2 = 1, .length3 = 1});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), plus(c0, 15, 25, 10));
  ASSERT_EQ(r[0].side_faces.size(), 10u);
  expect_regular_new_faces(m, r[0], 5, L);
  // The cap is the opposite face: parallel, at twice the inradius above the base.
  const double inradius = L / 2 * std::sqrt(5.0 / 2 + 11 / (2 * std::sqrt(5.0)));
  EXPECT_NEAR_VEC(face_normal(m, r[0].top_face), Vec3(0, 0, 1), 1e-9);
  EXPECT_NEAR(centroid(m, r[0].top_face).z, 1.0 + 2 * inradius, 1e-9);
  // Every new vertex has valence 3, as on a dodecahedron.
  for (VertexId v : r[0].vertices) EXPECT_EQ(m.valence(v), 3u);
}

TEST(ExtrudeIcosahedral, ATriangleGrowsIntoARegularIcosahedron) {
  Mesh m = prism_mesh(3, 1.0, 1.0);
  FaceId top = face_by_rank(m, 1);
  const double L = std::sqrt(3.0);
  const Counts c0 = counts(m);
  const double theta = std::asin(std::sqrt(5.0) / 3) * 180 / M_PI;
  auto r = extrude_icosahedral(m, {top}, {.angle_degrees = theta, .length1 = 1, .length2 = 1, .length3 = 1});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), plus(c0, 9, 27, 18));
  ASSERT_EQ(r[0].side_faces.size(), 18u);
  expect_regular_new_faces(m, r[0], 3, L);
  const double inradius = std::sqrt(3.0) / 12 * (3 + std::sqrt(5.0)) * L;
  EXPECT_NEAR_VEC(face_normal(m, r[0].top_face), Vec3(0, 0, 1), 1e-9);
  EXPECT_NEAR(centroid(m, r[0].top_face).z, 1.0 + 2 * inradius, 1e-9);
  for (VertexId v : r[0].vertices) EXPECT_EQ(m.valence(v), 5u);
}

TEST(ExtrudeDome, RisesByTheSumOfItsSteps) {
  Mesh m = cube_mesh();
  auto r = extrude_dome(m, {face_by_rank(m, 0)}, {.height = 2.0});
  ASSERT_VALID(m);
  // The apex: 0.3 + 0.18 + 0.10 + 0.05 + 0.025 + 0.01 of h above the face (y = 1).
  const VertexId apex = r[0].vertices.back();
  EXPECT_NEAR_VEC(m.position(apex), Vec3(0, 1 + 2.0 * 0.665, 0), 1e-9);
  EXPECT_EQ(m.valence(apex), 4u);
}

// ---- Scherk-Collins ----------------------------------------------------------------------------------

TEST(ExtrudeCubical, ScherkCollinsAddsAHoleThroughTheTube) {
  Mesh m = cube_mesh();
  auto r = run_text(op("extrude-cubical"), m, "faces=0,scherk-collins=true");
  ASSERT_VALID(m);
  // Extrusion 12/20/10, then one 2-segment handle between opposite side quads:
  // V+4, E+12, F+6, genus 1.
  EXPECT_EQ(counts(m), (Counts{16, 32, 16, 1, 1}));
  EXPECT_EQ(r.message, "1 Scherk-Collins hole(s) added");
}

TEST(ExtrudeCubical, ScherkCollinsPinchesTheHole) {
  // The hole's middle ring lies halfway between the two side quads, scaled by pinch.
  Mesh m = cube_mesh();
  CubicalExtrudeParams p;
  p.scherk_collins = true;
  p.sc.pinch = 0.5;
  auto r = extrude_cubical(m, {face_by_rank(m, 0)}, p);
  ASSERT_VALID(m);
  ASSERT_EQ(r[0].handles, 1);
  // The ring's four vertices: after the 4 extrusion vertices.
  ASSERT_EQ(r[0].vertices.size(), 8u);
  Vec3 c;
  for (size_t i = 4; i < 8; ++i) c += m.position(r[0].vertices[i]) / 4.0;
  EXPECT_NEAR_VEC(c, Vec3(0, 2, 0), 1e-12);  // the middle of the extruded box
  // Side quads are 2 x 2: the ring is a square with half-diagonal 0.5 * sqrt 2.
  for (size_t i = 4; i < 8; ++i) EXPECT_NEAR(distance(m.position(r[0].vertices[i]), c), 0.5 * std::sqrt(2.0), 1e-12);
}

TEST(ExtrudeCubical, ScherkCollinsOnAHexagonAddsTwoHolesPerSegment) {
  Mesh m = prism_mesh(6);
  const Counts c0 = counts(m);
  auto r = extrude_cubical(m, {face_by_rank(m, 1)}, {.length = 1.0, .segments = 2, .scherk_collins = true});
  ASSERT_VALID(m);
  EXPECT_EQ(r[0].handles, 4);
  EXPECT_EQ(counts(m), plus(c0, 2 * 6 + 4 * 4, 2 * 12 + 4 * 12, 2 * 6 + 4 * 6, 4));
}

// ---- several faces, refusals -----------------------------------------------------------------------------

TEST(Extrusions, SelectionOrderAndIndependentFaces) {
  Mesh m = genus3_mesh();
  const Counts c0 = counts(m);
  // Three faces, each extruded on its own.
  run_text(op("extrude-cubical"), m, "faces=0;5;9,length=0.5");
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), plus(c0, 12, 24, 12));
  Mesh all = torus_mesh();
  run_text(op("extrude-octahedral"), all, "faces=all,length=0.1");
  ASSERT_VALID(all);
  EXPECT_EQ(counts(all), plus(counts(torus_mesh()), 64, 192, 128));
}

TEST(Extrusions, RefusalsLeaveTheMeshUnchanged) {
  Mesh m = cube_mesh();
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=6");
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=0,length=101");
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=0,segments=0");
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=0,segments=1.5");
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=0,rotation=-1");
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=0,scherk-collins=true,triangulate-new-faces=true");
  EXPECT_REFUSED(op("extrude-cubical"), m, "faces=0,pinch-center=0");
  EXPECT_REFUSED(op("extrude-cubical"), m, "edges=0");
  EXPECT_REFUSED(op("extrude-doo-sabin"), m, "faces=0,twist=6");
  EXPECT_REFUSED(op("extrude-octahedral"), m, "faces=0;0");
  EXPECT_REFUSED(op("stellate-face"), m, "faces=0,length=x");
  EXPECT_REFUSED(op("extrude-dodecahedral"), m, "faces=0,angle=181");
  EXPECT_REFUSED(op("extrude-icosahedral"), m, "faces=0,length3=-1");
  EXPECT_REFUSED(op("extrude-dome"), m, "faces=0,height=-11");
  // Scherk-Collins needs an even ring: a heptagon cannot have it.
  Mesh h = prism_mesh(7);
  EXPECT_REFUSED(op("extrude-cubical"), h, "faces=1,scherk-collins=true");
  // A degenerate face (all corners on a line) has no normal to extrude along.
  Mesh d = make_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}, {2, 1, 3}, {1, 0, 3}});
  EXPECT_FALSE(can_extrude(d, face_by_rank(d, 0)));
  EXPECT_REFUSED(op("extrude-cubical"), d, "faces=0");
  EXPECT_REFUSED(op("extrude-dodecahedral"), d, "faces=1;0");
  // The C++ functions check before mutating, too.
  const Mesh before = m;
  EXPECT_THROW(extrude_cubical(m, {face_by_rank(m, 0), FaceId(77)}), InvalidInput);
  EXPECT_THROW(extrude_icosahedral(m, {face_by_rank(m, 0)}, {.segments = 51}), InvalidInput);
  EXPECT_TRUE(m == before);
}

TEST(Registry, ExtrusionsAreRegisteredOnce) {
  for (const char* name : {"extrude-cubical", "extrude-doo-sabin", "extrude-octahedral", "stellate-face",
                           "double-stellate-face", "extrude-dodecahedral", "extrude-icosahedral", "extrude-dome"}) {
    const OperatorSpec* s = local_registry().find(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->category, "Extrusion");
  }
}

}  // namespace
}  // namespace topmod::testing
