#pragma once
// Extra test meshes for the local operators: the octahedron, and the list of meshes every
// count test loops over.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "ops/local_operators.h"
#include "ops/registry.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

// The local operators' registry entries, for tests that go through parse_params and
// run_operator as the CLI does.
inline const Registry& local_registry() {
  static const Registry reg = [] {
    Registry r;
    register_local_operators(r);
    return r;
  }();
  return reg;
}
inline const OperatorSpec& local_op(const std::string& name) {
  const OperatorSpec* s = local_registry().find(name);
  EXPECT_NE(s, nullptr) << name;
  return *s;
}

inline Mesh octahedron_mesh() {
  return make_mesh({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                   {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

inline std::vector<NamedMesh> fixture_meshes() {
  return {{"cube", cube_mesh()},     {"tetrahedron", tetrahedron_mesh()}, {"torus", torus_mesh()},
          {"genus3", genus3_mesh()}, {"heptagon-prism", prism_mesh(7)},   {"octahedron", octahedron_mesh()}};
}

inline std::map<std::string, std::string> kv(const std::string& op_arg) {
  return split_op_argument("x:" + op_arg).second;
}

// Runs a registry operator from its CLI text ("k=v,k=v").
inline OperatorResult run_text(const OperatorSpec& spec, Mesh& m, const std::string& args) {
  return run_operator(spec, m, parse_params(spec, m, kv(args)));
}

// What the operator estimates its result's face count to be, before running, and the
// faces its run (on a copy) makes.
inline std::pair<double, double> estimated_and_made(const OperatorSpec& spec, const Mesh& m, const std::string& args) {
  const ParamValues v = parse_params(spec, m, kv(args));
  EXPECT_TRUE(spec.estimate_faces) << spec.name;
  if (!spec.estimate_faces) return {-1, 0};
  const double estimate = spec.estimate_faces(m, v);
  Mesh out = m;
  run_operator(spec, out, v);
  return {estimate, double(out.num_faces())};
}

// An operator run from its CLI text on a mesh, for estimate_faces to predict.
struct EstimateCase {
  std::string op;
  Mesh mesh;
  std::string args;
};
inline void expect_exact_estimates(const std::vector<EstimateCase>& cases) {
  for (const EstimateCase& c : cases) {
    const auto [estimate, made] = estimated_and_made(local_op(c.op), c.mesh, c.args);
    EXPECT_EQ(estimate, made) << c.op << ":" << c.args;
  }
}

// The refusal contract: InvalidInput (from parsing or running) and the mesh unchanged.
#define EXPECT_REFUSED(spec, mesh, args)                                                      \
  do {                                                                                        \
    const ::topmod::Mesh topmod_before_ = (mesh);                                             \
    EXPECT_THROW(::topmod::testing::run_text((spec), (mesh), (args)), ::topmod::InvalidInput) \
        << (spec).name << ":" << (args);                                                      \
    EXPECT_TRUE((mesh) == topmod_before_) << (spec).name << ":" << (args);                    \
  } while (0)

#define EXPECT_NEAR_VEC(a, b, tol)              \
  do {                                          \
    const ::topmod::Vec3 topmod_a_ = (a);       \
    const ::topmod::Vec3 topmod_b_ = (b);       \
    EXPECT_NEAR(topmod_a_.x, topmod_b_.x, tol); \
    EXPECT_NEAR(topmod_a_.y, topmod_b_.y, tol); \
    EXPECT_NEAR(topmod_a_.z, topmod_b_.z, tol); \
  } while (0)

inline std::map<uint32_t, size_t> degrees(const Mesh& m) { return compute_stats(m).face_degrees; }
inline std::map<uint32_t, size_t> valences(const Mesh& m) { return compute_stats(m).valences; }

}  // namespace topmod::testing
