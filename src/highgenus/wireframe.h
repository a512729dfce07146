#pragma once
// wireframe, wireframe2 and columns (docs/operators.md 5.7-5.9): every edge becomes a
// beam (or a round strut), every face an opening.
//
//     +-------+            +=======+        the face-copy mesh (modified corner cutting),
//     |       |            ||     ||        then a shell inside it, then a tunnel through
//     |   f   |     ->     ||  o  ||        every face face: four quads a beam and two
//     |       |            ||     ||        d_v-gons a node
//     +-------+            +=======+
//
// A closed connected input of genus g gives genus E - V + 1 = F + 2g - 1 (the genus of
// the edge graph): a cube 5, a dodecahedron 11.
#include <vector>

#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct WireframeParams {
  double thickness = 0.25;  // beam width (the face-copy inset) and depth
  bool split_valence2 = true;
};
struct Wireframe2Params {
  double thickness = 0.25;  // beam depth
  double width = 0.25;      // beam width
  bool split_valence2 = true;
};
struct WireframeResult {
  size_t beams = 0;  // old edges
  size_t nodes = 0;  // old vertices
};
// V' = 4E, E' = 10E, F' = 4E + 2V for a closed input (all vertices of valence 5).
// Replaces the mesh. Refuses (InvalidInput, mesh unchanged) parameters out of range,
// faces of fewer than 3 corners, isolated vertices.
WireframeResult wireframe(Mesh& m, const WireframeParams& params = {});
WireframeResult wireframe2(Mesh& m, const Wireframe2Params& params = {});

// The face-copy mesh of modified corner cutting (4.16) with each new point at distance
// width/2 from both edges of its corner, and its face faces (one per old face, in the
// order of the old faces): the faces wireframe punches.
struct FaceCopyResult {
  Mesh mesh;
  std::vector<FaceId> face_faces;
};
FaceCopyResult modified_corner_cutting_tagged(const Mesh& m, double width);

struct ColumnsParams {
  double thickness = 0.25;  // r, the strut radius (0 refused: the struts would vanish)
  int segments = 4;         // m, the sides of a strut's cross-section
};
struct ColumnsResult {
  size_t struts = 0, nodes = 0;
};
// Replaces the mesh by struts of m-gon cross-section (radius r) along the edges, joined at
// the nodes. V' = 2mE; E' - F' = (2m + 2)E - 2V; genus E - V + 1 per component.
// With m = 4: V' = 8E, E' = 18E, F' = 8E + 2V. Refuses self-loops and edges of zero length.
ColumnsResult columns(Mesh& m, const ColumnsParams& params = {});

// The parameters of each tool, declared once (the defaults are the structs').
const ParamSet<WireframeParams>& wireframe_params();
const ParamSet<Wireframe2Params>& wireframe2_params();
const ParamSet<ColumnsParams>& columns_params();

}  // namespace topmod
