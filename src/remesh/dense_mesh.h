#pragma once
// The dense, read-only view of an input mesh that the corner-layout schemes read, and
// the output side they write: every scheme here knows its result's connectivity by
// construction (for each old corner x a fixed block of new corners, the mate of every
// new side a formula in x, mt(x), nx(x), pv(x)), fills a CornerMeshInput in a few
// linear passes and builds it with build_corner_mesh(..., /*check=*/false). No hashing,
// no chain of core operators; the tests validate() every result.
//
// Dense numbering (also the order of every scheme's output layout):
//   faces    0..nf-1 in storage order of the input,
//   corners  0..nc-1, face by face, each face's corners consecutive in face order from
//            its first corner (so corner k of face f is face_begin[f] + k),
//   vertices 0..nv-1 in storage order,
//   edges    0..ne-1 in dense order of their primary corner (the mesh's EdgeId side).
//
// Point-spheres (isolated vertices: a face of one corner whose mate is kNone) take no
// part: dense_view() sets them aside and finish_output() appends them unchanged
// (position, texture coordinate, material) after the scheme's own vertices and faces.
// This is the catalogue's rule for point-spheres (see scheme_registry.h).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"
#include "dlfl/mesh.h"

namespace topmod {

struct DenseMesh {
  uint32_t nv = 0, ne = 0, nf = 0, nc = 0;  // point-spheres excluded; nc = 2 ne
  std::vector<uint32_t> face_begin;         // nf + 1: face f owns corners [face_begin[f], face_begin[f+1])
  std::vector<uint32_t> vt, fc, mt, ed;     // per corner: vertex, face, mate corner, edge
  std::vector<uint32_t> nx, pv;             // per corner: next / previous corner of its face
  std::vector<uint8_t> primary;             // per corner: 1 when it is its edge's primary side
  std::vector<uint32_t> edge_corner;        // per edge: its primary corner
  std::vector<uint32_t> vertex_corner;      // per vertex: its lowest corner
  std::vector<Vec3> pos;                    // per vertex
  std::vector<CornerId> orig_corner;        // per corner: its handle in the input
  std::vector<FaceId> orig_face;            // per face: its handle in the input
  bool has_tex = false;                     // the input has texture coordinates
  std::vector<Vec2> tex;                    // per corner when has_tex
  // The input has per-face attributes (materials, boundary marks): an output names each
  // face's parent (a dense input face) and finish_output() has them inherited.
  bool has_face_attrs = false;
  const Mesh* source = nullptr;  // the input the view was made from

  // Point-spheres of the input, passed through unchanged.
  std::vector<Vec3> ps_pos;
  std::vector<Vec2> ps_tex;
  std::vector<FaceId> ps_face;

