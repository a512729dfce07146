#pragma once
// Handles between two faces (docs/operators.md 5.2-5.5 and the Scherk-Collins option of 2.9).
//
// A handle is a tube of s bands: s - 1 rings, each first made as a sheet (two faces over
// its n points), then A is bridged to ring 1, ring i to ring i + 1 and the last ring to B.
// Every bridge is a chain of insert-edge calls, so the result is a valid 2-manifold by
// construction (Akleman & Chen 1999; Akleman, Chen & Srinivasan 2003; the TopMod paper):
//
//      A  a0 a1 .. a(n-1)                   A's edges
//                                ->         | ring 1 |   (n quads a band)
//                                           | ring 2 |
//      B  b0 b(n-1) .. b1                   B's edges
//
// Correspondence: a_k = next^k(a0) meets b_k = prev^k(b0). Faces of different degrees are
// first equalised (the smaller face's longest edges split at their midpoints).
// Counts: V += n(s - 1), E += n(2s - 1), F += ns - 2 (triangulated: E += n(3s - 1),
// F += 2ns - 2). Both faces on one component: genus + 1; on two: one component whose
// genus is the sum.
//
// Unlike the original, every variant works between faces that share an edge or a vertex,
// for any s in 1..100, and the curved handle goes round the outside between faces that
// point away from each other (opposite faces of a cube).
#include <optional>
#include <vector>

#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

// The pinch profile of 5.2: sigma(t) = (1-u)^2 + (1-(1-u)^2) pinch, u = (t/center)^(1/width)
// for t <= center, else (1 - (t-center)/(1-center))^(1/width). sigma(0) = sigma(1) = 1,
// sigma(center) = pinch.
double pinch_scale(double t, double pinch, double center, double width);

// Scherk-Collins holes across a band of quads (docs/operators.md 2.9). Not the extrusions'
// ScherkCollinsParams (ops/extrude.h): these also skip bands and are given as sc-*.
struct ScherkCollinsBandParams {
  double pinch = 1.0;
  double pinch_center = 0.5;
  double pinch_width = 1.0;  // the exponent
  int hole_segments = 2;     // s_h
  int init_skip = 1;         // first quad paired
  int skip = 0;              // quads skipped between pairs
  int hole_twist = 1;        // ring shift added per following band
  int segment_skip = 0;      // apply on every (segment_skip + 1)-th band
};

struct HandleResult {
  std::vector<std::vector<FaceId>> bands;    // the faces of each band, A side first (s bands)
  std::vector<std::vector<VertexId>> rings;  // the vertices of rings 1..s-1, in correspondence order
  bool joined_components = false;            // A and B were on different components
  int scherk_collins_holes = 0;              // handles added by the Scherk-Collins option
};

// ---- 5.2 add-handle: straight rings, the picked corners fix the correspondence ----
struct HandleParams {
  int segments = 10;  // s
  double pinch = 1.0;
  double pinch_center = 0.5;
  double pinch_width = 1.0;  // exponent beta
};
// Ring i (t = i/s) is (1-t) P_k + t Q_k scaled about its centroid by pinch_scale(t).
// Throws InvalidInput (mesh unchanged) when a0, b0 lie in the same face, a face is an
// isolated vertex, the degrees cannot be equalised or a parameter is out of range.
HandleResult add_handle(Mesh& m, CornerId a0, CornerId b0, const HandleParams& params = {});

// ---- 5.3 add-handle-closest: the closest pair of corners fixes the correspondence ----
struct ClosestHandleParams {
  int segments = 10;
};
// The pair (a in A, b in B) of minimal distance, first in corner order; then add-handle
// with pinch 1.
HandleResult add_handle_closest(Mesh& m, FaceId a, FaceId b, const ClosestHandleParams& params = {});
// The closest corner pair of two faces (first minimum walking A, then B).
std::pair<CornerId, CornerId> closest_corners(const Mesh& m, FaceId a, FaceId b);

