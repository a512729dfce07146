#pragma once
// How a remeshing scheme becomes a registry entry: category "Remeshing", its
// catalogue group, a `levels` parameter (1..10) that repeats it with progress and
// cancellation between levels, and a message with the result's counts.
#include <functional>
#include <string>
#include <vector>

#include "ops/registry.h"

namespace topmod {

using RemeshScheme = std::function<Mesh(const Mesh&, const ParamValues&)>;

void add_remesh_scheme(Registry& reg, const std::string& name, const std::string& group,
                       const std::string& description, std::vector<ParamSpec> params, RemeshScheme scheme,
                       std::vector<std::string> aliases = {});

}  // namespace topmod
