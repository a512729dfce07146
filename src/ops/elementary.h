#pragma once
// The elementary topological actions of docs/operators.md section 0.4, composed only
// of the four core operators. Every constructive operator (extrusions, handles,
// wireframes, ...) is built from these.
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

// A sheet S(p0..p(n-1)): two faces over n new vertices sharing n edges.
//
//     p0 ---- p1            front (p0 p1 .. p(n-1)), normal by the right-hand rule
//     |        |            back  (p0 p(n-1) .. p1), first corner at p0
//     p3 ---- p2
struct SheetResult {
  FaceId front, back;
  std::vector<VertexId> vertices;       // p0 .. p(n-1)
  std::vector<CornerId> front_corners;  // corner of p_i in the front face
  std::vector<CornerId> back_corners;   // corner of p_i in the back face
};
// n >= 2 points.
SheetResult make_sheet(Mesh& m, const std::vector<Vec3>& points);

// Splits edge e with a new vertex at p: both sides gain a corner at it.
//
//     u ---------- v     ->     u ---- w ---- v
//
// New corners take the average of the attributes of the corners they stand between.
// The corners that started e's two sides are freed (a corner's side is fixed for its
// life, and e is gone): first_side / second_side are the corners that now stand in
// their places (at u in the first side's face, at v in the second side's face).
struct SplitEdgeResult {
  VertexId vertex;
  EdgeId first, second;  // u-w and w-v, u = edge_vertex(e, 0) of the old edge
  CornerId first_side, second_side;
};
SplitEdgeResult split_edge(Mesh& m, EdgeId e, const Vec3& p);

// Replaces faces A (containing a0) and B (containing b0) by a ring of quads
// Q_k = (a_k, a_k+1, b_k+1, b_k) with a_k = next^k(a0), b_k = prev^k(b0); with
// `triangulate`, each quad is split by the diagonal a_k+1 - b_k. If the degrees differ,
// the smaller face is first equalised by splitting its longest edges (not shared with
// the other face) at their midpoints. E += n (2n), F += n - 2 (2n - 2). A handle when A
// and B lie on one component; otherwise the components fuse.
//
//      A: a0 a1 .. a(n-1)           a1 ---- a0            (one quad per pair of
//                            ->     |        |              matched edges)
//      B: b0 b1 .. b(n-1)           b1 ---- b0
//
// Throws InvalidInput when A == B or when the degrees cannot be equalised.
struct BridgeResult {
  std::vector<FaceId> faces;  // the new quads (or triangles), in k order
  std::vector<EdgeId> edges;  // the connecting edges a_k - b_k
};
BridgeResult bridge(Mesh& m, CornerId a0, CornerId b0, bool triangulate = false);

// Makes the degrees of the faces of a and b equal by splitting, at its midpoint, the
// longest edge of the smaller face not shared with the other (ties: the first met
// walking from the face's given corner). Returns false when it cannot. `a` and `b` are
// updated when the edge they start is split (see split_edge).
bool equalize_degrees(Mesh& m, CornerId& a, CornerId& b);

// connect-sides: join(c1, next(c2)) then join(next(c1), c2). With `check`, a join whose
// corners are already adjacent in their face is skipped.
struct ConnectSidesResult {
  EdgeId first, second;  // either may be invalid when skipped by the check
};
ConnectSidesResult connect_sides(Mesh& m, CornerId c1, CornerId c2, bool check = false);

// corner-cut: for every corner c at v, join(prev(c), next(c)). Returns the new edges.
std::vector<EdgeId> corner_cut(Mesh& m, VertexId v);

// Cuts face f into triangles (apex, p_i, p_i+1) around a new vertex at `apex`.
struct FanResult {
  VertexId apex;
  std::vector<FaceId> faces;
};
FanResult fan(Mesh& m, FaceId f, const Vec3& apex);

}  // namespace topmod
