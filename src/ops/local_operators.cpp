#include "ops/local_operators.h"

#include "ops/basics.h"
#include "ops/conical.h"
#include "ops/extrude.h"

namespace topmod {

void register_local_operators(Registry& reg) {
  register_basic_operators(reg);
  register_extrusion_operators(reg);
  register_conical_operators(reg);
}

}  // namespace topmod
