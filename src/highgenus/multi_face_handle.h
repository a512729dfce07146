#pragma once
// multi-face-handle (docs/operators.md 5.11): one junction joining three or more faces.
//
// convex-hull: the selected faces' points, pushed out along their normals and scaled, span a
// convex hull; the hull is added to the mesh (through the four core operators) and every
// selected face is bridged to the hull face that lies opposite it:
//
//        f0                            f0
//        ||                            ||                  k bridged faces on one
//    f2 =  = f1      ->      f2 ====[ hull ]==== f1        component: genus + (k - 1);
//     (faces pointing                                      faces on several components:
//      at a common centre)                                 they fuse into one
//
// closest-edge: no new vertices. Pairs of edges of different selected faces that would span
// a near-planar quad are joined by connect-sides, closest pairs first, so that the faces'
// edges are linked by quads into one junction:
//
//    f0 |      | f1            f0 |______| f1       (a quad between the two nearest
//       |      |       ->         |      |           edges that face each other)
#include <vector>

#include "dlfl/mesh.h"
#include "ops/params.h"
#include "ops/registry.h"

namespace topmod {

enum class MultiFaceHandleMethod { ConvexHull, ClosestEdge };

struct MultiFaceHandleParams {
  MultiFaceHandleMethod method = MultiFaceHandleMethod::ConvexHull;
  // convex-hull only:
  double scale = 1.0;             // s: the hull points are scaled about their mean by |s|
  double extrude_distance = 0.5;  // d: each face's points move by d N(f) first
  bool use_max_offsets = false;   // instead of d, each face's largest offset (see max_offset)
};

struct MultiFaceHandleResult {
  std::vector<FaceId> faces;       // the new tube quads (convex-hull) or connecting quads (closest-edge)
  std::vector<FaceId> hull_faces;  // convex-hull: the hull faces no selected face was bridged to
  std::vector<FaceId> unpaired;    // convex-hull: selected faces with no hull face opposite them (left as they were)
  std::vector<EdgeId> edges;       // closest-edge: the new edges that remain
  size_t connections = 0;          // bridges (convex-hull) or connected edge pairs (closest-edge)
};

// `faces`: at least 3 distinct faces of m. Throws InvalidInput, leaving m unchanged, for fewer
// faces, a face listed twice, a face that does not exist, is an isolated vertex or has no
// normal, a parameter out of range, points without a solid hull (all on a plane, say), no
// selected face opposite a hull face (convex-hull), or no pair of edges to join (closest-edge).
// closest-edge reports progress through ctx and stops (Cancelled, m unchanged) when asked.
MultiFaceHandleResult multi_face_handle(Mesh& m, const std::vector<FaceId>& faces,
                                        const MultiFaceHandleParams& params = {}, const OperatorContext& ctx = {});

// The parameters of multi-face-handle, declared once (the defaults are the struct's); the
// faces are the function's own argument.
const ParamSet<MultiFaceHandleParams>& multi_face_handle_params();

// The points whose hull the convex-hull method builds: each selected face's corner positions
// moved by d_i N(f_i), duplicates within squared distance 1e-4 dropped, then scaled about
// their mean by |scale|. Checks its input as multi_face_handle does.
std::vector<Vec3> multi_face_hull_points(const Mesh& m, const std::vector<FaceId>& faces,
                                         const MultiFaceHandleParams& params = {});

// The largest offset of faces[i] along its normal before one of its moving vertices crosses
// a plane through an edge of another selected face that contains that face's normal (the side
// walls of the other faces' extrusions). Crossings within 1e-9 of the start (a vertex already
// on such a plane, e.g. on a shared edge) do not count. `fallback` when no plane is crossed.
double max_offset(const Mesh& m, const std::vector<FaceId>& faces, size_t i, double fallback);

}  // namespace topmod
