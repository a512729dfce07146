#include "remesh/scheme_registry.h"

#include <algorithm>

#include "remesh/step_progress.h"

namespace topmod {

void add_remesh_scheme(Registry& reg, const std::string& name, const std::string& group, const std::string& description,
                       std::vector<ParamSpec> params, RemeshScheme scheme, std::vector<std::string> aliases) {
  params.insert(params.begin(), ranged("levels", ParamType::Int, "how many times to apply the scheme", "1", 1, 10));
  OperatorSpec s = operator_spec("Remeshing", name, description, std::move(params), {});
  s.group = group;
  s.aliases = std::move(aliases);
  s.run = [scheme](Mesh& m, const ParamValues& v, const OperatorContext& ctx) {
    const long levels = v.get_int("levels");
    // Work on a copy so that a refusal or a cancel at any level leaves the mesh as it was.
    // Point-spheres are the scheme function's to pass through (scheme_registry.h).
    Mesh cur = m;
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
      cur = scheme(cur, v);
    }
    m = std::move(cur);
    ctx.report(1.0);
    OperatorResult r;
    r.message = std::to_string(m.num_vertices()) + " vertices, " + std::to_string(m.num_edges()) + " edges, " +
                std::to_string(m.num_faces()) + " faces";
    return r;
  };
  reg.add(std::move(s));
}

}  // namespace topmod
