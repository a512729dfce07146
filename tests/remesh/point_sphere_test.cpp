// The catalogue's rule for point-spheres (remesh/scheme_registry.h): every registered
// remeshing scheme leaves an isolated vertex as it is and remeshes the rest. Checked for
// each registry entry by comparing its result on a cube plus a point-sphere with its
// result on the cube alone: the surface part is the same mesh, element for element, and
// the point-sphere follows it unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "dlfl/stats.h"
#include "io/mesh_io.h"
#include "ops/registry.h"
#include "remesh/conversion.h"
#include "remesh/dense_mesh.h"
#include "remesh/dual.h"
#include "remesh/face_copy.h"
#include "remesh/misc_schemes.h"
#include "remesh/preservation.h"
#include "remesh/remesh_operators.h"
#include "remesh/subdivision.h"
#include "remesh/triangulation.h"
#include "remesh/truncation.h"
#include "remesh_registry.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// The cube's vertices and faces in the order of cube_mesh(), with a point-sphere at
// (5, 6, 7) stored before them (vertex 0, face 0) or after them.
Mesh cube_and_point_sphere(bool sphere_first) {
  const Mesh cube = cube_mesh();
  CornerMeshInput in;
  const uint32_t shift = sphere_first ? 1 : 0;
  if (sphere_first) {
    in.positions.push_back({5, 6, 7});
    in.corner_vertex.push_back(0);
    in.corner_mate.push_back(Mesh::kNone);
    in.face_offsets.push_back(1);
  }
  for (VertexId v : cube.vertices()) in.positions.push_back(cube.position(v));
  std::vector<uint32_t> index(cube.corner_capacity());
  uint32_t n = shift;
  for (FaceId f : cube.faces())
    for (CornerId c : cube.face_corners(f)) index[c.idx] = n++;
  for (FaceId f : cube.faces()) {
    for (CornerId c : cube.face_corners(f)) {
      in.corner_vertex.push_back(cube.vertex(c).idx + shift);
      in.corner_mate.push_back(index[cube.mate(c).idx]);
    }
    in.face_offsets.push_back(uint32_t(in.corner_vertex.size()));
  }
  if (!sphere_first) {
    in.positions.push_back({5, 6, 7});
    in.corner_vertex.push_back(uint32_t(in.positions.size() - 1));
    in.corner_mate.push_back(Mesh::kNone);
    in.face_offsets.push_back(uint32_t(in.corner_vertex.size()));
  }
  return build_corner_mesh(std::move(in));
}

// `with` = `alone` plus one point-sphere at p after it: the same positions and face
// cycles (vertex numbers) in the same order, then the point-sphere as the last vertex
// and face; counts and histograms follow.
void expect_surface_plus_point_sphere(const Mesh& alone, const Mesh& with, const Vec3& p) {
  ASSERT_VALID(with);
  ASSERT_EQ(with.num_vertices(), alone.num_vertices() + 1);
  ASSERT_EQ(with.num_faces(), alone.num_faces() + 1);
  EXPECT_EQ(with.num_edges(), alone.num_edges());
  const MeshStats a = compute_stats(alone), b = compute_stats(with);
  EXPECT_EQ(b.point_spheres, a.point_spheres + 1);
  EXPECT_EQ(b.components, a.components + 1);
  EXPECT_EQ(b.genus, a.genus);
  EXPECT_EQ(b.face_degrees, a.face_degrees);
  EXPECT_EQ(b.valences, a.valences);
  std::vector<VertexId> va, vb;
  for (VertexId v : alone.vertices()) va.push_back(v);
  for (VertexId v : with.vertices()) vb.push_back(v);
  for (size_t i = 0; i < va.size(); ++i) ASSERT_EQ(with.position(vb[i]), alone.position(va[i])) << "vertex " << i;
  EXPECT_TRUE(with.is_point_sphere(vb.back()));
  EXPECT_EQ(with.position(vb.back()), p);
  std::vector<FaceId> fa, fb;
  for (FaceId f : alone.faces()) fa.push_back(f);
  for (FaceId f : with.faces()) fb.push_back(f);
  // Each vertex's rank among its mesh's vertices, by slot (a search per corner would make
  // this check quadratic).
  auto ranks = [](const Mesh& m, const std::vector<VertexId>& vs) {
    std::vector<uint32_t> r(m.vertex_capacity(), ~0u);
    for (size_t i = 0; i < vs.size(); ++i) r[vs[i].idx] = uint32_t(i);
    return r;
  };
  const std::vector<uint32_t> ra = ranks(alone, va), rb = ranks(with, vb);
  for (size_t i = 0; i < fa.size(); ++i) {
    std::vector<uint32_t> ca, cb;
    for (CornerId c : alone.face_corners(fa[i])) ca.push_back(ra[alone.vertex(c).idx]);
    for (CornerId c : with.face_corners(fb[i])) cb.push_back(rb[with.vertex(c).idx]);
    ASSERT_EQ(cb, ca) << "face " << i;
  }
  EXPECT_TRUE(with.is_point_sphere(fb.back()));
}

