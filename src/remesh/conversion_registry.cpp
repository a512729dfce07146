// Registry entries of the conversion, preservation and miscellaneous stellation
// schemes (docs/operators.md section 4). Every entry repeats its scheme `levels` times.
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "remesh/conversion.h"
#include "remesh/misc_schemes.h"
#include "remesh/preservation.h"
#include "remesh/scheme_registry.h"

namespace topmod {

namespace {

ParamSpec real_param(const std::string& name, const std::string& desc, double def, double lo, double hi) {
  std::ostringstream o;
  o << def;
  return ranged(name, ParamType::Double, desc, o.str(), lo, hi);
}

void add_scheme(Registry& reg, const std::string& name, const std::string& group, const std::string& desc,
                std::vector<ParamSpec> params, RemeshScheme step, std::vector<std::string> aliases = {}) {
  add_remesh_scheme(reg, name, group, desc, std::move(params), std::move(step), std::move(aliases));
}

}  // namespace

// Groups follow the remeshing catalogue: what a scheme converts to or preserves, and
// "Dual ..." for the dual scheme of one in that group.
void register_remesh_conversion_operators(Registry& reg) {
  add_scheme(reg, "double-stellate", "3-conversion",
             "Stellate every face, then every triangle; lift the first apexes by offset (all triangles)",
             {real_param("offset", "first-level apex lift along the face normal", 0.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return double_stellate(m, {v.get_double("offset")}); });
  add_scheme(reg, "1264", "3-conversion",
             "12.6.4 remeshing: dual of dual-1264 of the dual (triangles; valences 2d, 4, 2n)",
             {real_param("scale", "scale of the dual-1264 face copies", 0.7, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return twelve_six_four(m, {v.get_double("scale")}); });
  add_scheme(reg, "dual-1264", "Dual 3-conversion",
             "Face copies through the edge third-points joined by edge quads (every vertex valence 3)",
             {real_param("scale", "scale of each face copy about its centroid", 0.7, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return dual_twelve_six_four(m, {v.get_double("scale")}); });
  add_scheme(reg, "stellate-edge-removal", "4-conversion",
             "Stellate every face and delete the old edges: one quad per old edge", {},
             [](const Mesh& m, const ParamValues&) { return stellate_edge_removal(m); });
  add_scheme(reg, "pentagonalization", "5-conversion",
             "Trisect every edge and fan every face from its centroid into pentagons",
             {real_param("offset", "spoke points move this fraction toward the face centroid", 0.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return pentagonalization(m, {v.get_double("offset")}); });
  add_scheme(reg, "cubic-pentagonalization", "5-conversion",
             "Pentagonalization followed by two duals (smoother, same combinatorics)",
             {real_param("offset", "pentagonalization offset", 0.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return cubic_pentagonalization(m, {v.get_double("offset")}); });
  add_scheme(reg, "dual-pentagonalization", "Dual 5-conversion",
             "Dual of the pentagonalization of the dual: every vertex valence 5",
             {real_param("offset", "pentagonalization offset", 0.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return dual_pentagonalization(m, {v.get_double("offset")}); });
  add_scheme(reg, "loop-style", "3-preserving",
             "Split every edge and cut every corner (Loop's connectivity; no smoothing of new points)",
             {real_param("length", "old vertices keep this fraction of their position", 1.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return loop_style(m, {v.get_double("length")}); });
  add_scheme(reg, "dual-loop-style", "Dual 3-preserving",
             "Root-4 remeshing: an inner copy of every face; every old edge becomes a hexagon",
             {real_param("twist", "twist of the inner copies", 0.0, 0.0, 1.0),
              real_param("weight", "old vertices move this fraction toward their new neighbours", 0.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) {
               return dual_loop_style(m, {v.get_double("twist"), v.get_double("weight")});
             },
             {"root4", "hexagon-preserving"});
  add_scheme(reg, "dual-loop", "Dual 3-preserving", "Dual of Loop subdivision of the dual", {},
             [](const Mesh& m, const ParamValues&) { return dual_loop(m); });
  add_scheme(reg, "dual-hexagon-preserving", "3-preserving", "Dual of root-4 of the dual (loop-style combinatorics)",
             {real_param("twist", "twist of the inner copies", 0.0, 0.0, 1.0),
              real_param("weight", "old vertices move this fraction toward their new neighbours", 0.0, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) {
               return dual_hexagon_preserving(m, {v.get_double("twist"), v.get_double("weight")});
             });
  add_scheme(reg, "checkerboard", "4-preserving",
             "Inset every face and split every edge twice: a two-colourable quad pattern around the faces",
             {real_param("thickness", "inset and edge-split fraction", 0.33, 0.0, 0.5)},
             [](const Mesh& m, const ParamValues& v) { return checkerboard(m, {v.get_double("thickness")}); });
  add_scheme(reg, "dual-checkerboard", "Dual 4-preserving", "Dual of the checkerboard of the dual",
             {real_param("thickness", "checkerboard thickness", 0.33, 0.0, 0.5)},
             [](const Mesh& m, const ParamValues& v) { return dual_checkerboard(m, {v.get_double("thickness")}); });
  add_scheme(reg, "pentagon-preserving", "5-preserving",
             "Split every edge and join an inner copy of every face: a ring of pentagons per face",
             {real_param("scale", "scale of the inner copy about the centroid", 0.75, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return pentagon_preserving(m, {v.get_double("scale")}); });
  add_scheme(reg, "dual-pentagon-preserving", "Dual 5-preserving",
             "Dual of pentagon-preserving of the dual: new vertices of valence 5",
             {real_param("scale", "pentagon-preserving scale", 0.75, 0.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) { return dual_pentagon_preserving(m, {v.get_double("scale")}); });
  add_scheme(reg, "double-stellate-misc", "Miscellaneous",
             "Stellate twice with offsets, then delete the first stellation's edges (a quad mesh)",
             {real_param("height", "first-level apex offset along the face normal", 0.0, -1.0, 1.0),
              real_param("curve", "second-level apex offset along the triangle normal", 0.0, -1.0, 1.0)},
             [](const Mesh& m, const ParamValues& v) {
               return double_stellate_misc(m, {v.get_double("height"), v.get_double("curve")});
             });
  add_scheme(reg, "fractal", "Miscellaneous",
             "Split edges, cut corners and raise a pyramid on every face's midpoint polygon",
             {real_param("multiplier", "scales the pyramid height", 1.0, 0.0, 2.0)},
             [](const Mesh& m, const ParamValues& v) { return fractal(m, {v.get_double("multiplier")}); });
}

}  // namespace topmod
