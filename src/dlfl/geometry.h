#pragma once
// Geometric quantities of docs/operators.md section 0.3, shared by every operator.
#include <cstdint>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

// Arithmetic mean of the positions of f's corners (the vertex average, not the area centroid).
Vec3 centroid(const Mesh& m, FaceId f);
// Mean of the given vertices' positions.
Vec3 centroid(const Mesh& m, const std::vector<VertexId>& vs);

// Corner normal: unit((a - p) x (b - p)) with a the next and b the previous corner's
// positions; flipped at a concave corner of a face with >= 4 corners; a winged corner
// (a, p, b on a line) takes the normal of the nearest non-winged corner of its face.
Vec3 corner_normal(const Mesh& m, CornerId c);
// Normalised mean of the face's corner normals (zero for a degenerate face).
Vec3 face_normal(const Mesh& m, FaceId f);
// Mean of the corner normals of all corners at v, normalised (zero for a point-sphere).
Vec3 vertex_normal(const Mesh& m, VertexId v);

// The same rules on a polygon given by its points, for code that works on copies of
// positions (whole-mesh schemes): the corner normal of every corner, and which corners
// are concave / winged (faces of >= 4 corners only). The arrays are resized to the
// polygon's size; reusing them across faces avoids allocation.
struct PolygonCornerNormals {
  std::vector<Vec3> normal;
  std::vector<uint8_t> concave, winged;
};
void polygon_corner_normals(const std::vector<Vec3>& poly, PolygonCornerNormals& out);
// Normalised mean of the polygon's corner normals (the face normal of section 0.3).
Vec3 polygon_normal(const std::vector<Vec3>& poly);
// Newell's normal: twice the vector area of the polygon (area-weighted, unnormalised).
Vec3 newell_normal(const std::vector<Vec3>& poly);
// The same for a face of the mesh, without copying its positions.
Vec3 newell_normal(const Mesh& m, FaceId f);

// Positions of a face's corners in order.
std::vector<Vec3> face_positions(const Mesh& m, FaceId f);
// The vertices of a face's corners in order.
std::vector<VertexId> face_vertices(const Mesh& m, FaceId f);

// Area of a polygon by the cross-product sum (exact for planar faces).
double face_area(const Mesh& m, FaceId f);
// Twice the signed volume enclosed, /6 (positive when faces point outward); of the whole mesh.
double signed_volume(const Mesh& m);

// Rodrigues rotation of v by angle (radians, right-handed) about a unit axis.
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle);

}  // namespace topmod
