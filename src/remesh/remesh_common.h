#pragma once
// Shared machinery of the whole-mesh remeshing schemes.
//
// Every scheme here reads its input through a Topology (a dense, read-only copy of
// the input's connectivity) and writes its result straight into a CornerMeshInput
// whose corners and edge pairings it knows by construction, then calls
// build_corner_mesh(..., /*check=*/false). No hashing, no per-element allocation:
// the output runs at memory speed and is checked by validate() in the tests.
//
// Dense numbering used by Topology (and by every scheme's output layout):
//   faces    0..F-1 in storage order of the input,
//   corners  0..N-1, face by face, each face's corners consecutive in face order
//            starting from its first corner (so next(k) is k+1 except at the end),
//   vertices 0..V-1 in storage order,
//   edges    0..E-1 in order of their lower dense corner (the "primary" side).
#include <cstdint>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "dlfl/memory.h"
#include "dlfl/mesh.h"

namespace topmod {

struct Topology {
  uint32_t V = 0, E = 0, F = 0, N = 0;  // N = number of corners = 2E
  std::vector<uint32_t> face_offset;    // F+1: face f owns corners [face_offset[f], face_offset[f+1])
  std::vector<uint32_t> corner_vertex;  // N
  std::vector<uint32_t> corner_mate;    // N: the corner starting the other side of the edge
  std::vector<uint32_t> corner_face;    // N
  std::vector<uint32_t> corner_edge;    // N
  std::vector<uint32_t> edge_corner;    // E: the primary (lower) corner of each edge
  std::vector<uint32_t> vertex_corner;  // V: some corner at the vertex
  std::vector<Vec3> positions;          // V
  std::vector<Vec2> texcoords;          // N when the input has texture coordinates, else empty
  std::vector<uint32_t> face_material;  // F when the input has materials, else empty
  std::vector<std::string> material_names;

  bool has_texcoords() const { return !texcoords.empty(); }
  uint32_t degree(uint32_t f) const { return face_offset[f + 1] - face_offset[f]; }
  uint32_t next(uint32_t k) const {
    const uint32_t f = corner_face[k];
    return k + 1 == face_offset[f + 1] ? face_offset[f] : k + 1;
  }
  uint32_t prev(uint32_t k) const {
    const uint32_t f = corner_face[k];
    return k == face_offset[f] ? face_offset[f + 1] - 1 : k - 1;
  }
  uint32_t mate(uint32_t k) const { return corner_mate[k]; }
  // Rotation about a vertex: the same direction as Mesh::next_around_vertex.
  uint32_t next_around(uint32_t k) const { return corner_mate[prev(k)]; }
  uint32_t prev_around(uint32_t k) const { return next(corner_mate[k]); }
  const Vec3& pos_of_corner(uint32_t k) const { return positions[corner_vertex[k]]; }
};

// Reads a mesh into dense form. A point-sphere (isolated vertex) is refused with an
// InvalidInput naming `scheme` and the vertex: the schemes are defined for closed
// surfaces. Texture coordinates and materials are copied when the mesh has them.
Topology make_topology(const Mesh& mesh, const std::string& scheme);

// Per-vertex valences (number of corners at each vertex; a self-loop counts twice).
std::vector<uint32_t> vertex_valences(const Topology& t);

// Face centroids C(f) (vertex average) and, when the input is textured, the
// matching average texture coordinate of each face's corners.
std::vector<Vec3> face_centroids(const Topology& t);
std::vector<Vec2> face_texcoord_centroids(const Topology& t);

// For a layout that lists each vertex's corners as a consecutive block, walking the
// rotation: offsets (V+1, the prefix sums of `per_corner` * valence) and, for each
// input corner, its position in its vertex's walk (starting at vertex_corner[v])
// when `forward`, or in the reverse walk (prev_around) otherwise.
struct VertexBlocks {
  std::vector<uint32_t> offset;    // V+1
  std::vector<uint32_t> position;  // N
  std::vector<uint32_t> order;     // N: the corners of all vertices, block by block, in walk order
};
VertexBlocks vertex_blocks(const Topology& t, bool forward);

// Starts an output: copies material names when the input has materials and reserves
// the arrays exactly.
CornerMeshInput begin_output(const Topology& t, size_t vertices, size_t faces, size_t corners);

// Throws InvalidInput when some face has fewer than `min_degree` corners.
void require_min_degree(const Topology& t, uint32_t min_degree, const std::string& scheme, const std::string& why);

// Checks that a parameter lies in [lo, hi], else InvalidInput naming it and its range.
void require_range(const std::string& scheme, const std::string& name, double value, double lo, double hi);

// Splits every edge into `pieces` equal parts (operators.md 1.6 applied to every
// edge): V + (pieces-1)E vertices, pieces*E edges, every face's degree times pieces.
// New corners' texture coordinates are interpolated along the edge. pieces >= 1.
Mesh split_all_edges(const Mesh& mesh, uint32_t pieces);

// Removes the 2-corner faces marked in `remove` by gluing their two sides' mates
// together (the two edges of each 2-gon become one). Chains of adjacent 2-gons
// collapse to one edge; a 2-gon whose two sides are each other's mate is kept.
// Renumbers faces and corners; vertices are unchanged.
void collapse_digons(CornerMeshInput& out, const std::vector<uint8_t>& remove);

// ---- direct output of mesh records (the subdivision steps) ------------------------------
// The fastest schemes skip Topology and CornerMeshInput: they read the input's own records
// and write the output's Mesh::CornerRecord / FaceRecord arrays in final order, then hand
// them to adopt_mesh_arrays(). On a compact mesh every index is already dense (corners,
// faces and vertices numbered by slot; a face's corners need not be consecutive).
struct RecordView {
  const Mesh::CornerRecord* cr = nullptr;
  const Mesh::FaceRecord* fr = nullptr;
  const uint32_t* vc = nullptr;   // a corner per vertex
  const Vec3* pos = nullptr;
  const Vec2* tex = nullptr;      // null when the mesh has no texture coordinates
  const uint32_t* mat = nullptr;  // null when the mesh has no materials
  const std::vector<std::string>* material_names = nullptr;
  uint32_t V = 0, E = 0, F = 0, N = 0;

