#pragma once
// Conversions to triangle meshes (operators.md 4.2, 4.3, 4.5). Each returns a new mesh;
// point-spheres are passed through unchanged (see scheme_registry.h).
//
//     +-------+          +-------+
//     |       |          | \   / |      stellate: every face fanned from a new vertex
//     |   f   |    ->    |   c   |      at its centroid (triangulate: only faces that
//     |       |          | /   \ |      are not already triangles)
//     +-------+          +-------+
#include "dlfl/mesh.h"

namespace topmod {

// Every face of degree != 3 fanned from its centroid:
// V += #non-triangles, E += sum n_f, F += sum (n_f - 1) over the non-triangles.
Mesh triangulate(const Mesh& mesh);

// Every face fanned from its centroid: V' = V+F, E' = 3E, F' = 2E.
Mesh stellate(const Mesh& mesh);

// dual(honeycomb(dual(M))) with accurate duals: V' = V+F, E' = 3E, F' = 2E (triangles).
Mesh root3(const Mesh& mesh);

}  // namespace topmod
