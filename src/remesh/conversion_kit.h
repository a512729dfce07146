#pragma once
// Internal toolkit of the conversion and preservation schemes (conversion.h,
// preservation.h, misc_schemes.h): a dense, read-only view of the input mesh and
// the finishing step that turns a scheme's corner layout into a Mesh.
//
// Every scheme here knows its output connectivity by construction: for each old
// corner x it writes a fixed block of new faces, and the mate of every new side is
// a formula in x, mate(x), next(x), prev(x). So a scheme is a few linear passes over
// arrays and one build_corner_mesh(..., /*check=*/false): no hashing, no chain of
// core operators. Tests validate() every result.
//
// Point-spheres (isolated vertices) take no part in a scheme: they are set aside by
// DenseMesh and appended unchanged to the output by finish_scheme().
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"
#include "dlfl/mesh.h"

namespace topmod::conversion_kit {

// The live elements of a mesh renumbered densely. Corners are grouped by face, in
// face order from each face's first corner, so corner k of face f is
// face_begin[f] + k and next/prev are index arithmetic.
struct DenseMesh {
  uint32_t nv = 0, ne = 0, nf = 0, nc = 0;  // point-spheres excluded
  std::vector<uint32_t> face_begin;         // nf + 1 entries
  std::vector<uint32_t> vt, fc, mt, ed;     // per corner: vertex, face, mate corner, edge
  std::vector<uint32_t> nx, pv;             // per corner: next / previous corner of its face
  std::vector<uint8_t> primary;             // per corner: 1 when it starts its edge's first side
  std::vector<uint32_t> vertex_corner;      // per vertex: one of its corners
  std::vector<Vec3> pos;                    // per vertex
  std::vector<CornerId> orig_corner;        // per corner: its handle in the input
  std::vector<FaceId> orig_face;            // per face: its handle in the input
  bool has_tex = false;
  std::vector<Vec2> tex;           // per corner when has_tex
  std::vector<uint32_t> material;  // per face when the input has materials (else empty)
  std::vector<std::string> material_names;

  // Point-spheres of the input, passed through unchanged.
  std::vector<Vec3> ps_pos;
  std::vector<Vec2> ps_tex;
  std::vector<uint32_t> ps_material;

  uint32_t degree(uint32_t f) const { return face_begin[f + 1] - face_begin[f]; }
  // The next corner around vt[x] (same turning sense as Mesh::next_around_vertex).
  uint32_t around(uint32_t x) const { return mt[pv[x]]; }
  const Vec3& p(uint32_t x) const { return pos[vt[x]]; }  // position at corner x
  Vec2 t(uint32_t x) const { return has_tex ? tex[x] : Vec2{}; }
  uint32_t mat(uint32_t f) const { return material.empty() ? 0 : material[f]; }
  // Centroid of face f and of its texture coordinates.
  Vec3 centroid(uint32_t f) const;
  Vec2 tex_centroid(uint32_t f) const;
};

DenseMesh dense_view(const Mesh& m);

// A scheme's output under construction: the builder input with its arrays sized.
struct Output {
  CornerMeshInput in;
  bool tex = false, mat = false;

  // nv vertices, nf faces, nc corners; texcoords and materials when the input has them.
  Output(const DenseMesh& d, size_t nv, size_t nf, size_t nc);
  // Faces [f0, f0 + count) of `degree` corners each, their corners from c0 on.
  void uniform_faces(uint32_t f0, uint32_t count, uint32_t degree, uint32_t c0);
  // Faces [f0, f0 + d.nf) with the degrees of the input's faces, corners from c0 on.
  void input_faces(const DenseMesh& d, uint32_t f0, uint32_t c0);
  // Pairs two sides.
  void pair(uint32_t a, uint32_t b) {
    in.corner_mate[a] = b;
    in.corner_mate[b] = a;
  }
  void corner(uint32_t c, uint32_t v) { in.corner_vertex[c] = v; }
  void corner(uint32_t c, uint32_t v, const Vec2& t) {
    in.corner_vertex[c] = v;
    if (tex) in.texcoords[c] = t;
  }
  void face_material(uint32_t f, uint32_t m) {
    if (mat) in.face_materials[f] = m;
  }
};

// Appends the input's point-spheres and builds the mesh without the whole-mesh
// checks (the layout is correct by construction; debug builds check anyway).
Mesh finish_scheme(Output&& out, const DenseMesh& d);

// The corner normals of one face of the input (docs/operators.md 0.3): concave
// corners flipped, winged corners take the nearest non-winged corner's normal.
// The same rule as corner_normal() of dlfl/geometry.h, computed for a whole face
// with reused buffers instead of one allocation per corner.
// The corner normals of one face (docs/operators.md 0.3, computed by the core's
// polygon_corner_normals): normal, concave and winged per corner, in face order.
struct FaceCornerGeometry : PolygonCornerNormals {
  std::vector<Vec3> poly;        // scratch: the face's positions
  void compute(const DenseMesh& d, uint32_t f);
  // Unnormalised mean of the corner normals (the "mean of stored corner normals").
  Vec3 mean_normal() const;
};

// Honeycomb / corner-cutting mask applied to points m_0..m_(n-1) of one face:
// q_i = a m_i + sum_(j != i) (1-a)(3 + 2cos(2pi(i-j)/n))/(3n-5) m_j with
// a = 1/sqrt(2) - 1/4 + 5/(4n) (docs/operators.md 4.8). Evaluated in O(n) through
// the two discrete Fourier sums of m, with the cosines and sines of the last degree
// kept for the next face; n = 1 gives q_0 = m_0.
class HoneycombMask {
 public:
  template <class T>
  void apply(const std::vector<T>& m, std::vector<T>& q);

 private:
  void prepare(size_t n);
  size_t n_ = 0;
  std::vector<double> cos_, sin_;
};

// Runs a composite scheme (one built from dual() and other schemes, which refuse
// point-spheres) on the mesh without its point-spheres, then puts them back
// unchanged (position, texture coordinate, material).
Mesh around_point_spheres(const Mesh& m, const std::function<Mesh(const Mesh&)>& scheme);

// Refuses a parameter outside [lo, hi] with a message naming scheme, parameter and range.
void check_range(const char* scheme, const char* param, double value, double lo, double hi);

}  // namespace topmod::conversion_kit
