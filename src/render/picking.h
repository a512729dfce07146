#pragma once
// Picking by a ray cast against the mesh: a bounding-volume hierarchy over the faces
// (median splits on the longest axis), each face tested as the fan of triangles the
// renderer draws. A hover pick on a 1M-face mesh costs microseconds, not a redraw.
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
  double t = 0;            // distance along the ray
  glm::dvec3 point{0.0};   // the hit point
  CornerId corner;         // corner of `face` whose vertex is nearest the hit point
  VertexId vertex;         // that corner's vertex
  EdgeId edge;             // the edge of `face` nearest the hit point
};

class PickBvh {
 public:
  PickBvh() = default;
  // Builds over the live faces of `mesh`; O(F log F).
  explicit PickBvh(const Mesh& mesh) { build(mesh); }
  void build(const Mesh& mesh);
  bool empty() const { return nodes_.empty(); }
  size_t face_count() const { return faces_.size(); }

  // The nearest face hit by the ray (either side), with its corner, vertex and edge.
  // `mesh` must be the mesh the hierarchy was built from, unchanged since.
  PickHit cast(const Mesh& mesh, const Ray& ray) const;

  // Every live face whose projected centroid lies inside the pixel rectangle and that
  // is the face seen there (not hidden behind another), for rectangle selection.
  std::vector<FaceId> faces_in_rect(const Mesh& mesh, const Camera& cam, double x0, double y0, double x1,
                                    double y1) const;

 private:
  struct Node {
    float lo[3], hi[3];
    uint32_t first;  // leaf: first index into faces_; inner: index of the left child (right = first + 1)
    uint32_t count;  // leaf: number of faces; 0 for an inner node
  };
  uint32_t build_range(uint32_t begin, uint32_t end, std::vector<float>& boxes, std::vector<float>& centers);
  std::vector<Node> nodes_;
  std::vector<uint32_t> faces_;  // face slots, ordered by leaf
};

// The ray's first hit on one face (triangulated as a fan from its first corner);
// returns the distance, or a negative number when it misses.
double intersect_face(const Mesh& mesh, FaceId f, const Ray& ray);

// Completes a hit on `face` at `point`: nearest corner, its vertex, nearest edge.
void resolve_pick_targets(const Mesh& mesh, PickHit& hit);

}  // namespace topmod
