#pragma once
// The local operators of docs/operators.md sections 1.5-1.17, 2 and 3, registered in
// one call: the families "Basics" (ops/basics.h), "Extrusion" (ops/extrude.h) and
// "Conical" (ops/conical.h).
#include "ops/registry.h"

namespace topmod {

void register_local_operators(Registry& reg);

}  // namespace topmod
