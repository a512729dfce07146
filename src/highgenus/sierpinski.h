#pragma once
// sierpinski (docs/operators.md 5.10): one level of the Sierpinski construction per
// application. Every edge is split at its midpoint, every old corner cut off, and the
// central faces are glued at each edge point by a self-loop, so every old vertex becomes a
// corner pyramid touching its neighbours at the edge points:
//
//          v                      v
//         / \                    / \         the central triangle is gone: the pyramids
//        /   \        ->        x---x        meet only at the edge points x, where a
//       /     \                / \ / \       self-loop joins the two central faces
//      v-------v              v---x---v
//
// First level on a closed connected input without self-loops: V' = V + E, E' = 5E,
// F' = V + 2E, genus E - V + 1 (tetrahedron 10/30/16, genus 3; cube 20/60/32, genus 5).
// In general each level gives genus E_s - V + 1 of the mesh it is applied to, E_s its
// edges that are not self-loops (each vertex becomes a piece, each such edge a contact).
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct SierpinskiParams {
  int levels = 1;
};
struct SierpinskiResult {
  size_t edge_points = 0;  // over all levels
};
// Refuses (InvalidInput, mesh unchanged) an empty mesh, isolated vertices or levels out of range.
SierpinskiResult sierpinski(Mesh& m, const SierpinskiParams& params = {});

// The parameters of sierpinski, declared once (the default is the struct's).
const ParamSet<SierpinskiParams>& sierpinski_params();

}  // namespace topmod
