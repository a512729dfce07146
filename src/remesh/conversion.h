#pragma once
// Conversion schemes (docs/operators.md section 4): whole-mesh remeshings that turn
// any closed mesh into one whose faces (or vertices) all have one degree.
//   3-conversion: double-stellate, 1264 (12.6.4); dual 3-conversion: dual-1264
//   4-conversion: stellate-edge-removal
//   5-conversion: pentagonalization, cubic-pentagonalization;
//   dual 5-conversion: dual-pentagonalization
// After Akleman, Srinivasan & Mandal, "Remeshing schemes for semi-regular
// tilings" (SMI 2005), and Akleman & Srinivasan, "Honeycomb subdivision" (2002).
//
// Each function takes the mesh and returns the remeshed mesh; the input is not
// modified. Any closed orientable mesh is accepted, including 2-gons, self-loops and
// multi-edges; point-spheres are passed through unchanged. A parameter outside its
// range is an InvalidInput. Per-corner texture coordinates are interpolated like the
// positions; per-face materials go to the faces made from each old face.
#include "dlfl/mesh.h"
#include "ops/registry.h"

namespace topmod {

struct DoubleStellateParams {
  double offset = 0.0;  // first-level apexes move by offset times the face's mean corner normal
};
// Stellates every face, then every triangle of the result, then lifts the
// first-level apexes. V' = V+F+2E, E' = 9E, F' = 6E, all triangles.
//
//   p3 ------ p2        p3 ------ p2
//   |          |        | \  d  / |
//   |          |   ->   |d  c_f  d|     each fan triangle (c_f, p_i, p_i+1)
//   |          |        | /  d  \ |     is stellated again from its centroid d
//   p0 ------ p1        p0 ------ p1
Mesh double_stellate(const Mesh& m, const DoubleStellateParams& p = {});

struct TwelveSixFourParams {
  double scale = 0.7;  // the dual-1264 face copies are scaled by |scale| about their centroid
};
// dual-1264: every face becomes a 2n-gon through its edge third-points (scaled about
// the centroid), every edge a quad, every vertex a 2d-gon. V' = 4E, E' = 6E,
// F' = F+E+V, every vertex of valence 3.
//
//   p3 -------- p2          . b3  a3 .
//   |            |        a0 +------+ b2      face copy (a0 b0 a1 b1 ...),
//   |     f      |   ->      |      |         a quad between the copies of
//   |            |        b0 +------+ a2      the two sides of each edge,
//   p0 -------- p1          . a1  b1 .        a 2d-gon around each old vertex
Mesh dual_twelve_six_four(const Mesh& m, const TwelveSixFourParams& p = {});
// 1264 ("12.6.4") = dual(dual-1264(dual(M))): a triangle mesh with V' = V+E+F,
// E' = 6E, F' = 4E; old vertices valence 2d, edge vertices 4, face vertices 2n.
Mesh twelve_six_four(const Mesh& m, const TwelveSixFourParams& p = {});

// Stellates every face from its centroid and deletes every old edge: each old edge
// (a,b) between faces f and g becomes the quad (c_f, a, c_g, b).
// V' = V+F, E' = 2E, F' = E; old vertices keep valence d, centroids valence n.
//
//        a                      a
//      / | \                  /   \      the edge a-b is replaced by
//   c_g  |  c_f     ->     c_g     c_f   the quad (c_f, a, c_g, b):
//      \ | /                  \   /      only the spokes remain
//        b                      b
Mesh stellate_edge_removal(const Mesh& m);

struct PentagonalizationParams {
  double offset = 0.0;  // every spoke point moves this fraction toward its face centroid
};
// Trisects every edge and fans every face from its centroid to the first trisection
// point of each of its edges: face f becomes n_f pentagons
// (c_f, t_i1, t_i2, v_i+1, t_(i+1)1). V' = V+2E+F, E' = 5E, F' = 2E, all pentagons.
//
//   v3 -- f -- e -- v2        v3 -- f -- e -- v2
//   |               |         |          |      |
//   g               d         g ------ c_f      d     the spokes run from c_f to
//   |               |   ->    |        /  `---- c     the first trisection point
//   h               c         h       /         |     of each edge (a, c, e, g):
//   |               |         |      /          |     a pinwheel of n pentagons
//   v0 -- a -- b -- v1        v0 -- a -- b ---- v1
Mesh pentagonalization(const Mesh& m, const PentagonalizationParams& p = {});
// pentagonalization followed by two accurate duals: the same combinatorics, smoother geometry.
Mesh cubic_pentagonalization(const Mesh& m, const PentagonalizationParams& p = {});
// dual(pentagonalization(dual(M))): every vertex valence 5; an n_f-gon per old face,
// a d_v-gon per old vertex and 2E triangles. V' = 2E, E' = 5E, F' = V+F+2E.
Mesh dual_pentagonalization(const Mesh& m, const PentagonalizationParams& p = {});

// Each options struct's parameters, declared once (ops/params.h): the range checks of the
// functions above (a composed scheme checks with its base scheme's) and their registry
// entries come from them.
const ParamSet<DoubleStellateParams>& double_stellate_params();
const ParamSet<TwelveSixFourParams>& twelve_six_four_params();
const ParamSet<PentagonalizationParams>& pentagonalization_params();

// Registers the schemes of conversion.h, preservation.h and misc_schemes.h
// (category "Remeshing"), each with a `levels` parameter that repeats it.
void register_remesh_conversion_operators(Registry& reg);

}  // namespace topmod
