#pragma once
// Triangles for drawing a polygonal face: the fan (p0, pi, pi+1) when the face is
// convex, ear clipping in the face's plane (the plane of its Newell normal) when it is
// not, so that a concave face covers its own area and nothing of its notches.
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
// distinct polygon indices, so the draw arrays (draw_data.h) keep one triangle per
// corner slot whatever the shape. A polygon that is not simple (self-intersecting,
// all points on a line, repeated points) still gets d-2 triangles; they cover some of
// it and that is all that is promised.
//
// Ear clipping: Meisters, "Polygons have ears", Amer. Math. Monthly 82 (1975); the
// O(d^2) walk after Eberly, "Triangulation by ear clipping" (2002).
#include <array>
#include <cstdint>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

using LocalTriangle = std::array<uint32_t, 3>;  // indices into the polygon's points

// True when every turn of the polygon goes the same way as its Newell normal `n`
// (straight turns allowed) and it winds around once: the fan from p0 is then a
// triangulation. Polygons of fewer than four points count as convex.
bool polygon_is_convex(const std::vector<Vec3>& poly, const Vec3& n);

// d-2 triangles covering the polygon (d = poly.size(); nothing for d < 3), each wound
// like the polygon: the fan when the polygon is convex, else ear clipping.
void triangulate_polygon(const std::vector<Vec3>& poly, std::vector<LocalTriangle>& out);

// The same for a face of a mesh, with scratch arrays kept between calls (no allocation
// per face once they have grown).
class FaceTriangulator {
 public:
  // Fills corners() (the face's corner slots, from its first corner) and, unless the face
  // is convex, triangles(). Returns false for a convex face or one of fewer than four
  // corners: the caller draws the fan (c0, ci, ci+1) and triangles() is left empty.
  bool run(const Mesh& m, FaceId f);
  const std::vector<uint32_t>& corners() const { return corners_; }
  const std::vector<LocalTriangle>& triangles() const { return triangles_; }

 private:
  std::vector<uint32_t> corners_;
  std::vector<Vec3> points_;
  std::vector<LocalTriangle> triangles_;
};

}  // namespace topmod
