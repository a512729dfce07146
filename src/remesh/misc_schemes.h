#pragma once
// Miscellaneous stellation schemes of the remeshing catalogue (docs/operators.md
// 4.6 variant and 4.29): double-stellate-misc and fractal.
//
// Each function takes the mesh and returns the remeshed mesh (the input is not
// modified); any closed orientable mesh is accepted (2-gons, self-loops and
// multi-edges included), point-spheres pass through unchanged, a parameter out of
// range is an InvalidInput, texture coordinates are interpolated like positions.
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct DoubleStellateMiscParams {
  double height = 0.0;  // first-level apexes at C(f) + height N(f)
  double curve = 0.0;   // second-level apexes at C(t) + curve N(t)
};
// Stellates every face (offset height), stellates every triangle of the result
// (offset curve), then deletes every edge of the first stellation (old edges and
// spokes): a quad mesh. Each old edge becomes (d_i, p_i, d_j, p_i+1) and each
// spoke (c_f, p_i) the quad (d_i, c_f, d_i-1, p_i). V' = V+F+2E, E' = 6E, F' = 3E.
//
//   p3 ------ p2        p3 ------ p2
//   |          |        |  `d  d' |
//   |          |   ->   | d  c_f  d|    (d: apex of each fan triangle, joined to
//   |          |        |  ,d  d. |     c_f and to the triangle's two old vertices)
//   p0 ------ p1        p0 ------ p1
Mesh double_stellate_misc(const Mesh& m, const DoubleStellateMiscParams& p = {});

struct FractalParams {
  double multiplier = 1.0;  // scales the apex height
};
// Splits every edge at its midpoint, cuts every corner and fans the central midpoint
// n-gon of every face from an apex raised by
// h = multiplier * sqrt(max(0, l2^2 - l1^2)) along the face's mean corner normal
// (l1 = |m_0 - x|/2 with x the corner n steps after m_0 in the split 2n-gon,
// l2 = |m_0 - m_1|). V' = V+E+F, E' = 6E, F' = 4E, all triangles.
//
//   p3 ---- m2 ---- p2        p3 ---- m2 ---- p2
//   |                |        |     / |  \     |
//   m3              m1   ->   m3 -- apex -- m1
//   |                |        |     \ |  /     |
//   p0 ---- m0 ---- p1        p0 ---- m0 ---- p1
Mesh fractal(const Mesh& m, const FractalParams& p = {});

// Each options struct's parameters, declared once (ops/params.h): the range checks of the
// functions above and their registry entries come from them.
const ParamSet<DoubleStellateMiscParams>& double_stellate_misc_params();
const ParamSet<FractalParams>& fractal_params();

}  // namespace topmod
