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
// A prism over a regular n-gon of circumradius r: the bottom cap (z = 0) is face 0, the
// top cap (z = h) face 1, both outward, then n side quads. V = 2n, E = 3n, F = n + 2.
Mesh prism_mesh(int n, double r = 1.0, double h = 1.0);
// The cube with one edge doubled: face 0 split off a 2-gon along its first edge, so
// the mesh holds a 2-gon and a multi-edge (8 vertices, 13 edges, 7 faces).
Mesh digon_cube_mesh();

// n copies of `piece` (which must have no dead slots) in one mesh, copy k moved by k *
// offset: n components, copy k's vertices and faces numbered after those of copy k - 1.
Mesh copies(const Mesh& piece, int n, const Vec3& offset);

// The one-vertex torus: one square face whose sides are glued a b a^-1 b^-1, so both
// edges are self-loops and the face visits its vertex four times.
Mesh one_vertex_torus();

// A mesh with the name a test reports it by.
struct NamedMesh {
  std::string name;
  Mesh mesh;
};

// The records of m as adopt_mesh_arrays() takes them (m must have no dead slots).
MeshArrays mesh_arrays_of(const Mesh& m);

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
