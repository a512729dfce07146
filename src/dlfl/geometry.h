#pragma once
// Geometric quantities of docs/operators.md section 0.3, shared by every operator, and
// the one triangulation of a polygon that drawing, picking and the triangle exporters
// share.
#include <array>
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

// Shading normals for writers (OBJ, glTF, PLY), computed from the mesh as it is now, so
// that they can never be stale: stored per-corner normals (Mesh::normal) are carried
// through edits, not maintained, and writers do not use them. A face takes part when it
// has three or more corners and is not a boundary face. Around each vertex, two
// neighbouring faces are smoothed together across their shared edge when the angle
// between their face normals is below `crease_degrees` (0: every face flat; 180 or more:
// smooth everywhere); each corner gets the unit sum of its group's face normals
// weighted by the faces' angles at the vertex (Thurmer & Wuthrich 1998). A mesh with
// smoothing groups (Mesh::smoothing_group) is also split between faces of different
// groups and around faces whose group is 0 (off). Never zero: a
// degenerate group falls back to the face normal, then the vertex normal, then +z.
struct ShadingNormals {
  std::vector<Vec3> corner;          // per corner slot (zero for dead slots)
  std::vector<uint8_t> face_smooth;  // per face slot: 1 when a corner's group holds another face
};
ShadingNormals shading_normals(const Mesh& m, double crease_degrees);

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

// ---- Triangles of a polygon: what the renderer draws, picking hits and glTF and STL
// export write, so that a face is exported as it is seen.
//
// The fan (p0, pi, pi+1) when the face is convex, ear clipping in the face's plane (the
// plane of its Newell normal) when it is not, so that a concave face covers its own area
// and nothing of its notches.
//
//   convex: the fan from p0          L-shaped: the fan from p0 covers the notch,
//                                     ear clipping does not
//    p3 ______ p2                      p4 __ p3
//      |\     |                          |  |
//      | \    |                          |  |____ p2      the fan triangle
//      |  \   |                          |  p5   |         (p0, p4, p5) would
//      |   \  |                        p0|_______|p1       reach into the notch
//    p0|____\_|p1                                           when p0 is a far corner
//
// Always exactly d-2 triangles for a polygon of d >= 3 points, every one made of three
// distinct polygon indices, so the draw arrays (render/draw_data.h) keep one triangle
// per corner slot and binary STL's triangle count is known up front, whatever the
// shape. A polygon that is not simple (self-intersecting, all points on a line,
// repeated points) still gets d-2 triangles; they cover some of it and that is all that
// is promised.
//
// Ear clipping: Meisters, "Polygons have ears", Amer. Math. Monthly 82 (1975); the
// O(d^2) walk after Eberly, "Triangulation by ear clipping" (2002).

using LocalTriangle = std::array<uint32_t, 3>;  // indices into the polygon's points

// True when every turn of the polygon goes the same way as its Newell normal `n`
// (straight turns allowed) and it winds around once: the fan from p0 is then a
// triangulation. Polygons of fewer than four points count as convex.
bool polygon_is_convex(const std::vector<Vec3>& poly, const Vec3& n);

// d-2 triangles covering the polygon (d = poly.size(); nothing for d < 3), each wound
// like the polygon: the fan when the polygon is convex, else ear clipping.
// Deviation from operators.md 0.8, which fans every polygon: a concave face's fan
// triangles reach outside it, so concave faces are ear-clipped (convex faces, all that
// the operators make, keep the fan and their exported bytes).
void triangulate_polygon(const std::vector<Vec3>& poly, std::vector<LocalTriangle>& out);

// The same for a face of a mesh, with scratch arrays kept between calls (no allocation
// per face once they have grown).
class FaceTriangulator {
 public:
  // Fills corners() and points() (the face's corner slots and their positions, from its
  // first corner) and, unless the face is convex, triangles(). Returns false for a
  // convex face or one of fewer than four corners: its triangles are then the fan
  // (0, i, i+1), and triangles() is left empty.
  bool run(const Mesh& m, FaceId f);
  const std::vector<uint32_t>& corners() const { return corners_; }
  const std::vector<Vec3>& points() const { return points_; }
  const std::vector<LocalTriangle>& triangles() const { return triangles_; }
  // Triangle k (0 <= k < d-2) of the face last run, clipped or fanned (indices into
  // corners() and points()).
  LocalTriangle triangle(size_t k) const {
    return triangles_.empty() ? LocalTriangle{0, uint32_t(k + 1), uint32_t(k + 2)} : triangles_[k];
  }
  size_t num_triangles() const { return corners_.size() < 3 ? 0 : corners_.size() - 2; }

 private:
  std::vector<uint32_t> corners_;
  std::vector<Vec3> points_;
  std::vector<LocalTriangle> triangles_;
};

}  // namespace topmod
