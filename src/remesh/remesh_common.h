#pragma once
// Shared machinery of the whole-mesh remeshing schemes.
//
// Each scheme reads its input and writes its result in one way, of two:
//   - the dense view and corner-layout output of remesh/dense_mesh.h (included here),
//     for every scheme but the five below;
//   - the mesh's own records (RecordView below), read in place and written as final mesh
//     records through MeshArrays, for the speed-critical steps: linear vertex insertion
//     and Catmull-Clark, Loop, dual-vertex-truncation and sqrt3 (subdivision.h), and
//     Doo-Sabin (face_copy.h).
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "dlfl/memory.h"
#include "dlfl/mesh.h"
#include "dlfl/mesh_records.h"
#include "remesh/dense_mesh.h"

namespace topmod {

// ---- direct output of mesh records (the subdivision steps) ------------------------------
// The fastest schemes skip DenseMesh and CornerMeshInput: they read the input's own records
// (through the record_* readers of dlfl/mesh_records.h) and write the output's records in
// final order through MeshArrays, then hand them to adopt_mesh_arrays(). On a compact mesh
// every index is already dense (corners, faces and vertices numbered by slot; a face's
// corners need not be consecutive).
struct RecordView {
  const Mesh::CornerRecord* cr = nullptr;
  const Mesh::FaceRecord* fr = nullptr;
  const uint32_t* vc = nullptr;  // a corner per vertex
  const Vec3* pos = nullptr;
  const Vec2* tex = nullptr;   // null when the mesh has no texture coordinates
  const Mesh* mesh = nullptr;  // the mesh read (the input, or its compacted copy)
  bool face_attrs = false;     // it has per-face attributes: the output names face parents
  uint32_t V = 0, E = 0, F = 0, N = 0;
  bool all_triangles = false;  // every face has three corners

  uint32_t mate(uint32_t k) const { return record_mate(cr[k]); }
  bool primary(uint32_t k) const { return record_is_primary(cr[k]); }
};

// Prefetches the mate of corner k + 16, for a pass over the corners that reads each one's
// mate (a random access: the prefetch keeps several in flight).
inline void prefetch_mate(const RecordView& in, uint32_t k) {
  constexpr uint32_t kAhead = 16;
  if (k + kAhead < in.N) __builtin_prefetch(&in.cr[in.mate(k + kAhead)]);
}

// A view of `mesh`, or of a compacted copy of it kept in `storage` when it has dead slots.
// Refuses a point-sphere (InvalidInput naming the scheme and the vertex).
RecordView record_view(const Mesh& mesh, Mesh& storage, const std::string& scheme);

// Dense edge numbers per corner: edges in order of their primary corner. The builders make
// the lower corner of a pair primary, but insert_edge may not, so a non-primary side can
// come before its primary: a one-pass numbering leaves such sides for
// fix_late_edge_numbers() (edge_numbers() does both).
std::vector<uint32_t> edge_numbers(const RecordView& in);
void fix_late_edge_numbers(const RecordView& in, std::span<uint32_t> eid);

// Throws InvalidInput when an output of `corners` corners does not fit the mesh's indices.
void require_output_size(const std::string& scheme, size_t corners);

// Reserves an output array of n elements (filled by push_back, never zero-filled first),
// on huge pages: a RecordArray's allocator asks for them itself, a std::vector is asked here.
template <class T, class A>
void reserve_output(std::vector<T, A>& v, size_t n) {
  v.reserve(n);
  if constexpr (!std::is_same_v<A, DefaultInitAllocator<T>>) advise_huge_pages(v.data(), n * sizeof(T));
}

// Has the output's faces inherit the per-face attributes of the input faces it names,
// face_parent[f] for output face f (in slots of in.mesh); a no-op for a plain input.
void inherit_from_parents(const RecordView& in, MeshArrays& out, std::vector<uint32_t>&& face_parent);

// polygon_normal() (the face normal of operators.md 0.3 for a polygon given by its
// points) comes from dlfl/geometry.h.

// ---- circulant masks (the face-copy schemes) ----------------------------------------------
// A face-copy scheme makes a new point for each corner of an n-gon as a weighted sum of the
// face's points, the weight depending only on how many steps round the face the point is:
// out_i = sum_j w[(j - i) mod n] p_j. This is the one loop that applies such a mask.
template <class T>
void apply_mask(const T* p, uint32_t n, const double* w, T* out) {
  for (uint32_t i = 0; i < n; ++i) {
    T s{};
    for (uint32_t j = 0; j < n; ++j) s += p[j] * w[(j + n - i) % n];
    out[i] = s;
  }
}

// The weight rows w(n, 0..n-1) of one mask, made on first use for each face degree n.
// `weight(n, k)` is the weight of the point k steps away in an n-gon.
class MaskWeights {
 public:
  explicit MaskWeights(std::function<double(uint32_t n, uint32_t k)> weight) : weight_(std::move(weight)) {}
  const double* row(uint32_t n) {
    if (rows_.size() <= n) rows_.resize(n + 1);
    std::vector<double>& r = rows_[n];
    if (r.empty())
      for (uint32_t k = 0; k < n; ++k) r.push_back(weight_(n, k));
    return r.data();
  }

 private:
  std::function<double(uint32_t, uint32_t)> weight_;
  std::vector<std::vector<double>> rows_;
};

// Weights of the Doo-Sabin mask for an n-gon: w(n, 0) = 1/4 + 5/(4n),
// w(n, k) = (3 + 2cos(2 pi k/n))/(4n) for the corner k steps away.
double doo_sabin_weight(uint32_t n, uint32_t k);

// Applies the Doo-Sabin mask to a polygon (positions or texture coordinates).
template <class T>
void doo_sabin_mask(const std::vector<T>& in, std::vector<T>& out);

}  // namespace topmod