// ---- 5.4 add-handle-hermite: rings along a cubic Hermite curve, shapes interpolated ----
struct HermiteHandleParams {
  int segments = 10;
  double weight1 = 25.0;  // tangent length at A
  double weight2 = 25.0;  // at B (ignored when symmetric)
  bool symmetric = true;  // weight2 := weight1
  int extra_twists = 0;   // full turns of the correspondence
  double pinch = 1.0;
  double pinch_center = 0.5;
  double bubble = 1.0;  // the pinch exponent ("pinch width" in the original's panel)
  bool triangulate = false;
  double normal_twist = 0.0;
  // Faces pointing away from each other: the end tangents are bent by this angle
  // (degrees) toward bend_direction (default: see 5.4).
  double bend_angle = 60.0;
  std::optional<Vec3> bend_direction{};  // not a ParamSet field: the registry's bend-direction fills it
  bool scherk_collins = false;
  ScherkCollinsBandParams scherk{};
};
// The curve runs from C(A) with tangent weight1 N(A) to C(B) with tangent weight2 (-N(B)).
// Ring i is the polar interpolation of A's and B's shapes, centred on the curve point
// H(i/s), perpendicular to the tangent there, scaled by pinch_scale(t, pinch, center, bubble).
// Refuses (InvalidInput, mesh unchanged) a face that is not star-shaped about its centroid,
// besides the refusals of add_handle.
HandleResult add_handle_hermite(Mesh& m, CornerId a0, CornerId b0, const HermiteHandleParams& params = {});

// The handle's centre curve, exposed so that tests and previews can follow it.
struct HandleCurve {
  Vec3 c1, c2, t1, t2;  // end points and end tangents (already weighted)
  Vec3 point(double t) const;
  Vec3 tangent(double t) const;
};
// The curve add_handle_hermite would follow (after degree equalisation the centroids
// could move slightly: this uses the faces as they are).
HandleCurve hermite_curve(const Mesh& m, CornerId a0, CornerId b0, const HermiteHandleParams& params = {});

// ---- 5.5 add-handle-bezier: every corresponding vertex pair follows its own curve ----
struct BezierHandleParams {
  int segments = 10;
  double weight1 = 25.0;
  double weight2 = 25.0;
  double bend_angle = 60.0;  // as for the Hermite handle, when the faces point away from each other
};
// Requires equal degrees (InvalidInput otherwise). Ring point k at t is the cubic Hermite
// from P_k (tangent w1 N(A)) to Q_k (tangent w2 (-N(B))).
HandleResult add_handle_bezier(Mesh& m, CornerId a0, CornerId b0, const BezierHandleParams& params = {});

// ---- 2.9 Scherk-Collins holes on one band of quads (ring order) ----
// For i = init_skip, init_skip + skip + 1, ... < n/2, a linear handle of hole_segments
// between H[(i + twist) mod n] and H[(n - 1 - i + init_skip + twist) mod n] (closest corners).
// Requires an even number of quads; returns the number of handles made (each genus + 1).
int scherk_collins_band(Mesh& m, const std::vector<FaceId>& band, int twist, const ScherkCollinsBandParams& params);
// The faces the Scherk-Collins holes add to `bands` bands of n quads (operators.md 2.9
// with the counts of 5.2: 4 s_h - 2 a hole), for result-size estimates.
double scherk_collins_faces(int bands, uint32_t n, const ScherkCollinsBandParams& params);

// Each options struct's parameters, declared once (names, ranges, help; the defaults are
// the structs' own): the registry's parameters and the range checks of the functions above.
const ParamSet<ScherkCollinsBandParams>& scherk_collins_band_params();  // sc-pinch .. sc-segment-skip
const ParamSet<HandleParams>& handle_params();
const ParamSet<ClosestHandleParams>& closest_handle_params();
const ParamSet<HermiteHandleParams>& hermite_handle_params();  // all but bend-direction
const ParamSet<BezierHandleParams>& bezier_handle_params();

}  // namespace topmod
