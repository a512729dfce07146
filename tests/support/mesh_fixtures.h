#pragma once
// Shared test helpers: small meshes built straight from index lists (so the core's
// tests need nothing above the core), exact checks, and canonical face cycles.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/mesh.h"
#include "dlfl/stats.h"
#include "dlfl/validate.h"

namespace topmod::testing {

#define EXPECT_VALID(mesh)                                     \
  do {                                                         \
    auto topmod_report_ = ::topmod::validate(mesh);            \
    EXPECT_TRUE(topmod_report_.ok()) << topmod_report_.text(); \
  } while (0)
#define ASSERT_VALID(mesh)                                     \
  do {                                                         \
    auto topmod_report_ = ::topmod::validate(mesh);            \
    ASSERT_TRUE(topmod_report_.ok()) << topmod_report_.text(); \
  } while (0)

Mesh make_mesh(const std::vector<Vec3>& positions, const std::vector<std::vector<uint32_t>>& faces);

// The original's sample cube: corners at +-1, faces in the order of its cube.obj.
Mesh cube_mesh();
Mesh tetrahedron_mesh();
// A torus of n x m quads (genus 1).
Mesh torus_mesh(int n = 4, int m = 4, double R = 2.0, double r = 0.75);

// A slab with three square holes in a row (genus 3): 64 vertices, 136 edges, 68 faces.
Mesh genus3_mesh();
// A hexagonal prism: two hexagons and six quads (12 vertices, 18 edges, 8 faces).
Mesh hexagonal_prism_mesh();
// The cube with one edge doubled: face 0 split off a 2-gon along its first edge, so
// the mesh holds a 2-gon and a multi-edge (8 vertices, 13 edges, 7 faces).
Mesh digon_cube_mesh();

struct Counts {
  long V, E, F, components, genus;
  bool operator==(const Counts&) const = default;
};
Counts counts(const Mesh& m);
std::ostream& operator<<(std::ostream& o, const Counts& c);

// Each face as its cycle of corner ids rotated to start at the smallest id, faces
// sorted: two meshes with equal cycles have the same faces as the same cyclic
// sequences of corners.
std::vector<std::vector<uint32_t>> corner_cycles(const Mesh& m);

// The path of a file in the project's assets/ folder.
std::string asset(const std::string& name);

}  // namespace topmod::testing
