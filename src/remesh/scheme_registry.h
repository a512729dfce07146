#pragma once
// How a remeshing scheme becomes a registry entry: category "Remeshing", its label and
// group (its submenu of Remeshing), a `levels` parameter (1..10) that repeats it with progress and
// cancellation between levels, and a message with the result's counts.
//
// Point-spheres (isolated vertices) in the input, one rule for every scheme of the
// catalogue: the scheme function leaves them as they are and remeshes the rest, whether it
// is called through its registry entry or directly. docs/operators.md gives its counts for
// closed surfaces without point-spheres; a point-sphere is a component of its own (one
// vertex, one face, no edge), and a subdivision of a mesh with an isolated vertex is
// expected to subdivide the surface around it, not to refuse it. Each point-sphere keeps
// its position, texture coordinate and material, and comes after the remeshed part (the
// result's last vertices and faces, in their input order). The dense view sets them aside
// and the corner-layout output appends them (remesh/dense_mesh.h); the record-writing
// steps and the schemes made of core operators or of other schemes run on the surface
// inside around_point_spheres(). The registry entry only repeats the function: with the
// point-spheres last after every level, its `levels` give the same result as setting them
// aside around all levels.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ops/registry.h"

namespace topmod {

using RemeshScheme = std::function<Mesh(const Mesh&, const ParamValues&)>;

// The element counts V, E, F of a closed surface, as one level of a scheme changes them.
struct ElementCounts {
  double v = 0, e = 0, f = 0;
};
// One level's counts from its input's: a scheme's V', E', F' formulas (operators.md 4).
using LevelCounts = ElementCounts (*)(const ElementCounts&);
// The result-size estimate of a scheme with count formulas: the counts of the mesh
// without its point-spheres taken through `levels` levels, the point-spheres added back.
ResultEstimate estimate_by_levels(LevelCounts level);

// `params` follow `levels`; `estimate` may be empty (no estimate).
void add_remesh_scheme(Registry& reg, const OperatorName& name, const std::string& group,
                       const std::string& description, std::vector<ParamSpec> params, RemeshScheme scheme,
                       ResultEstimate estimate, std::vector<std::string> aliases = {});

// A scheme whose parameters are the options struct P's, read from the parsed values.
template <class P>
void add_remesh_scheme(Registry& reg, const OperatorName& name, const std::string& group,
                       const std::string& description, const ParamSet<P>& options,
                       Mesh (*scheme)(const Mesh&, const P&), ResultEstimate estimate,
                       std::vector<std::string> aliases = {}) {
  add_remesh_scheme(
      reg, name, group, description, options.specs(),
      [&options, scheme](const Mesh& m, const ParamValues& v) { return scheme(m, options.read(v)); },
      std::move(estimate), std::move(aliases));
}

// A scheme without parameters (but `levels`).
void add_remesh_scheme(Registry& reg, const OperatorName& name, const std::string& group,
                       const std::string& description, Mesh (*scheme)(const Mesh&), ResultEstimate estimate,
                       std::vector<std::string> aliases = {});

}  // namespace topmod