  uint32_t mate(uint32_t k) const { return cr[k].mate & Mesh::kIndexMask; }
  bool primary(uint32_t k) const { return (cr[k].mate & Mesh::kPrimaryBit) != 0; }
  uint32_t material(uint32_t f) const { return mat ? mat[f] : 0; }
};

// A view of `mesh`, or of a compacted copy of it kept in `storage` when it has dead slots.
// Refuses a point-sphere like make_topology() does.
RecordView record_view(const Mesh& mesh, Mesh& storage, const std::string& scheme);

// Dense edge numbers per corner: edges in order of their primary corner. The builders make
// the lower corner of a pair primary, but insert_edge may not, so a non-primary side can
// come before its primary: a one-pass numbering leaves such sides for
// fix_late_edge_numbers() (edge_numbers() does both).
std::vector<uint32_t> edge_numbers(const RecordView& in);
void fix_late_edge_numbers(const RecordView& in, std::vector<uint32_t>& eid);

// Throws InvalidInput when an output of `corners` corners does not fit the mesh's indices.
void require_output_size(const std::string& scheme, size_t corners);

// Reserves an output array of n elements (filled by push_back, never zero-filled first).
template <class T>
void reserve_output(std::vector<T>& v, size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
}

// Copies the material names of the input into an output, when it has materials.
void copy_material_names(const RecordView& in, MeshArrays& out);

}  // namespace topmod

namespace topmod {

// polygon_normal() (the face normal of operators.md 0.3 for a polygon given by its
// points) comes from dlfl/geometry.h.

// Weights of the Doo-Sabin mask for an n-gon: w(n, 0) = 1/4 + 5/(4n),
// w(n, k) = (3 + 2cos(2 pi k/n))/(4n) for the corner k steps away.
double doo_sabin_weight(uint32_t n, uint32_t k);

// Applies the Doo-Sabin mask to a polygon (positions or texture coordinates):
// out_i = sum_j w(n, (j-i) mod n) in_j.
template <class T>
void doo_sabin_mask(const std::vector<T>& in, std::vector<T>& out);

}  // namespace topmod
