#pragma once
// The high-genus tools as registry entries (category "High genus").
#include "ops/registry.h"

namespace topmod {

void register_highgenus_operators(Registry& reg);

}  // namespace topmod
