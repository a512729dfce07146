#pragma once
// The selection: which faces, edges, vertices and corners the user picked, in the order
// they were picked (extrusions act in selection order; insert-edge takes corner 1 then
// corner 2). It never lives inside the mesh; handles stay meaningful on a copy.
#include <string>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

enum class SelectionMode { Faces, Edges, Vertices, Corners };
const char* selection_mode_name(SelectionMode m);

struct Selection {
  SelectionMode mode = SelectionMode::Faces;
  std::vector<FaceId> faces;
  std::vector<EdgeId> edges;
  std::vector<VertexId> vertices;
  std::vector<CornerId> corners;

  bool empty() const { return faces.empty() && edges.empty() && vertices.empty() && corners.empty(); }
  size_t size() const { return faces.size() + edges.size() + vertices.size() + corners.size(); }
  void clear() { faces.clear(), edges.clear(), vertices.clear(), corners.clear(); }
  bool contains(FaceId f) const;
  bool contains(EdgeId e) const;
  bool contains(VertexId v) const;
  bool contains(CornerId c) const;
  // Adds when absent, removes when present (shift-click). Returns true when now selected.
  bool toggle(FaceId f);
  bool toggle(EdgeId e);
  bool toggle(VertexId v);
  bool toggle(CornerId c);
  void add(FaceId f) {
    if (!contains(f)) faces.push_back(f);
  }
  void add(EdgeId e) {
    if (!contains(e)) edges.push_back(e);
  }
  void add(VertexId v) {
    if (!contains(v)) vertices.push_back(v);
  }
  void add(CornerId c) {
    if (!contains(c)) corners.push_back(c);
  }
  // Drops handles that are dead in `mesh` (after an operation).
  void prune(const Mesh& mesh);
  bool operator==(const Selection&) const = default;
};

// ---- selection operations: each returns the new selection, in the current mode ----------

Selection select_all(const Mesh& m, const Selection& s);
Selection select_none(const Selection& s);
Selection select_inverse(const Mesh& m, const Selection& s);
// Faces: faces sharing an edge with a selected face; vertices: neighbours along edges;
// edges: edges sharing a vertex with a selected edge.
Selection select_grow(const Mesh& m, const Selection& s);
// The inverse of grow: drops the selected elements that touch an unselected one.
Selection select_shrink(const Mesh& m, const Selection& s);
// Every element of the components that hold a selected element.
Selection select_connected(const Mesh& m, const Selection& s);
// The edge loop through each selected edge: through every valence-4 vertex, on to the
// edge opposite in the rotation; stops at other valences.
Selection select_edge_loop(const Mesh& m, const Selection& s);
// The edge ring through each selected edge: across every quad, on to its opposite edge.
Selection select_edge_ring(const Mesh& m, const Selection& s);
// The quads the edge ring of each selected edge crosses (faces mode); from selected faces,
// the loop through each face and the next selected one across the edge they share (a face
// that shares an edge with neither the selected face before it nor the one after it: the
// loop across its first edge).
Selection select_face_loop(const Mesh& m, const Selection& s);
// Faces whose area is within 1% of a selected face's.
Selection select_similar_area(const Mesh& m, const Selection& s);
// Faces of a material (its colour, when painted) that a selected face has.
Selection select_same_material(const Mesh& m, const Selection& s);
// Faces of a degree, vertices of a valence, edges of a length (within 1%) that a
// selected element has.
Selection select_similar(const Mesh& m, const Selection& s);
// Faces at even distance (across edges) from the first selected face (or the first
// face): a checkerboard on a quad grid.
Selection select_checkerboard(const Mesh& m, const Selection& s);

// The selection converted to another kind, in the order of the elements it came from
// (the mode switch of the modeler, and the Selection menu's conversions):
//   faces    -> their edges, vertices or corners;
//   edges    -> their two vertices, the faces on either side, the corners starting a side;
//   vertices -> the edges and faces around them, their corners;
//   corners  -> their vertices, the edges they start, their faces.
// Each element comes once. O(size of the selection and of what it touches).
Selection convert_selection(const Mesh& m, const Selection& s, SelectionMode to);

// The edge loop and ring of one edge (used above, and by tests).
std::vector<EdgeId> edge_loop(const Mesh& m, EdgeId e);
std::vector<EdgeId> edge_ring(const Mesh& m, EdgeId e);

}  // namespace topmod
