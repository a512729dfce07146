// The remeshing entries' result-size estimates (remesh/scheme_registry.h): made from the
// input's counts before anything runs, with the count formulas of docs/operators.md 4,
// they are the number of faces the run makes, level after level.
#include <gtest/gtest.h>

#include "ops/registry.h"
#include "remesh/scheme_fixtures.h"
#include "remesh_registry.h"

namespace topmod::testing {
namespace {

double estimate(const OperatorSpec& s, const Mesh& m, const std::map<std::string, std::string>& args) {
  return s.estimate_faces(m, parse_params(s, m, args));
}

size_t faces_made(const OperatorSpec& s, const Mesh& m, const std::map<std::string, std::string>& args) {
  Mesh out = m;
  run_operator(s, out, parse_params(s, out, args));
  return out.num_faces();
}

TEST(SchemeRegistry, EveryEstimateIsTheFaceCountOfTheRun) {
  const Registry reg = remesh_registry();
  // Without 2-gons and valence-2 vertices: there doo-sabin's check skips joins (operators.md
  // 4.14 gives its counts for meshes without them) and the corner cuttings refuse 2-gons.
  std::vector<NamedMesh> meshes;
  for (NamedMesh& nm : scheme_fixture())
    if (nm.name != "hexagon-sheet" && nm.name != "cube-with-digon" && nm.name != "one-vertex-torus" &&
        nm.name != "fixture-digon-cube")
      meshes.push_back(std::move(nm));
  Mesh with_sphere = cube_mesh();
  with_sphere.create_vertex({5, 6, 7});
  meshes.push_back({"cube-and-point-sphere", with_sphere});
  for (const OperatorSpec& s : reg.all()) {
    SCOPED_TRACE(s.name);
    ASSERT_TRUE(s.estimate_faces) << "every scheme of the catalogue has count formulas";
    for (const NamedMesh& nm : meshes) {
      SCOPED_TRACE(nm.name);
      EXPECT_EQ(estimate(s, nm.mesh, {}), double(faces_made(s, nm.mesh, {})));
    }
    for (const char* name : {"tetrahedron", "cube-and-point-sphere"}) {
      SCOPED_TRACE(std::string(name) + ", two levels");
      const Mesh& m =
          std::find_if(meshes.begin(), meshes.end(), [&](const NamedMesh& x) { return x.name == name; })->mesh;
      EXPECT_EQ(estimate(s, m, {{"levels", "2"}}), double(faces_made(s, m, {{"levels", "2"}})));
    }
  }
}

TEST(SchemeRegistry, EstimatesFollowTheParametersThatChangeTheCounts) {
  const Registry reg = remesh_registry();
  const Mesh cube = cube_mesh();
  // Vertex truncation at offset 0 returns the mesh unchanged.
  const OperatorSpec& vt = *reg.find("vertex-truncation");
  EXPECT_EQ(estimate(vt, cube, {{"offset", "0"}}), 6.0);
  EXPECT_EQ(faces_made(vt, cube, {{"offset", "0"}}), 6u);
  EXPECT_EQ(estimate(vt, cube, {{"offset", "0.5"}}), 14.0);
  // Catmull-Clark: a quad per corner, then four quads per quad.
  const OperatorSpec& cc = *reg.find("catmull-clark");
  EXPECT_EQ(estimate(cc, cube, {{"levels", "3"}}), 24.0 * 4 * 4);
  // A triangle mesh is its own triangulation, at any level.
  const OperatorSpec& tr = *reg.find("triangulate");
  EXPECT_EQ(estimate(tr, tetrahedron_mesh(), {{"levels", "5"}}), 4.0);
  EXPECT_EQ(estimate(tr, cube, {{"levels", "5"}}), 24.0);
}

}  // namespace
}  // namespace topmod::testing
