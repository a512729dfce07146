#pragma once
// Subdivision schemes with vertex/edge/face points (operators.md 4.4, 4.11, 4.12, 4.22).
// Each returns a new mesh; the input is not changed. Per-corner texture coordinates are
// interpolated like the linear positions (so a textured mesh stays textured, seams
// included); faces made inside an old face keep its material. Point-spheres in the input
// are passed through unchanged (see scheme_registry.h).
#include "dlfl/mesh.h"

namespace topmod {

// Quad split of every face: edge midpoints, face centroids, no smoothing (4.11).
//
//     v3-------v2          v3----m2----v2
//     |         |          |     |     |
//     |    f    |    ->    m3----c-----m1     n-gon -> n quads (v_i, m_i, c, m_(i-1))
//     |         |          |     |     |
//     v0-------v1          v0----m0----v1
//
// V' = V+E+F, E' = 4E, F' = 2E (all quads). Any face degree.
Mesh linear_vertex_insertion(const Mesh& mesh);

// Catmull & Clark (1978): connectivity of linear_vertex_insertion; face point C(f),
// edge point (M_e + (C(f1)+C(f2))/2)/2, vertex point (Q + 2R + (d-3)P)/d (4.12).
Mesh catmull_clark(const Mesh& mesh);

// Loop (1987) (4.22). Every face keeps a central polygon of its edge midpoints and
// each corner becomes a triangle:
//
//          v2                    v2
//         /  \                  /  \ .
//        /    \                m2--m1         triangle -> 4 triangles;
//       /  f   \       ->     / \  / \        n-gon -> central n-gon + n triangles
//      v0------v1            v0--m0--v1
//
// V' = V+E, E' = 4E, F' = F+2E. Edge point 3/8(P1+P2) + 1/16(sum of the four far
// corners' positions pv(c), nx(nx(c)) of both sides); vertex (1-d*beta)p + beta*sum of
// neighbours, beta = (5/8 - (3/8 + cos(2pi/d)/4)^2)/d.
Mesh loop(const Mesh& mesh);

// "Pure sqrt3 remeshing" (4.4): a vertex at every face centroid, each old edge (a,b)
// between faces f, g replaced by the edge c_f - c_g, giving the triangles
// (c_f, a, c_g) and (c_g, b, c_f):
//
//        a                   a
//       /|\                 /|\ .
//      / | \               / c_f \          (old edges flipped to centroid-centroid
//   c_g  |  c_f    ->     c_g --- c_f         edges; old vertices stay in place)
//      \ | /               \     /
//       \|/                 \   /
//        b                    b
//
// V' = V+F, E' = 3E, F' = 2E (all triangles).
Mesh dual_vertex_truncation(const Mesh& mesh);

// Kobbelt (2000) sqrt3 subdivision: connectivity of dual_vertex_truncation, old vertices
// smoothed to (1-a_d)p + a_d*mean(neighbours), a_d = (4 - 2cos(2pi/d))/9.
Mesh sqrt3(const Mesh& mesh);

}  // namespace topmod
