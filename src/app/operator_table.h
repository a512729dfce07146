#pragma once
// The full operator table: every family's registry entries, assembled once. The CLI,
// the GUI's menus and tool panels and the undo labels all read this one table.
#include "ops/registry.h"

namespace topmod {

// Built on first use (thread-safe), then shared; never modified afterwards.
const Registry& operator_registry();

}  // namespace topmod
