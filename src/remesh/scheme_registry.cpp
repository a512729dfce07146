#include "remesh/scheme_registry.h"

#include <algorithm>

#include "remesh/holes.h"
#include "remesh/step_progress.h"

namespace topmod {

ResultEstimate estimate_by_levels(LevelCounts level) {
  return [level](const Mesh& m, const ParamValues& v) {
    // Point-spheres are set aside for all levels (see above): they count once, at the end.
    double spheres = 0;
    for (FaceId f : m.faces())
      if (m.is_point_sphere(f)) spheres += 1;
    ElementCounts c{double(m.num_vertices()) - spheres, double(m.num_edges()), double(m.num_faces()) - spheres};
    for (long i = 0; i < v.get_int("levels"); ++i) c = level(c);
    return c.f + spheres;
  };
}

namespace {
// `levels` levels of the scheme on a copy, with progress; the mesh replaced at the end.
OperatorResult run_levels(const RemeshScheme& scheme, Mesh& m, const ParamValues& v, const OperatorContext& ctx,
                          long levels) {
  // Each level makes a new mesh, so a refusal or a cancel at any level leaves `m` as it
  // was without a copy of it: the first level reads `m` itself, the later ones `cur`.
  // Point-spheres are the scheme function's to pass through (scheme_registry.h).
  Mesh cur;
  for (long i = 0; i < levels; ++i) {
    ctx.report(double(i) / double(levels));
    // Inside the step too (remesh/step_progress.h), never going back: a scheme made of
    // others may start a part's count again.
    double done = 0;
    const std::function<void(double)> within = [&](double f) {
      done = std::max(done, f);
      ctx.report((double(i) + done) / double(levels));
    };
    StepProgressScope scope(within);
    cur = scheme(i == 0 ? m : cur, v);
    // Holes stay holes: the faces a boundary face was cut into become one again, and
    // a point the scheme put inside a hole goes (remesh/holes.h).
    rejoin_holes(cur);
  }
  m = std::move(cur);
  ctx.report(1.0);
  OperatorResult r;
  r.message = std::to_string(m.num_vertices()) + " vertices, " + std::to_string(m.num_edges()) + " edges, " +
              std::to_string(m.num_faces()) + " faces";
  return r;
}
}  // namespace

void add_remesh_scheme(Registry& reg, const OperatorName& name, const std::string& group,
                       const std::string& description, std::vector<ParamSpec> params, RemeshScheme scheme,
                       ResultEstimate estimate, std::vector<std::string> aliases) {
  params.insert(params.begin(), integer("levels", 1, 10, "how many times to apply the scheme").with_default("1"));
  OperatorSpec s = operator_spec("Remeshing", name, description, std::move(params), {});
  s.group = group;
  s.aliases = std::move(aliases);
  s.estimate_faces = std::move(estimate);
  s.run = [scheme, name = name.name](Mesh& m, const ParamValues& v, const OperatorContext& ctx) {
    const long levels = v.get_int("levels");
    try {
      return run_levels(scheme, m, v, ctx, levels);
    } catch (const OpenMeshRefusal& e) {
      // Made of a scheme that refuses open meshes (the dual, say): refuse as this one,
      // counting the input's holes.
      throw OpenMeshRefusal(name, count_holes(m), e.why);
    }
  };
  reg.add(std::move(s));
}

void add_remesh_scheme(Registry& reg, const OperatorName& name, const std::string& group,
                       const std::string& description, Mesh (*scheme)(const Mesh&), ResultEstimate estimate,
                       std::vector<std::string> aliases) {
  add_remesh_scheme(
      reg, name, group, description, std::vector<ParamSpec>{},
      [scheme](const Mesh& m, const ParamValues&) { return scheme(m); }, std::move(estimate), std::move(aliases));
}

}  // namespace topmod
