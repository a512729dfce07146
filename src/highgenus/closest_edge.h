#pragma once
// The closest-edge method of multi-face-handle (docs/operators.md 5.11) in its two steps:
// choosing the pairs of edges to join, then joining them.
//
// A candidate is a pair of sides, a of faces[i] and b of faces[j] with i < j, whose edges span
// a near-planar quad that does not lie along the plane through the faces' centroids. The
// candidates are taken closest first (the distance of the edges' midpoints; ties by i, then
// j, then a's place in faces[i], then b's place in faces[j]), each one whose two edges are
// both still free:
//
//    f0 |   | f1   f2 |        a pair at distance 1 is taken before one at 2, and a pair
//       |   |         |        using an edge already taken is passed over
#include <vector>

#include "dlfl/mesh.h"
#include "highgenus/multi_face_handle.h"
#include "ops/registry.h"

namespace topmod {

struct EdgePair {
  CornerId a, b;    // a side of faces[i] and a side of faces[j], i < j
  double distance;  // between the midpoints of their edges
};

// The selected faces' centroids and their mean, which the quad test measures against.
struct ClosestEdgeFrame {
  Vec3 centre;
  std::vector<Vec3> centres;  // per selected face
};
ClosestEdgeFrame closest_edge_frame(const Mesh& m, const std::vector<FaceId>& faces);

// The midpoint of the edge of side c, as EdgePair::distance measures it.
Vec3 side_midpoint(const Mesh& m, CornerId c);

// Whether the edges of a (a side of faces[i]) and b (a side of faces[j]), i < j, make a
// candidate: the quad connect-sides would make (sampled at 1/4 and 3/4 of each edge, so that
// edges sharing a vertex still give a proper quad) bends by less than 5 degrees, and its
// normal is more than 5 degrees away from the normal of the plane through the frame's centre
// and both faces' centroids (when those three points span a plane).
bool spans_joining_quad(const Mesh& m, const ClosestEdgeFrame& frame, size_t i, CornerId a, size_t j, CornerId b);

// The pairs closest-edge joins, in the order it joins them (see the top of this file).
// Rather than sorting all candidates, it takes them in bands of distance (0, r], (r, 2r],
// ..., each found through a grid of cells r wide over the midpoints of the sides whose edges
// are still free: a band's candidates sorted and taken in order are exactly what the full
// sorted list would take there, since every candidate of an earlier band is closer. Reports
// progress through ctx (throwing Cancelled when asked to stop).
std::vector<EdgePair> closest_edge_pairs(const Mesh& m, const std::vector<FaceId>& faces,
                                         const OperatorContext& ctx = {});

// Joins the pairs in order by connect-sides with the check (so that neighbouring quads share
// their connecting edge), then deletes the new edges between coplanar faces. `pairs` as
// closest_edge_pairs returns them: no edge in two pairs. Reports progress through ctx.
MultiFaceHandleResult join_edge_pairs(Mesh& m, const std::vector<EdgePair>& pairs, const OperatorContext& ctx = {});

}  // namespace topmod