TEST(PointSpheres, EveryRegisteredSchemeRemeshesTheRestAndKeepsThem) {
  const Registry reg = remesh_registry();
  size_t schemes = 0;
  for (const OperatorSpec& s : reg.all()) {
    ASSERT_EQ(s.category, "Remeshing");
    for (bool first : {false, true}) {
      for (const char* levels : {"1", "2"}) {
        SCOPED_TRACE(s.name + std::string(first ? ", point-sphere first" : ", point-sphere last") + ", levels " +
                     levels);
        Mesh alone = cube_mesh();
        run_operator(s, alone, parse_params(s, alone, {{"levels", levels}}));
        Mesh with = cube_and_point_sphere(first);
        ASSERT_VALID(with);
        ASSERT_NO_THROW(run_operator(s, with, parse_params(s, with, {{"levels", levels}})));
        expect_surface_plus_point_sphere(alone, with, {5, 6, 7});
      }
    }
    ++schemes;
  }
  EXPECT_EQ(schemes, 35u);
}

TEST(PointSpheres, KeepTheirTextureCoordinateAndMaterial) {
  const Registry reg = remesh_registry();
  for (const OperatorSpec& s : reg.all()) {
    SCOPED_TRACE(s.name);
    Mesh m = cube_mesh();
    m.enable_texcoords();
    const CreateVertexResult ps = m.create_vertex({5, 6, 7});
    m.set_texcoord(ps.corner, {0.25, 0.75});
    m.set_material(ps.face, m.add_material("red"));
    run_operator(s, m, parse_params(s, m, {}));
    ASSERT_VALID(m);
    EXPECT_EQ(compute_stats(m).point_spheres, 1u);
    int found = 0;
    for (VertexId v : m.vertices()) {
      if (!m.is_point_sphere(v)) continue;
      ++found;
      const CornerId c = m.corner(v);
      EXPECT_EQ(m.position(v), Vec3(5, 6, 7));
      EXPECT_EQ(m.texcoord(c), Vec2(0.25, 0.75));
      EXPECT_EQ(m.material_names()[m.material(m.face(c))], "red");
    }
    EXPECT_EQ(found, 1);
  }
}

// A mesh of point-spheres only has nothing to remesh: every scheme returns it as it was.
TEST(PointSpheres, OnlyPointSpheresAreReturnedUnchanged) {
  const Registry reg = remesh_registry();
  for (const OperatorSpec& s : reg.all()) {
    SCOPED_TRACE(s.name);
    Mesh m;
    m.create_vertex({1, 2, 3});
    m.create_vertex({4, 5, 6});
    const Mesh before = m;
    ASSERT_NO_THROW(run_operator(s, m, parse_params(s, m, {})));
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), counts(before));
    std::vector<Vec3> got;
    for (VertexId v : m.vertices()) got.push_back(m.position(v));
    EXPECT_EQ(got, (std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}}));
  }
}

