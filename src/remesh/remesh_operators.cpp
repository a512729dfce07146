#include "remesh/remesh_operators.h"

#include "remesh/dual.h"
#include "remesh/face_copy.h"
#include "remesh/scheme_registry.h"
#include "remesh/subdivision.h"
#include "remesh/triangulation.h"
#include "remesh/truncation.h"

namespace topmod {

// ---- parameters ------------------------------------------------------------------------------

const ParamSet<DualParams>& dual_params() {
  static const auto set = ParamSet<DualParams>().add(
      &DualParams::fast,
      flag("fast", "rebuild directly from the faces around each vertex instead of the operator-based method")
          .with_label("Fast method"));
  return set;
}

const ParamSet<VertexTruncationParams>& vertex_truncation_params() {
  static const auto set = ParamSet<VertexTruncationParams>().add(
      &VertexTruncationParams::offset, number("offset", 0, 0.5, "fraction of each edge cut off at each end"));
  return set;
}

const ParamSet<DooSabinParams>& doo_sabin_params() {
  static const auto set = ParamSet<DooSabinParams>().add(
      &DooSabinParams::check,
      flag("check", "skip joins that would make 2-gons (multiple edges)").with_label("Check multiple edges"));
  return set;
}

const ParamSet<CornerCuttingParams>& corner_cutting_params() {
  static const auto set = ParamSet<CornerCuttingParams>().add(
      &CornerCuttingParams::alpha, number("alpha", 0.333, 0.999, "weight of a corner's own point"));
  return set;
}

const ParamSet<ModifiedCornerCuttingParams>& modified_corner_cutting_params() {
  static const auto set = ParamSet<ModifiedCornerCuttingParams>().add(
      &ModifiedCornerCuttingParams::thickness,
      number("thickness", 0, 1, "twice the distance of the new points from the edges"));
  return set;
}

const ParamSet<DooSabinBcNewParams>& doo_sabin_bc_new_params() {
  static const auto set =
      ParamSet<DooSabinBcNewParams>()
          .add(&DooSabinBcNewParams::scale, number("scale", 0, 2, "scale of the inner faces"))
          .add(&DooSabinBcNewParams::length, number("length", 0, 1, "how much old vertices keep their place"));
  return set;
}

const ParamSet<DomeParams>& dome_params() {
  static const auto set = ParamSet<DomeParams>()
                              .add(&DomeParams::height, number("height", 0, 2, "height of the domes"))
                              .add(&DomeParams::scale, number("scale", 0, 2, "scale of the domes"));
  return set;
}

// ---- registry ----------------------------------------------------------------------------------

namespace {

using Counts = ElementCounts;

// The count formulas of operators.md 4 that several schemes share.
Counts stellation_counts(const Counts& c) { return {c.v + c.f, 3 * c.e, 2 * c.e}; }        // 4.2, 4.4, 4.5
Counts truncation_counts(const Counts& c) { return {2 * c.e, 3 * c.e, c.f + c.v}; }        // 4.8, 4.9
Counts quad_split_counts(const Counts& c) { return {c.v + c.e + c.f, 4 * c.e, 2 * c.e}; }  // a quad per corner
Counts face_copy_counts(const Counts& c) { return {2 * c.e, 4 * c.e, c.f + c.e + c.v}; }

// 4.3: a non-triangle of n corners becomes n triangles; a second level changes nothing.
double triangulated_faces(const Mesh& m, const ParamValues&) {
  double faces = 0;
  for (FaceId f : m.faces()) faces += m.degree(f) == 3 || m.is_point_sphere(f) ? 1 : m.degree(f);
  return faces;
}

}  // namespace

// Each scheme's group is its submenu of Remeshing: "Subdivision" (the smoothing schemes and
// their kin), then what a scheme makes of every face or keeps as it is ("Triangles",
// "Quads", "Pentagons", "Hexagons"), "Duals", "Other". The modeler shows them in that order.
void register_remesh_subdivision_operators(Registry& reg) {
  add_remesh_scheme(reg, {"dual", "Dual"}, "Duals", "Dual mesh: a vertex per face, a face per vertex", dual_params(),
                    &dual, estimate_by_levels([](const Counts& c) {
                      return Counts{c.f, c.e, c.v};
                    }));

  add_remesh_scheme(reg, {"root3", "Root-3"}, "Triangles", "Root-3 remeshing: dual of the honeycomb of the dual",
                    &root3, estimate_by_levels(stellation_counts));
  add_remesh_scheme(reg, {"triangulate", "Triangulate"}, "Triangles", "Fan every non-triangle face from its centroid",
                    &triangulate, triangulated_faces);
  add_remesh_scheme(reg, {"dual-vertex-truncation", "Dual Vertex Truncation"}, "Triangles",
                    "Pure sqrt3 remeshing: face centroids joined across every old edge, old vertices kept in place",
                    &dual_vertex_truncation, estimate_by_levels(stellation_counts));
  add_remesh_scheme(reg, {"stellate", "Stellate"}, "Triangles", "Fan every face from its centroid", &stellate,
                    estimate_by_levels(stellation_counts));

  add_remesh_scheme(reg, {"honeycomb", "Honeycomb"}, "Hexagons",
                    "Honeycomb remeshing: face copies joined across every edge", &honeycomb,
                    estimate_by_levels(truncation_counts));
  // Offset 0 returns the mesh unchanged.
  add_remesh_scheme(reg, {"vertex-truncation", "Vertex Truncation"}, "Other",
                    "Cut off every vertex at a fraction of its edges", vertex_truncation_params(), &vertex_truncation,
                    [by_levels = estimate_by_levels(truncation_counts)](const Mesh& m, const ParamValues& v) {
                      return v.get_double("offset") == 0 ? double(m.num_faces()) : by_levels(m, v);
                    });

  add_remesh_scheme(reg, {"linear-vertex-insertion", "Linear Vertex Insertion"}, "Quads",
                    "Quad split of every face, no smoothing", &linear_vertex_insertion,
                    estimate_by_levels(quad_split_counts));
  add_remesh_scheme(reg, {"catmull-clark", "Catmull-Clark"}, "Subdivision", "Catmull-Clark subdivision (1978)",
                    &catmull_clark, estimate_by_levels(quad_split_counts));

  add_remesh_scheme(reg, {"doo-sabin", "Doo-Sabin"}, "Subdivision", "Doo-Sabin subdivision (1978)", doo_sabin_params(),
                    &doo_sabin, estimate_by_levels(face_copy_counts));
  // The Subdivision submenu lists these four first (sqrt3 labelled with the square-root sign).
  add_remesh_scheme(reg, {"loop", "Loop Subdivision"}, "Subdivision", "Loop subdivision (1987)", &loop,
                    estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + c.e, 4 * c.e, c.f + 2 * c.e};
                    }));
  add_remesh_scheme(reg, {"sqrt3", "\u221a3"}, "Subdivision", "Kobbelt's sqrt3 subdivision (2000)", &sqrt3,
                    estimate_by_levels(stellation_counts));
  add_remesh_scheme(reg, {"corner-cutting", "Corner Cutting"}, "Subdivision", "Corner cutting with weight alpha",
                    corner_cutting_params(), &corner_cutting, estimate_by_levels(face_copy_counts));
  add_remesh_scheme(reg, {"modified-corner-cutting", "Modified Corner Cutting"}, "Subdivision",
                    "Corner cutting at distance thickness/2 from the edges (planar convex faces)",
                    modified_corner_cutting_params(), &modified_corner_cutting, estimate_by_levels(face_copy_counts));
  add_remesh_scheme(reg, {"simplest", "Simplest"}, "Subdivision",
                    "Simplest subdivision: edge midpoints, every vertex cut off", &simplest,
                    estimate_by_levels([](const Counts& c) {
                      return Counts{c.e, 2 * c.e, c.f + c.v};
                    }));

  add_remesh_scheme(reg, {"doo-sabin-bc", "Doo-Sabin BC"}, "Subdivision",
                    "Split every edge at its midpoint, then Doo-Sabin", &doo_sabin_bc,
                    estimate_by_levels([](const Counts& c) {
                      return Counts{4 * c.e, 7 * c.e, c.f + c.v + 2 * c.e};
                    }));
  add_remesh_scheme(reg, {"doo-sabin-bc-new", "Doo-Sabin BC New"}, "Subdivision",
                    "Experimental Doo-Sabin variant with edge-point pentagons", doo_sabin_bc_new_params(),
                    &doo_sabin_bc_new, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + 4 * c.e, 7 * c.e, c.f + 2 * c.e};
                    }));
  add_remesh_scheme(reg, {"dome", "Dome"}, "Other", "A dome of seven Doo-Sabin extrusions on every face", dome_params(),
                    &dome, estimate_by_levels([](const Counts& c) {
                      return Counts{c.v + 59 * c.e, 116 * c.e, c.f + 56 * c.e};
                    }));
}

}  // namespace topmod
