// Registry entries of the conversion, preservation and miscellaneous stellation
// schemes (docs/operators.md section 4), and their parameters. Every entry repeats its
// scheme `levels` times.
#include <string>
#include <vector>

#include "remesh/conversion.h"
#include "remesh/misc_schemes.h"
#include "remesh/preservation.h"
#include "remesh/scheme_registry.h"

namespace topmod {

// ---- parameters ------------------------------------------------------------------------------
//
// A scheme composed of another (1264 of dual-1264, the duals of checkerboard, pentagon-
// preserving and pentagonalization) takes its base scheme's parameter, declared once
// here with the help text worded for each.

namespace {

ParamSet<TwelveSixFourParams> twelve_six_four_set(const char* help) {
  return ParamSet<TwelveSixFourParams>().add(&TwelveSixFourParams::scale, number("scale", 0, 1, help));
}
ParamSet<PentagonalizationParams> pentagonalization_set(const char* help) {
  return ParamSet<PentagonalizationParams>().add(&PentagonalizationParams::offset, number("offset", 0, 1, help));
}
ParamSet<CheckerboardParams> checkerboard_set(const char* help) {
  return ParamSet<CheckerboardParams>().add(&CheckerboardParams::thickness, number("thickness", 0, 0.5, help));
}
ParamSet<PentagonPreservingParams> pentagon_preserving_set(const char* help) {
  return ParamSet<PentagonPreservingParams>().add(&PentagonPreservingParams::scale, number("scale", 0, 1, help));
}

const ParamSet<TwelveSixFourParams>& composed_twelve_six_four_params() {
  static const auto set = twelve_six_four_set("scale of the dual-1264 face copies");
  return set;
}
const ParamSet<PentagonalizationParams>& composed_pentagonalization_params() {
  static const auto set = pentagonalization_set("pentagonalization offset");
  return set;
}
const ParamSet<CheckerboardParams>& dual_checkerboard_params() {
  static const auto set = checkerboard_set("checkerboard thickness");
  return set;
}
const ParamSet<PentagonPreservingParams>& dual_pentagon_preserving_params() {
  static const auto set = pentagon_preserving_set("pentagon-preserving scale");
  return set;
}

}  // namespace

const ParamSet<DoubleStellateParams>& double_stellate_params() {
  static const auto set = ParamSet<DoubleStellateParams>().add(
      &DoubleStellateParams::offset, number("offset", 0, 1, "first-level apex lift along the face normal"));
  return set;
}

const ParamSet<TwelveSixFourParams>& twelve_six_four_params() {
  static const auto set = twelve_six_four_set("scale of each face copy about its centroid");
  return set;
}

const ParamSet<PentagonalizationParams>& pentagonalization_params() {
  static const auto set = pentagonalization_set("spoke points move this fraction toward the face centroid");
  return set;
}

const ParamSet<LoopStyleParams>& loop_style_params() {
  static const auto set = ParamSet<LoopStyleParams>().add(
      &LoopStyleParams::length, number("length", 0, 1, "old vertices keep this fraction of their position"));
  return set;
}

const ParamSet<DualLoopStyleParams>& dual_loop_style_params() {
  static const auto set =
      ParamSet<DualLoopStyleParams>()
          .add(&DualLoopStyleParams::twist, number("twist", 0, 1, "twist of the inner copies"))
          .add(&DualLoopStyleParams::weight,
               number("weight", 0, 1, "old vertices move this fraction toward their new neighbours"));
  return set;
}

const ParamSet<CheckerboardParams>& checkerboard_params() {
  static const auto set = checkerboard_set("inset and edge-split fraction");
  return set;
}

const ParamSet<PentagonPreservingParams>& pentagon_preserving_params() {
  static const auto set = pentagon_preserving_set("scale of the inner copy about the centroid");
  return set;
}

const ParamSet<DoubleStellateMiscParams>& double_stellate_misc_params() {
  static const auto set = ParamSet<DoubleStellateMiscParams>()
                              .add(&DoubleStellateMiscParams::height,
                                   number("height", -1, 1, "first-level apex offset along the face normal"))
                              .add(&DoubleStellateMiscParams::curve,
                                   number("curve", -1, 1, "second-level apex offset along the triangle normal"));
  return set;
}

const ParamSet<FractalParams>& fractal_params() {
  static const auto set = ParamSet<FractalParams>().add(&FractalParams::multiplier,
                                                        number("multiplier", 0, 2, "scales the pyramid height"));
  return set;
}

// ---- registry ----------------------------------------------------------------------------------

namespace {

using Counts = ElementCounts;

// The count formulas of operators.md 4 that several schemes share.
Counts pentagonalization_counts(const Counts& c) { return {c.v + 2 * c.e + c.f, 5 * c.e, 2 * c.e}; }  // 4.18, 4.19
Counts loop_style_counts(const Counts& c) { return {c.v + c.e, 4 * c.e, c.f + 2 * c.e}; }             // 4.21, 4.23
Counts root4_counts(const Counts& c) { return {c.v + 2 * c.e, 4 * c.e, c.f + c.e}; }                  // 4.23, 4.24
Counts checkerboard_counts(const Counts& c) { return {c.v + 4 * c.e, 9 * c.e, c.f + 4 * c.e}; }       // 4.25, 4.26

}  // namespace

// Groups are the Remeshing menu's submenus (see remesh_operators.cpp): "Subdivision",
// then what a scheme makes of every face or keeps ("Triangles", "Quads", "Pentagons",
// "Hexagons"), "Duals" for a dual of the others that makes none of these, "Other".
void register_remesh_conversion_operators(Registry& reg) {
  add_remesh_scheme(reg, {"double-stellate", "Double Stellate"}, "Triangles",
                    "Stellate every face, then every triangle; lift the first apexes by offset (all triangles)",
                    double_stellate_params(), &double_stellate, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + c.f + 2 * c.e, 9 * c.e, 6 * c.e};
                    }));
  add_remesh_scheme(reg, {"1264", "12.6.4"}, "Triangles",
                    "12.6.4 remeshing: dual of dual-1264 of the dual (triangles; valences 2d, 4, 2n)",
                    composed_twelve_six_four_params(), &twelve_six_four, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + c.e + c.f, 6 * c.e, 4 * c.e};
                    }));
  add_remesh_scheme(reg, {"dual-1264", "Dual 12.6.4"}, "Hexagons",
                    "Face copies through the edge third-points joined by edge quads (every vertex valence 3)",
                    twelve_six_four_params(), &dual_twelve_six_four, estimate_by_levels([](const Counts& c) {
                      return Counts{4 * c.e, 6 * c.e, c.f + c.e + c.v};
                    }));
  add_remesh_scheme(reg, {"stellate-edge-removal", "Stellate with Edge Removal"}, "Quads",
                    "Stellate every face and delete the old edges: one quad per old edge", &stellate_edge_removal,
                    estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + c.f, 2 * c.e, c.e};
                    }));
  add_remesh_scheme(reg, {"pentagonalization", "Pentagonalization"}, "Pentagons",
                    "Trisect every edge and fan every face from its centroid into pentagons",
                    pentagonalization_params(), &pentagonalization, estimate_by_levels(pentagonalization_counts));
  add_remesh_scheme(reg, {"cubic-pentagonalization", "Cubic Pentagonalization"}, "Pentagons",
                    "Pentagonalization followed by two duals (smoother, same combinatorics)",
                    composed_pentagonalization_params(), &cubic_pentagonalization,
                    estimate_by_levels(pentagonalization_counts));
  add_remesh_scheme(reg, {"dual-pentagonalization", "Dual Pentagonalization"}, "Duals",
                    "Dual of the pentagonalization of the dual: every vertex valence 5",
                    composed_pentagonalization_params(), &dual_pentagonalization,
                    estimate_by_levels([](const Counts& c) {
                      return Counts{2 * c.e, 5 * c.e, c.v + c.f + 2 * c.e};
                    }));
  add_remesh_scheme(reg, {"loop-style", "Loop Style Remeshing"}, "Triangles",
                    "Split every edge and cut every corner (Loop's connectivity; no smoothing of new points)",
                    loop_style_params(), &loop_style, estimate_by_levels(loop_style_counts));
  add_remesh_scheme(reg, {"dual-loop-style", "Dual Loop Style Remeshing"}, "Hexagons",
                    "Root-4 remeshing: an inner copy of every face; every old edge becomes a hexagon",
                    dual_loop_style_params(), &dual_loop_style, estimate_by_levels(root4_counts),
                    {"root4", "hexagon-preserving"});
  add_remesh_scheme(reg, {"dual-loop", "Dual Loop Subdivision"}, "Subdivision", "Dual of Loop subdivision of the dual",
                    &dual_loop, estimate_by_levels(root4_counts));
  add_remesh_scheme(reg, {"dual-hexagon-preserving", "Dual Hexagon Preserving"}, "Triangles",
                    "Dual of root-4 of the dual (loop-style combinatorics)", dual_loop_style_params(),
                    &dual_hexagon_preserving, estimate_by_levels(loop_style_counts));
  add_remesh_scheme(reg, {"checkerboard", "Checkerboard"}, "Quads",
                    "Inset every face and split every edge twice: a two-colourable quad pattern around the faces",
                    checkerboard_params(), &checkerboard, estimate_by_levels(checkerboard_counts));
  add_remesh_scheme(reg, {"dual-checkerboard", "Dual Checkerboard"}, "Duals", "Dual of the checkerboard of the dual",
                    dual_checkerboard_params(), &dual_checkerboard, estimate_by_levels(checkerboard_counts));
  add_remesh_scheme(reg, {"pentagon-preserving", "Pentagon Preserving"}, "Pentagons",
                    "Split every edge and join an inner copy of every face: a ring of pentagons per face",
                    pentagon_preserving_params(), &pentagon_preserving, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + 3 * c.e, 6 * c.e, c.f + 2 * c.e};
                    }));
  add_remesh_scheme(reg, {"dual-pentagon-preserving", "Dual Pentagon Preserving"}, "Duals",
                    "Dual of pentagon-preserving of the dual: new vertices of valence 5",
                    dual_pentagon_preserving_params(), &dual_pentagon_preserving,
                    estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + 2 * c.e, 6 * c.e, c.f + 3 * c.e};
                    }));
  add_remesh_scheme(reg, {"double-stellate-misc", "Double Stellate (Modified)"}, "Quads",
                    "Stellate twice with offsets, then delete the first stellation's edges (a quad mesh)",
                    double_stellate_misc_params(), &double_stellate_misc, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + c.f + 2 * c.e, 6 * c.e, 3 * c.e};
                    }));
  add_remesh_scheme(reg, {"fractal", "Fractal"}, "Triangles",
                    "Split edges, cut corners and raise a pyramid on every face's midpoint polygon", fractal_params(),
                    &fractal, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + c.e + c.f, 6 * c.e, 4 * c.e};
                    }));
}

}  // namespace topmod
