#pragma once
// The registry entries of the whole remeshing catalogue, for tests that run schemes the
// way the modeler and the CLI do.
#include "ops/registry.h"
#include "remesh/conversion.h"
#include "remesh/remesh_operators.h"

namespace topmod::testing {

inline Registry remesh_registry() {
  Registry reg;
  register_remesh_subdivision_operators(reg);
  register_remesh_conversion_operators(reg);
  return reg;
}

}  // namespace topmod::testing
