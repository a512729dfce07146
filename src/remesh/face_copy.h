#pragma once
// The Doo-Sabin family: schemes that copy every face inward and reconnect the copies
// (operators.md 4 "face-copy scheme", 4.8, 4.14-4.16, 4.30-4.32).
//
//    +-----------+          +-----------+
//    |           |          | q3 --- q2 |       every face f -> a shrunk copy (face face)
//    |     f     |    ->    | |   f'  | |       every edge   -> a quad between the copies
//    |           |          | q0 --- q1 |       every vertex -> a face of its corner points
//    +-----------+          +-----------+
//
// Face-copy counts: V' = 2E, E' = 4E, F' = F+E+V, every new vertex of valence 4.
// Each returns a new mesh; the input is unchanged. Texture coordinates of a new point
// are combined with the same weights as its position, within its old face; face faces
// keep their face's material, edge and vertex faces take an adjacent face's.
// Point-spheres are passed through unchanged (see scheme_registry.h).
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct DooSabinParams {
  // Skip the joins that would make 2-gons (at old 2-gons and valence-2 vertices): those
  // faces' two edges become one.
  bool check = true;
};
// Doo & Sabin (1978): q_i = sum_j w_ij p_j, w_ii = 1/4 + 5/(4n),
// w_ij = (3 + 2cos(2pi(i-j)/n))/(4n). Faces of one corner are refused.
Mesh doo_sabin(const Mesh& mesh, const DooSabinParams& params = {});

struct CornerCuttingParams {
  double alpha = 9.0 / 16.0;
};
// w_ii = alpha, w_ij = (1-alpha)(3 + 2cos(2pi(i-j)/n))/(3n-5). Needs faces of >= 3 corners.
Mesh corner_cutting(const Mesh& mesh, const CornerCuttingParams& params = {});

struct ModifiedCornerCuttingParams {
  double thickness = 0.25;
};
// The new point of corner i lies inside the face at distance t/2 from both edges of the
// corner (4.16). Needs faces of >= 3 corners.
Mesh modified_corner_cutting(const Mesh& mesh, const ModifiedCornerCuttingParams& params = {});

// Honeycomb (4.8): face copies through weighted edge midpoints, joined across each old
// edge by a single edge (no quads), so every vertex becomes a 2d_v-gon:
// V' = 2E, E' = 3E, F' = F+V, every new vertex of valence 3. Faces of one corner are refused.
Mesh honeycomb(const Mesh& mesh);

// Split every edge at its midpoint, then doo_sabin with check (4.30):
// V' = 4E, E' = 7E, F' = F+V+2E.
Mesh doo_sabin_bc(const Mesh& mesh);

struct DooSabinBcNewParams {
  double scale = 1.0;
  double length = 1.0;
};
// Experimental scheme of 4.31. Every old face gets an inner 2n-gon (the Doo-Sabin points
// of the edge-split face scaled by |scale| about their centroid); every old edge (a,b)
// becomes two pentagons (r_m^f, r_a^f, a, r_a^g, r_m^g) and (b, r_b^f, r_m^f, r_m^g, r_b^g);
// old vertices move to length*p + (1-length)*mean(their new neighbours).
// V' = V+4E, E' = 7E, F' = F+2E.
Mesh doo_sabin_bc_new(const Mesh& mesh, const DooSabinBcNewParams& params = {});

struct DomeParams {
  double height = 1.0;
  double scale = 1.0;
};
// Split every edge into 4, then a chain of 7 Doo-Sabin extrusions on every face (4.32):
// V' = V+59E, E' = 116E, F' = F+56E (56E quads and one 4n_f-gon cap per face).
Mesh dome(const Mesh& mesh, const DomeParams& params = {});

// Each options struct's parameters, declared once (ops/params.h): the range checks of the
// functions above and their registry entries come from them.
const ParamSet<DooSabinParams>& doo_sabin_params();
const ParamSet<CornerCuttingParams>& corner_cutting_params();
const ParamSet<ModifiedCornerCuttingParams>& modified_corner_cutting_params();
const ParamSet<DooSabinBcNewParams>& doo_sabin_bc_new_params();
const ParamSet<DomeParams>& dome_params();

}  // namespace topmod
