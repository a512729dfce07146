#pragma once
// The dual of a mesh (operators.md 0.5 / 4.1).
//
//     +-------+-------+            . - - - . - - - .
//     |       |       |            |   o---|---o   |      every face -> a vertex at its centroid
//     |   f   |   g   |    ->      |   |   |   |   |      every vertex -> a face
//     +-------v-------+            . - | - . - | - .      every edge -> the edge joining the
//     |       |       |            |   o---|---o   |      centroids of its two faces
//     +-------+-------+            . - - - . - - - .
//
// V' = F, E' = E, F' = V; valences and face degrees swap; genus is preserved.
// Works on any closed mesh, including self-loops, multi-edges and 2-gons.
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct DualParams {
  // false (default): the accurate method of operators.md 0.5, carried out with the core
  // operators (linear vertex insertion, then deleting every edge at an old vertex, then
  // dissolving the valence-2 edge points). A mesh with a component that is one lone edge
  // (its dual: a lone self-loop, which that sequence cannot make) is built directly.
  // true: the mesh is rebuilt directly from the face cycles around each vertex (no
  // hashing; also exact on self-loops, multi-edges and 2-gons, since the corner pairing
  // is known), many times faster.
  bool fast = false;
};

// Returns the dual; the input is not changed. Per-corner texture coordinates of a dual
// corner are the mean of the texture coordinates of the old face it stands for; each
// dual face takes the material of one old face around its vertex. A point-sphere is its
// own dual: it is passed through unchanged (see scheme_registry.h).
Mesh dual(const Mesh& mesh, const DualParams& params = {});

// The parameters of dual(), declared once (ops/params.h).
const ParamSet<DualParams>& dual_params();

}  // namespace topmod
