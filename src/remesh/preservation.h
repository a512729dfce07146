#pragma once
// Preservation schemes (docs/operators.md section 4): remeshings that keep the face
// degrees (or vertex valences) of a mesh and refine around them.
//   3-preserving: loop-style, dual-hexagon-preserving
//   dual 3-preserving: dual-loop-style (root4, hexagon-preserving), dual-loop
//   4-preserving: checkerboard; dual 4-preserving: dual-checkerboard
//   5-preserving: pentagon-preserving; dual 5-preserving: dual-pentagon-preserving
// After Akleman, Srinivasan & Mandal, "Remeshing schemes for semi-regular tilings"
// (SMI 2005) and Loop, "Smooth subdivision surfaces based on triangles" (1987).
//
// Each function takes the mesh and returns the remeshed mesh (the input is not
// modified); any closed orientable mesh is accepted (2-gons, self-loops and
// multi-edges included), point-spheres pass through unchanged, a parameter out of
// range is an InvalidInput, texture coordinates are interpolated like positions.
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct LoopStyleParams {
  double length = 1.0;  // old vertices move to length*p + (1-length)*mean(adjacent midpoints)
};
// Splits every edge at its midpoint and cuts every corner: each face becomes its
// central midpoint n-gon plus n corner triangles. V' = V+E, E' = 4E, F' = F+2E;
// old vertices keep valence d, midpoints have valence 6.
//
//   p3 ---- m2 ---- p2        p3 ---- m2 ---- p2
//   |                |        |     /    \     |
//   m3              m1   ->   m3 --        -- m1
//   |                |        |     \    /     |
//   p0 ---- m0 ---- p1        p0 ---- m0 ---- p1
Mesh loop_style(const Mesh& m, const LoopStyleParams& p = {});

struct DualLoopStyleParams {
  double twist = 0.0;   // m_i = (1-twist) p_i + twist p_i+1 before the honeycomb mask
  double weight = 0.0;  // old vertices move to weight*mean(new neighbours) + (1-weight)*p
};
// dual-loop-style, also called root4 and hexagon-preserving: every face gets an
// inner copy (q points, honeycomb mask) joined to its own corners; the old edges are
// removed, so every old edge becomes the hexagon (p_i, q^g_j+1, q^g_j, p_i+1, q^f_i+1,
// q^f_i). V' = V+2E, E' = 4E, F' = F+E; the 2E new vertices have valence 3.
//
//   p3 -------- p2        p3 ---------- p2
//   |            |        |  \        /  |
//   |            |   ->   |   q3 -- q2   |     (old edges deleted: the quads
//   |            |        |   q0 -- q1   |      of both sides merge into hexagons)
//   p0 -------- p1        p0 /        \ p1
Mesh dual_loop_style(const Mesh& m, const DualLoopStyleParams& p = {});
// dual(loop(dual(M))): the combinatorics of dual-loop-style.
Mesh dual_loop(const Mesh& m);
// dual(dual-loop-style(dual(M))): the combinatorics of loop-style
// (V' = V+E, E' = 4E, F' = F+2E).
Mesh dual_hexagon_preserving(const Mesh& m, const DualLoopStyleParams& p = {});

struct CheckerboardParams {
  double thickness = 0.33;
};
// Insets every face (corner i moves by t(p_i-1 - p_i) + t(p_i+1 - p_i)), splits
// every edge at t|e| from each end and joins the pieces so that every old corner
// becomes a quad (v, s, inset, s') and every side of an old edge a quad
// (s, s', inset, inset'). V' = V+4E, E' = 9E, F' = F+4E; new vertices valence 4.
//
//   p3 --s----s-- p2        p3 --s----s-- p2
//   |              |        |    |    |    |
//   s              s        s -- i3 - i2 - s
//   |      f       |   ->   |    |    |    |       (two-colourable)
//   s              s        s -- i0 - i1 - s
//   |              |        |    |    |    |
//   p0 --s----s-- p1        p0 --s----s-- p1
Mesh checkerboard(const Mesh& m, const CheckerboardParams& p = {});
// dual(checkerboard(dual(M))): the same counts and histograms as checkerboard.
Mesh dual_checkerboard(const Mesh& m, const CheckerboardParams& p = {});

struct PentagonPreservingParams {
  double scale = 0.75;  // the inner copy of the midpoints is scaled about their centroid
};
// Splits every edge at its midpoint; every face gets an inner n-gon through its
// midpoints scaled by s, joined to the midpoints: n pentagons
// (m_i-1, v_i, m_i, q_i, q_i-1) around it. V' = V+3E, E' = 6E, F' = F+2E.
//
//   p3 ---- m2 ---- p2        p3 ---- m2 ---- p2
//   |                |        |       q2       |
//   m3              m1   ->   m3 - q3    q1 - m1
//   |                |        |       q0       |
//   p0 ---- m0 ---- p1        p0 ---- m0 ---- p1
Mesh pentagon_preserving(const Mesh& m, const PentagonPreservingParams& p = {});
// dual(pentagon-preserving(dual(M))): an n_f-gon per old face, a quad per old edge
// and 2E triangles; the 2E new vertices have valence 5. V' = V+2E, E' = 6E, F' = F+3E.
Mesh dual_pentagon_preserving(const Mesh& m, const PentagonPreservingParams& p = {});

// Each options struct's parameters, declared once (ops/params.h): the range checks of the
// functions above (a dual scheme checks with its base scheme's) and their registry
// entries come from them.
const ParamSet<LoopStyleParams>& loop_style_params();
const ParamSet<DualLoopStyleParams>& dual_loop_style_params();
const ParamSet<CheckerboardParams>& checkerboard_params();
const ParamSet<PentagonPreservingParams>& pentagon_preserving_params();

}  // namespace topmod
