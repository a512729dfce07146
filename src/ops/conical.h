#pragma once
// Conical (plane-cut) operators, docs/operators.md section 3: truncation of edges,
// vertices and faces by planes, the convex hull of the vertices and its polar-like dual.
//
// A cut by the plane (n, P0) removes the side n.(p - P0) > 0 and closes the wound
// with one face, the cap:
//
//        +  +                      cap
//       /____\   <- plane      _________
//      /      \               /         \        crossing edges split on the plane,
//     /        \      ->     /           \       joined across each face, then the
//    /__________\           /_____________\      positive side's edges deleted
//
// Vertices within a small tolerance of the plane (1e-9 of the plane point's scale) count
// as on it: they become cap corners themselves instead of having a new vertex put on top
// of them (the original splits such an edge anyway, leaving a zero-length edge).
#include <array>
#include <vector>

#include "dlfl/mesh.h"
#include "ops/registry.h"

namespace topmod {

struct PlaneCutResult {
  std::vector<FaceId> caps;            // faces all of whose corners lie on the plane
  std::vector<VertexId> cut_vertices;  // new vertices on the plane
  size_t removed_vertices = 0;
};

// peel (global): cuts every part of the mesh on the positive side.
PlaneCutResult peel(Mesh& m, const Vec3& normal, const Vec3& point);
// local-cut: only the region reachable from `seed` through edges with both ends on the
// positive side. The seed must lie on the positive side (InvalidInput otherwise).
PlaneCutResult local_cut(Mesh& m, const Vec3& normal, const Vec3& point, VertexId seed);

struct CutParams {
  double offset = 0.25;  // fraction along the edges
  bool global = false;   // peel the whole mesh instead of the seed's region
};
// The planes of all selected elements are computed first, then the cuts are made one
// after another. A selected element whose seed vertex an earlier cut removed (or moved
// off the positive side) is skipped; the result counts the cuts made.
struct CutResult {
  std::vector<FaceId> caps;
  size_t cuts = 0, skipped = 0;
};
// cut-edges: plane through the points at `offset` along the other edges at both ends,
// normal unit(N(f1) + N(f2)): a chamfer.
CutResult cut_edges(Mesh& m, const std::vector<EdgeId>& edges, const CutParams& p = {});
// cut-vertices: plane through the points at `offset` along the vertex's edges, normal N(v).
CutResult cut_vertices(Mesh& m, const std::vector<VertexId>& vertices, const CutParams& p = {});
// cut-faces: plane through the points at `offset` along the edges leaving the face,
// normal N(f): a slab parallel to the face is cut off.
CutResult cut_faces(Mesh& m, const std::vector<FaceId>& faces, const CutParams& p = {});

// Triangles (indices into `points`, counter-clockwise seen from outside) of the convex
// hull, by incremental construction with conflict lists (Clarkson & Shor 1989; the
// outside-set bookkeeping of Barber, Dobkin & Huhdanpaa 1996). Points within a relative
// 1e-10 of a hull plane count as inside it, so coplanar faces stay triangulated and
// interior or duplicate points are dropped. Fewer than 4 points, or all points on a
// plane or line, is an InvalidInput.
std::vector<std::array<uint32_t, 3>> convex_hull_triangles(const std::vector<Vec3>& points);
Mesh convex_hull_mesh(const std::vector<Vec3>& points);

// convex-hull: replaces the mesh by the hull of its vertex positions (triangles, genus 0).
void convex_hull(Mesh& m);
// dual-convex-hull: replaces the mesh by the polytope cut from a box by the tangent
// planes at the hull's vertices (normal: the vertex normal in the hull). The box is the
// vertices' bounding cube enlarged (doubled until no box corner survives, at most 30
// times), since planes through hull vertices on the bounding box would cut nothing.
void dual_convex_hull(Mesh& m);

// The parameters of the cuts, declared once (ops/params.h): the registry's parameters and
// the range check of the three cuts come from them.
const ParamSet<CutParams>& cut_params();

// Registers the operators above (category "Conical").
void register_conical_operators(Registry& reg);

}  // namespace topmod
