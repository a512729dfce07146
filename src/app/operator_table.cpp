#include "app/operator_table.h"

#include "highgenus/register.h"
#include "ops/local_operators.h"
#include "ops/primitives.h"
#include "remesh/conversion.h"
#include "remesh/remesh_operators.h"
#include "texture/texture_operators.h"

namespace topmod {

namespace {

Registry build_registry() {
  Registry reg;
  register_core_operators(reg);
  register_primitive_operators(reg);
  // Each operator family adds its one line here (and its header above), in the
  // order its category should appear in --list-ops and the GUI's menus:
  //   register_<family>_operators(reg);
  register_local_operators(reg);
  register_remesh_subdivision_operators(reg);
  register_remesh_conversion_operators(reg);
  register_highgenus_operators(reg);
  register_texture_operators(reg);
  return reg;
}

}  // namespace

const Registry& operator_registry() {
  static const Registry reg = build_registry();
  return reg;
}

}  // namespace topmod
