#pragma once
// Basic editing operators (docs/operators.md 1.5-1.17): collapse and subdivide edges,
// splice corners, connect edges, clean-ups of 2-gons and valence-2 vertices, face
// subdivision, face reordering, orientation reversal, and the geometric passes
// (planarize, spheralize, smooth, transform).
//
// Connectivity changes go through the four core operators only (reverse-orientation
// rebuilds through the validating corner builder). Every function checks its input
// first and throws InvalidInput, naming the element or parameter, before it touches
// the mesh.
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "ops/registry.h"

namespace topmod {

// ---- 1.5 collapse-edge ---------------------------------------------------------------
//
//     q                  q                 e = (v1, v2) shrinks to one vertex at its
//     | \                |                 midpoint; the edges of v2 are re-hung on v1.
//     |  \               |                 A triangle next to e becomes a 2-gon and is
//    v1 -e- v2   ->     v1 -- x            removed (one of its two edges deleted).
//     |  /  \            |  /
//     | /    x           | /
//     r                  r
//
// V-1, E-1 (plus E-1, F-1 per removed 2-gon). A self-loop is simply deleted.
struct CollapseEdgeResult {
  VertexId vertex;  // the surviving vertex (edge_vertex(e, 0)), now at the midpoint
  int removed_2gons = 0;
};
// Why the edge cannot be collapsed, or empty when it can.
std::string why_not_collapse_edge(const Mesh& m, EdgeId e);
bool can_collapse_edge(const Mesh& m, EdgeId e);
CollapseEdgeResult collapse_edge(Mesh& m, EdgeId e);

// ---- 1.6 subdivide-edge ---------------------------------------------------------------
//
//     u ------------ v     ->     u ---- w1 ---- w2 ---- v     (n = 3)
//
struct SubdivideEdgeParams {
  int pieces = 2;  // n
};
// The new vertices of every edge, each list ordered from edge_vertex(e, 0). V+n-1, E+n-1 per edge.
std::vector<std::vector<VertexId>> subdivide_edges(Mesh& m, const std::vector<EdgeId>& edges,
                                                   const SubdivideEdgeParams& p = {});

// ---- 1.7 splice-corners ---------------------------------------------------------------
//
//   different faces:  f1 (.. c1 ..)  f2 (.. c2 ..)  ->  one face, vt(c1) = vt(c2)
//                     V-1, F-1, E same: a handle (or two components fused)
//   same face:        f (.. c1 .. c2 ..)           ->  two faces pinched at one vertex
//                     V-1, F+1
//
struct SpliceCornersResult {
  VertexId vertex;  // the identified vertex (vertex(c1)), at the midpoint
  bool same_face = false;
};
std::string why_not_splice_corners(const Mesh& m, CornerId c1, CornerId c2);
SpliceCornersResult splice_corners(Mesh& m, CornerId c1, CornerId c2);

// ---- 1.8 connect-edges ---------------------------------------------------------------
//
//    a1 --s1--> b1            a1 ------ b1
//                      ->      |  quad  |       sides in different faces: E+2, F same
//    b2 <--s2-- a2            b2 ------ a2      (genus +1 on one component)
//
// s1 is the side started by corner c1 (vt c1 -> vt nx c1), s2 by c2.
struct ConnectEdgesResult {
  EdgeId first, second;  // join(c1, nx c2) and join(nx c1, c2)
};
std::string why_not_connect_edges(const Mesh& m, CornerId c1, CornerId c2);
ConnectEdgesResult connect_edges(Mesh& m, CornerId c1, CornerId c2);

// ---- 1.9 cleanup-2gons ---------------------------------------------------------------
//     a ==== b  (2-gon)   ->   a ---- b      each removal E-1, F-1
// Returns the number of 2-gons removed.
size_t cleanup_2gons(Mesh& m);

// ---- 1.10 remove-valence2-vertices -------------------------------------------------------
//     p ---- v ---- q     ->     p ---------- q      V-1, E-1 per vertex
// Vertices whose two neighbours coincide (a 2-gon spike) are left alone. Vertices are
// collected first, then processed one after another (a chain p - v - w - q becomes p - q).
// Returns the number of vertices removed.
size_t remove_valence2_vertices(Mesh& m);

// ---- 1.11 split-valence2-vertices ---------------------------------------------------------
//     a ---- v ---- b     ->     a ---- v - w ---- b      V+1, E+1 per vertex
// v slides toward a, the new w toward b.
struct SplitValence2Params {
  double offset = -0.1;  // > 0: absolute distance; <= 0: 0.1 of each edge's length
};
std::vector<VertexId> split_valence2_vertices(Mesh& m, const SplitValence2Params& p = {});

// ---- 1.15 subdivide-face / triangulate-face -------------------------------------------------
//
//    v3 ------- v2        v3 -- m2 -- v2        v3 ------- v2
//    |           |        |     |      |        | \     /  |
//    |           |   ->   m3 -- c --- m1   or   |    c     |
//    |           |        |     |      |        | /     \  |
//    v0 ------- v1        v0 -- m0 -- v1        v0 ------- v1
//                         quads: V+n+1, E+2n,    triangles: V+1, E+n,
//                         F+n-1 (shared edges     F+n-1
//                         split once)
struct SubdivideFaceParams {
  bool use_quads = true;
};
struct SubdivideFaceResult {
  std::vector<VertexId> centers;      // one per face, at its centroid
  std::vector<VertexId> edge_points;  // quads only: the edge midpoints
  std::vector<FaceId> faces;          // the new faces
};
// Faces with fewer than 3 corners are refused.
SubdivideFaceResult subdivide_faces(Mesh& m, const std::vector<FaceId>& faces, const SubdivideFaceParams& p = {});

// ---- 1.16 reorder-face -------------------------------------------------------------------
// Makes c the first corner of its face (no connectivity change).
void reorder_face(Mesh& m, CornerId c);

// ---- 1.17 reverse-orientation ----------------------------------------------------------------
// Reverses every face's corner order (every edge's two sides swap); positions unchanged,
// stored corner normals negated. Rebuilt through build_corner_mesh: vertex and face
// numbers are kept when the mesh is compact (it is compacted otherwise), every face
// still starts at the corner of the same vertex; corner and edge numbers change.
void reverse_orientation(Mesh& m);

// ---- 1.12-1.14 geometry only -------------------------------------------------------------
// Moves vertices toward their faces' planes (frozen before the pass): 100 damped steps.
void planarize(Mesh& m);

struct SpheralizeParams {
  double radius = 1.0;
};
// p <- c + radius * unit(p - c), c the mean of all vertex positions.
void spheralize(Mesh& m, const SpheralizeParams& p = {});

// One tangential relaxation pass toward the mean of the adjacent face centroids.
void smooth(Mesh& m);

struct TransformParams {
  Vec3 translate{0, 0, 0};
  Vec3 rotate_degrees{0, 0, 0};  // about x, then y, then z, through the centroid
  Vec3 scale{1, 1, 1};           // about the centroid
};
// Moves the selection (the given vertices plus the vertices of the given faces; the
// whole mesh when both are empty): p <- c + R(S(p - c)) + t, c the selection's centroid.
void transform(Mesh& m, const std::vector<VertexId>& vertices, const std::vector<FaceId>& faces,
               const TransformParams& p);

// Each options struct's parameters, declared once (ops/params.h): the registry's parameters
// and the range check of every function above come from these.
const ParamSet<SubdivideEdgeParams>& subdivide_edge_params();
const ParamSet<SplitValence2Params>& split_valence2_params();
const ParamSet<SubdivideFaceParams>& subdivide_face_params();
const ParamSet<SpheralizeParams>& spheralize_params();
const ParamSet<TransformParams>& transform_params();

// Registers the operators above (category "Basics").
void register_basic_operators(Registry& reg);

}  // namespace topmod