  uint32_t degree(uint32_t f) const { return face_begin[f + 1] - face_begin[f]; }
  bool is_hole(uint32_t f) const { return source->is_boundary(orig_face[f]); }
  // The parents of a face made from an edge or a vertex (not from one face): the face of
  // the edge's primary side / of the vertex's first corner, or the next that is not a
  // hole. Faces made between a hole and the surface are surface, so the hole stays the
  // face made from it.
  uint32_t edge_parent(uint32_t e) const {
    const uint32_t x = edge_corner[e];
    return is_hole(fc[x]) ? fc[mt[x]] : fc[x];
  }
  uint32_t vertex_parent(uint32_t v) const {
    const uint32_t x0 = vertex_corner[v];
    for (uint32_t x = x0; source->has_boundary_marks();) {
      if (!is_hole(fc[x])) return fc[x];
      if ((x = next_around(x)) == x0) break;
    }
    return fc[x0];
  }
  // Rotation about vt[x]: the same turning sense as Mesh::next_around_vertex.
  uint32_t next_around(uint32_t x) const { return mt[pv[x]]; }
  uint32_t prev_around(uint32_t x) const { return nx[mt[x]]; }
  const Vec3& p(uint32_t x) const { return pos[vt[x]]; }  // position at corner x
  Vec2 t(uint32_t x) const { return has_tex ? tex[x] : Vec2{}; }
  // Centroid C(f) (vertex average) of face f, and the mean of its texture coordinates.
  Vec3 centroid(uint32_t f) const;
  Vec2 tex_centroid(uint32_t f) const;
};

// Reads a mesh into dense form (any live mesh, dead slots skipped).
DenseMesh dense_view(const Mesh& m);

// Face centroids C(f) of all faces, and their mean texture coordinates (empty when the
// input has none).
std::vector<Vec3> face_centroids(const DenseMesh& d);
std::vector<Vec2> face_texcoord_centroids(const DenseMesh& d);

// For a layout that lists each vertex's corners as a consecutive block, walking the
// rotation: offsets (nv+1) and, for each input corner, its position in its vertex's walk
// (starting at vertex_corner[v]) when `forward`, or in the reverse walk otherwise.
struct VertexBlocks {
  std::vector<uint32_t> offset;    // nv+1
  std::vector<uint32_t> position;  // nc
  std::vector<uint32_t> order;     // nc: the corners of all vertices, block by block, in walk order
};
VertexBlocks vertex_blocks(const DenseMesh& d, bool forward);

// Starts an output of `vertices` vertices, `faces` faces and `corners` corners: the
// arrays sized (texture coordinates, and face parents when the input has per-face
// attributes) with room reserved for the point-spheres finish_output() appends.
// face_parent holds dense input faces until finish_output() turns them into slots.
CornerMeshInput begin_output(const DenseMesh& d, size_t vertices, size_t faces, size_t corners);

// Appends the input's point-spheres and builds the mesh without the whole-mesh checks
// (the layout is correct by construction; debug builds check anyway); every face takes
// the per-face attributes of its parent.
Mesh finish_output(CornerMeshInput&& out, const DenseMesh& d);

// An output under construction with small writers for the corner-layout formulas.
struct Output {
  CornerMeshInput in;
  bool tex = false, attrs = false;

  Output(const DenseMesh& d, size_t nv, size_t nf, size_t nc)
      : in(begin_output(d, nv, nf, nc)), tex(d.has_tex), attrs(d.has_face_attrs) {}
  // Faces [f0, f0 + count) of `degree` corners each, their corners from c0 on.
  void uniform_faces(uint32_t f0, uint32_t count, uint32_t degree, uint32_t c0) {
    for (uint32_t i = 0; i <= count; ++i) in.face_offsets[f0 + i] = c0 + i * degree;
  }
  // Faces [f0, f0 + d.nf) with the degrees of the input's faces, corners from c0 on.
  void input_faces(const DenseMesh& d, uint32_t f0, uint32_t c0) {
    for (uint32_t f = 0; f <= d.nf; ++f) in.face_offsets[f0 + f] = c0 + d.face_begin[f];
  }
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
  // Output face f comes from dense input face `parent`: it takes its per-face attributes.
  void face_parent(uint32_t f, uint32_t parent) {
    if (attrs) in.face_parent[f] = parent;
  }
  Mesh finish(const DenseMesh& d) && { return finish_output(std::move(in), d); }
};

// Throws InvalidInput naming the face (its rank in `mesh`) when some face of `d` has
// fewer than `min_degree` corners.
void require_min_degree(const Mesh& mesh, const DenseMesh& d, uint32_t min_degree, const std::string& scheme,
                        const std::string& why);

// Whether the mesh has a point-sphere (O(F)).
bool has_point_spheres(const Mesh& m);

// Runs `scheme` on the mesh without its point-spheres, then puts them back unchanged
// (position, texture coordinate, material) after the result's own elements, as the dense
// view and finish_output() do: for the steps that read records (which refuse
// point-spheres) and for schemes built from core operators or other schemes. Free when
// there are none.
Mesh around_point_spheres(const Mesh& m, const std::function<Mesh(const Mesh&)>& scheme);

// Splits every edge into `pieces` equal parts (operators.md 1.6 applied to every
// edge): V + (pieces-1)E vertices, pieces*E edges, every face's degree times pieces.
// New corners' texture coordinates are interpolated along the edge. pieces >= 1.
//
//   a ------------- b        a --x1--x2-- b      (pieces = 3: two new vertices
//   (one edge)          ->   (three edges)        per edge, each of valence 2)
Mesh split_all_edges(const Mesh& mesh, uint32_t pieces);

}  // namespace topmod
