#pragma once
// Vertex truncations (operators.md 4.9, 4.17). Each returns a new mesh; point-spheres
// are passed through unchanged (see scheme_registry.h).
//
//   vertex-truncation (t):          simplest (t = 1/2, "rectification"):
//        \   |   /                        \   |   /
//         a--b--c        every vertex      m--*--m
//         |  v  |   ->   becomes a        / \   / \        edge midpoints only;
//         d--e--f        d_v-gon          ...
//        /   |   \ .
// vertex-truncation: two points per edge at t from each end, every vertex cut off:
// V' = 2E, E' = 3E, F' = F+V (old faces 2n_f-gons, vertex faces d_v-gons, valence 3).
// simplest: V' = E, E' = 2E, F' = F+V (face faces n_f-gons, vertex faces d_v-gons,
// valence 4).
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct VertexTruncationParams {
  double offset = 0.25;  // 0 returns the mesh unchanged, 0.5 is simplest()
};
Mesh vertex_truncation(const Mesh& mesh, const VertexTruncationParams& params = {});

Mesh simplest(const Mesh& mesh);

// The parameters of vertex_truncation(), declared once (ops/params.h): its range check
// and the registry entry come from them.
const ParamSet<VertexTruncationParams>& vertex_truncation_params();

}  // namespace topmod