// The scheme functions themselves (outside the registry) follow the same rule.
TEST(PointSpheres, SchemeFunctionsPassThemThrough) {
  using Fn = std::function<Mesh(const Mesh&)>;
  const std::vector<std::pair<std::string, Fn>> fns = {
      {"dual", [](const Mesh& m) { return dual(m); }},
      {"dual fast", [](const Mesh& m) { return dual(m, {.fast = true}); }},
      {"root3", root3},
      {"catmull-clark", catmull_clark},
      {"linear-vertex-insertion", linear_vertex_insertion},
      {"loop", loop},
      {"sqrt3", sqrt3},
      {"dual-vertex-truncation", dual_vertex_truncation},
      {"triangulate", triangulate},
      {"stellate", stellate},
      {"honeycomb", honeycomb},
      {"vertex-truncation", [](const Mesh& m) { return vertex_truncation(m); }},
      {"simplest", simplest},
      {"doo-sabin", [](const Mesh& m) { return doo_sabin(m); }},
      {"doo-sabin no check", [](const Mesh& m) { return doo_sabin(m, {.check = false}); }},
      {"corner-cutting", [](const Mesh& m) { return corner_cutting(m); }},
      {"modified-corner-cutting", [](const Mesh& m) { return modified_corner_cutting(m); }},
      {"doo-sabin-bc", doo_sabin_bc},
      {"doo-sabin-bc-new", [](const Mesh& m) { return doo_sabin_bc_new(m); }},
      {"dome", [](const Mesh& m) { return dome(m); }},
      {"double-stellate", [](const Mesh& m) { return double_stellate(m); }},
      {"1264", [](const Mesh& m) { return twelve_six_four(m); }},
      {"dual-1264", [](const Mesh& m) { return dual_twelve_six_four(m); }},
      {"stellate-edge-removal", stellate_edge_removal},
      {"pentagonalization", [](const Mesh& m) { return pentagonalization(m); }},
      {"cubic-pentagonalization", [](const Mesh& m) { return cubic_pentagonalization(m); }},
      {"dual-pentagonalization", [](const Mesh& m) { return dual_pentagonalization(m); }},
      {"loop-style", [](const Mesh& m) { return loop_style(m); }},
      {"dual-loop-style", [](const Mesh& m) { return dual_loop_style(m); }},
      {"dual-loop", dual_loop},
      {"dual-hexagon-preserving", [](const Mesh& m) { return dual_hexagon_preserving(m); }},
      {"checkerboard", [](const Mesh& m) { return checkerboard(m); }},
      {"dual-checkerboard", [](const Mesh& m) { return dual_checkerboard(m); }},
      {"pentagon-preserving", [](const Mesh& m) { return pentagon_preserving(m); }},
      {"dual-pentagon-preserving", [](const Mesh& m) { return dual_pentagon_preserving(m); }},
      {"double-stellate-misc", [](const Mesh& m) { return double_stellate_misc(m); }},
      {"fractal", [](const Mesh& m) { return fractal(m); }},
  };
  for (const auto& [name, fn] : fns)
    for (bool first : {false, true}) {
      SCOPED_TRACE(name + (first ? ", point-sphere first" : ", point-sphere last"));
      const Mesh in = cube_and_point_sphere(first);
      Mesh out;
      ASSERT_NO_THROW(out = fn(in));
      expect_surface_plus_point_sphere(fn(cube_mesh()), out, {5, 6, 7});
      // Set aside by the scheme itself or around it, the point-sphere comes back the same
      // (the registry entry leaves the rule to the function: scheme_registry.h). Compared
      // as written, with a texture coordinate and a material only the point-sphere uses.
      Mesh textured = in;
      textured.enable_texcoords();
      const VertexId ps = first ? VertexId(0) : VertexId(8);
      ASSERT_TRUE(textured.is_point_sphere(ps));
      textured.set_texcoord(textured.corner(ps), {0.25, 0.75});
      textured.set_material(textured.face(textured.corner(ps)), textured.add_material("red"));
      EXPECT_EQ(write_dlfl_text(fn(textured)), write_dlfl_text(around_point_spheres(textured, fn)));
    }
}

}  // namespace
}  // namespace topmod::testing
