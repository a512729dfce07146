#pragma once
// Extra test meshes for the local operators: an n-gon prism, a genus-3 plate, the
// octahedron, and the list of meshes every count test loops over.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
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

// A prism over a regular n-gon of circumradius r: caps n-gons (bottom z=0 face 0, top
// z=h face 1, both outward), n side quads. V=2n, E=3n, F=n+2.
inline Mesh prism_mesh(int n, double r = 1.0, double h = 1.0) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.push_back({r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), 0});
  for (int i = 0; i < n; ++i) p.push_back({r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), h});
  std::vector<std::vector<uint32_t>> f;
  std::vector<uint32_t> bottom, top;
  for (int i = n - 1; i >= 0; --i) bottom.push_back(uint32_t(i));
  for (int i = 0; i < n; ++i) top.push_back(uint32_t(n + i));
  f.push_back(bottom);
  f.push_back(top);
  for (int i = 0; i < n; ++i) {
    const uint32_t a = uint32_t(i), b = uint32_t((i + 1) % n);
    f.push_back({a, b, b + uint32_t(n), a + uint32_t(n)});
  }
  return make_mesh(p, f);
}

// The surface of a union of unit cubes (cells of an integer grid), faces outward.
inline Mesh voxel_mesh(const std::set<std::tuple<int, int, int>>& cells) {
  std::map<std::tuple<int, int, int>, uint32_t> index;
  std::vector<Vec3> pos;
  auto vid = [&](int x, int y, int z) {
    auto k = std::make_tuple(x, y, z);
    auto it = index.find(k);
    if (it != index.end()) return it->second;
    pos.push_back({double(x), double(y), double(z)});
    return index[k] = uint32_t(pos.size() - 1);
  };
  std::vector<std::vector<uint32_t>> faces;
  for (auto [x, y, z] : cells) {
    const int c[3] = {x, y, z};
    for (int d = 0; d < 3; ++d)
      for (int s : {-1, 1}) {
        int nb[3] = {c[0], c[1], c[2]};
        nb[d] += s;
        if (cells.count({nb[0], nb[1], nb[2]})) continue;
        const int u = (d + 1) % 3, w = (d + 2) % 3;
        int base[3] = {c[0], c[1], c[2]};
        base[d] += s > 0 ? 1 : 0;
        std::vector<uint32_t> q;
        for (auto [du, dw] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
          int p[3] = {base[0], base[1], base[2]};
          p[u] += du;
          p[w] += dw;
          q.push_back(vid(p[0], p[1], p[2]));
        }
        if (s < 0) std::reverse(q.begin(), q.end());
        faces.push_back(q);
      }
  }
  return make_mesh(pos, faces);
}

// A 7 x 3 plate of cubes with three square holes: genus 3.
inline Mesh plate3_mesh() {
  std::set<std::tuple<int, int, int>> cells;
  for (int x = 0; x < 7; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(y == 1 && (x == 1 || x == 3 || x == 5))) cells.insert({x, y, 0});
  return voxel_mesh(cells);
}

inline Mesh octahedron_mesh() {
  return make_mesh({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                   {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

struct NamedMesh {
  std::string name;
  Mesh mesh;
};
inline std::vector<NamedMesh> fixture_meshes() {
  return {{"cube", cube_mesh()},     {"tetrahedron", tetrahedron_mesh()}, {"torus", torus_mesh()},
          {"genus3", plate3_mesh()}, {"heptagon-prism", prism_mesh(7)},   {"octahedron", octahedron_mesh()}};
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
