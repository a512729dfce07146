#pragma once
// Picking by a ray cast against the mesh: a bounding-volume hierarchy over the faces
// (median splits on the longest axis), each face tested as the triangles the renderer
// draws for it (the fan from its first corner, or ear clipping for a concave face,
// dlfl/geometry.h). A hover pick on a 1M-face mesh costs microseconds, not a redraw.
//
// From the hit face and point come the other pick targets: the face's corner whose
// vertex is nearest the hit point (a *corner*: what insert-edge and handles take), the
// nearest of the face's edges, and that corner's vertex.
#include <cstdint>
#include <vector>

#include "dlfl/mesh.h"
#include "render/camera.h"

namespace topmod {

struct PickHit {
  bool hit = false;
  FaceId face;
  double t = 0;           // distance along the ray
  glm::dvec3 point{0.0};  // the hit point
  CornerId corner;        // corner of `face` whose vertex is nearest the hit point
  VertexId vertex;        // that corner's vertex
  EdgeId edge;            // the edge of `face` nearest the hit point
};

// After an edit the hierarchy is refitted rather than rebuilt: refit() takes the faces
// the edit touched (MeshDrawData::touched_faces() finds them), recomputes the boxes of
// the leaves holding them and of those leaves' ancestors, drops dead faces from their
// leaves and puts new faces (and faces that moved far from their leaf) in an overflow
// list tested one by one. Only when the overflow or the dropped faces grow past a
// fraction of the hierarchy is it rebuilt, so an edit costs about what it touched and
// a rebuild's O(F log F) is spread over that many edited faces.
class PickBvh {
 public:
  PickBvh() = default;
  // Builds over the live faces of `mesh`; O(F log F).
  explicit PickBvh(const Mesh& mesh) { build(mesh); }
  void build(const Mesh& mesh);
  // Brings the hierarchy in line with `mesh`, which differs from the mesh it last saw
  // only in the face slots listed in `touched` (any order, repeats allowed): faces
  // that were created, deleted, reshaped (corners added or removed) or moved (a vertex
  // position changed). Returns true when it chose to rebuild instead.
  bool refit(const Mesh& mesh, const std::vector<uint32_t>& touched);
  bool empty() const { return nodes_.empty() && overflow_.empty(); }
  // Live faces held (in the tree or the overflow list).
  size_t face_count() const { return tree_faces_ - removed_ + overflow_.size(); }
  size_t overflow_count() const { return overflow_.size(); }

  // The nearest face hit by the ray (either side), with its corner, vertex and edge.
  // `mesh` must be the mesh the hierarchy was built from or last refitted to.
  PickHit cast(const Mesh& mesh, const Ray& ray) const;

  // Every live face whose projected centroid lies inside the pixel rectangle and that
  // is the face seen there (not hidden behind another), for rectangle selection.
  std::vector<FaceId> faces_in_rect(const Mesh& mesh, const Camera& cam, double x0, double y0, double x1,
                                    double y1) const;

  // Checks the invariants (every box holds its children or faces, every live face with
  // area is held exactly once, nothing dead is held); for tests.
  bool consistent(const Mesh& mesh) const;

 private:
  struct Node {
    float lo[3], hi[3];  // empty (lo > hi) once every face below is gone
    uint32_t first;      // leaf: first index into faces_; inner: index of the left child (right = first + 1)
    uint32_t count;      // leaf: number of faces; 0 for an inner node
  };
  struct Loose {  // a face in the overflow list
    uint32_t face;
    float lo[3], hi[3];
  };
  static constexpr uint32_t kNowhere = 0xffffffffu;  // where_: not held
  static constexpr uint32_t kLoose = 0x80000000u;    // where_: overflow index | kLoose
  static constexpr uint32_t kRemoved = 0xffffffffu;  // faces_: a dropped face
  uint32_t build_range(uint32_t begin, uint32_t end, std::vector<float>& boxes, std::vector<float>& centers);
  void refit_leaf(const Mesh& mesh, uint32_t leaf);
  bool union_children(uint32_t node);  // true when the node's box changed
  std::vector<Node> nodes_;
  std::vector<uint32_t> parent_;  // per node; kNowhere for the root
  std::vector<uint32_t> faces_;   // face slots, ordered by leaf; kRemoved for a dropped one
  std::vector<uint32_t> where_;   // per face slot: its leaf node, kLoose | overflow index, or kNowhere
  std::vector<Loose> overflow_;
  size_t tree_faces_ = 0;  // faces_ entries at the last build
  size_t removed_ = 0;     // of those, dropped since
};

// The ray's first hit on one face (triangulated as the renderer draws it); returns the
// distance, or a negative number when it misses.
double intersect_face(const Mesh& mesh, FaceId f, const Ray& ray);

// Completes a hit on `face` at `point`: nearest corner, its vertex, nearest edge.
void resolve_pick_targets(const Mesh& mesh, PickHit& hit);

}  // namespace topmod
