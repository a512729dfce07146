#include "remesh/remesh_operators.h"

#include <functional>

#include "remesh/dual.h"
#include "remesh/face_copy.h"
#include "remesh/scheme_registry.h"
#include "remesh/subdivision.h"
#include "remesh/triangulation.h"
#include "remesh/truncation.h"

namespace topmod {

namespace {

ParamSpec number(const std::string& name, ParamType type, const std::string& desc, const std::string& def, double lo,
                 double hi) {
  return ranged(name, type, desc, def, lo, hi);
}
ParamSpec flag(const std::string& name, const std::string& desc, const std::string& def) {
  return param(name, ParamType::Bool, desc, def);
}

void add(Registry& reg, const std::string& name, const std::string& group, const std::string& desc,
         std::vector<ParamSpec> params, RemeshScheme scheme, std::vector<std::string> aliases = {}) {
  add_remesh_scheme(reg, name, group, desc, std::move(params), std::move(scheme), std::move(aliases));
}

}  // namespace

void register_remesh_subdivision_operators(Registry& reg) {
  add(reg, "dual", "Dual", "Dual mesh: a vertex per face, a face per vertex",
      {flag("fast", "rebuild directly from the faces around each vertex instead of the operator-based method",
            "false")},
      [](const Mesh& m, const ParamValues& v) { return dual(m, {.fast = v.get_bool("fast")}); });

  add(reg, "root3", "3-conversion", "Root-3 remeshing: dual of the honeycomb of the dual", {},
      [](const Mesh& m, const ParamValues&) { return root3(m); });
  add(reg, "triangulate", "3-conversion", "Fan every non-triangle face from its centroid", {},
      [](const Mesh& m, const ParamValues&) { return triangulate(m); });
  add(reg, "dual-vertex-truncation", "3-conversion",
      "Pure sqrt3 remeshing: face centroids joined across every old edge, old vertices kept in place", {},
      [](const Mesh& m, const ParamValues&) { return dual_vertex_truncation(m); });
  add(reg, "sqrt3", "3-conversion", "Kobbelt's sqrt3 subdivision (2000)", {},
      [](const Mesh& m, const ParamValues&) { return sqrt3(m); });
  add(reg, "stellate", "3-conversion", "Fan every face from its centroid", {},
      [](const Mesh& m, const ParamValues&) { return stellate(m); });

  add(reg, "honeycomb", "Dual 3-conversion", "Honeycomb remeshing: face copies joined across every edge", {},
      [](const Mesh& m, const ParamValues&) { return honeycomb(m); });
  add(reg, "vertex-truncation", "Dual 3-conversion", "Cut off every vertex at a fraction of its edges",
      {number("offset", ParamType::Double, "fraction of each edge cut off at each end", "0.25", 0, 0.5)},
      [](const Mesh& m, const ParamValues& v) { return vertex_truncation(m, {.offset = v.get_double("offset")}); });

  add(reg, "linear-vertex-insertion", "4-conversion", "Quad split of every face, no smoothing", {},
      [](const Mesh& m, const ParamValues&) { return linear_vertex_insertion(m); });
  add(reg, "catmull-clark", "4-conversion", "Catmull-Clark subdivision (1978)", {},
      [](const Mesh& m, const ParamValues&) { return catmull_clark(m); });

  add(reg, "doo-sabin", "Dual 4-conversion", "Doo-Sabin subdivision (1978)",
      {flag("check", "skip joins that would make 2-gons (multiple edges)", "true")},
      [](const Mesh& m, const ParamValues& v) { return doo_sabin(m, {.check = v.get_bool("check")}); });
  add(reg, "corner-cutting", "Dual 4-conversion", "Corner cutting with weight alpha",
      {number("alpha", ParamType::Double, "weight of a corner's own point", "0.5625", 0.333, 0.999)},
      [](const Mesh& m, const ParamValues& v) { return corner_cutting(m, {.alpha = v.get_double("alpha")}); });
  add(reg, "modified-corner-cutting", "Dual 4-conversion",
      "Corner cutting at distance thickness/2 from the edges (planar convex faces)",
      {number("thickness", ParamType::Double, "twice the distance of the new points from the edges", "0.25", 0, 1)},
      [](const Mesh& m, const ParamValues& v) {
        return modified_corner_cutting(m, {.thickness = v.get_double("thickness")});
      });
  add(reg, "simplest", "Dual 4-conversion", "Simplest subdivision: edge midpoints, every vertex cut off", {},
      [](const Mesh& m, const ParamValues&) { return simplest(m); });

  add(reg, "loop", "3-preserving", "Loop subdivision (1987)", {},
      [](const Mesh& m, const ParamValues&) { return loop(m); });

  add(reg, "doo-sabin-bc", "Miscellaneous", "Split every edge at its midpoint, then Doo-Sabin", {},
      [](const Mesh& m, const ParamValues&) { return doo_sabin_bc(m); });
  add(reg, "doo-sabin-bc-new", "Miscellaneous", "Experimental Doo-Sabin variant with edge-point pentagons",
      {number("scale", ParamType::Double, "scale of the inner faces", "1", 0, 2),
       number("length", ParamType::Double, "how much old vertices keep their place", "1", 0, 1)},
      [](const Mesh& m, const ParamValues& v) {
        return doo_sabin_bc_new(m, {.scale = v.get_double("scale"), .length = v.get_double("length")});
      });
  add(reg, "dome", "Miscellaneous", "A dome of seven Doo-Sabin extrusions on every face",
      {number("height", ParamType::Double, "height of the domes", "1", 0, 2),
       number("scale", ParamType::Double, "scale of the domes", "1", 0, 2)},
      [](const Mesh& m, const ParamValues& v) {
        return dome(m, {.height = v.get_double("height"), .scale = v.get_double("scale")});
      });
}

}  // namespace topmod
