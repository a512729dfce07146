#pragma once
// Registry entries of the remeshing schemes of src/remesh (category "Remeshing").
#include "ops/registry.h"

namespace topmod {

// dual, linear-vertex-insertion, catmull-clark, doo-sabin, loop, sqrt3,
// dual-vertex-truncation, triangulate, stellate, root3, honeycomb, vertex-truncation,
// corner-cutting, modified-corner-cutting, simplest, doo-sabin-bc, doo-sabin-bc-new, dome.
// Each has a `levels` parameter (1..10) that applies it that many times.
void register_remesh_subdivision_operators(Registry& reg);

}  // namespace topmod
