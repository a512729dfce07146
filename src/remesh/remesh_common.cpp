#include "remesh/remesh_common.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace topmod {

RecordView record_view(const Mesh& mesh, Mesh& storage, const std::string& scheme) {
  const Mesh* m = &mesh;
  if (!mesh.is_compact()) {
    storage = mesh;
    storage.compact();
    m = &storage;
  }
  RecordView in;
  in.cr = m->corner_records().data();
  in.fr = m->face_records().data();
  in.vc = m->vertex_corner_records().data();
  in.pos = m->positions().data();
  in.tex = m->has_texcoords() ? m->texcoord_records().data() : nullptr;
  in.mesh = m;
  in.face_attrs = m->has_face_attributes();
  in.V = uint32_t(m->num_vertices());
  in.F = uint32_t(m->num_faces());
  in.N = uint32_t(m->num_corners());
  in.E = uint32_t(m->num_edges());
  in.all_triangles = true;
  for (uint32_t f = 0; f < in.F; ++f) {
    in.all_triangles &= in.fr[f].size == 3;
    if (in.fr[f].size == 1 && !record_has_mate(in.cr[in.fr[f].first]))
      throw InvalidInput(scheme + ": the mesh has an isolated vertex (point-sphere at vertex " +
                         std::to_string(in.cr[in.fr[f].first].vertex) +
                         "); remeshing schemes need a closed surface, delete it first");
  }
  return in;
}

std::vector<uint32_t> edge_numbers(const RecordView& in) {
  std::vector<uint32_t> eid;
  eid.reserve(in.N);
  uint32_t e = 0;
  bool late = false;
  for (uint32_t k = 0; k < in.N; ++k) {
    const uint32_t m = in.mate(k);
    late |= !in.primary(k) && m > k;
    eid.push_back(in.primary(k) ? e++ : m < k ? eid[m] : 0);
  }
  if (late) fix_late_edge_numbers(in, eid);
  return eid;
}

void fix_late_edge_numbers(const RecordView& in, std::span<uint32_t> eid) {
  for (uint32_t k = 0; k < in.N; ++k)
    if (!in.primary(k) && in.mate(k) > k) eid[k] = eid[in.mate(k)];
}

void require_output_size(const std::string& scheme, size_t corners) {
  if (corners >= kMaxCorners)
    throw InvalidInput(scheme + ": the result would have " + std::to_string(corners) +
                       " corners, more than a mesh can index (2^31 - 1)");
}

void inherit_from_parents(const RecordView& in, MeshArrays& out, std::vector<uint32_t>&& face_parent) {
  if (!in.face_attrs) return;
  out.parent_mesh = in.mesh;
  out.face_parent = std::move(face_parent);
}

double doo_sabin_weight(uint32_t n, uint32_t k) {
  if (k == 0) return 0.25 + 5.0 / (4.0 * n);
  return (3.0 + 2.0 * std::cos(2.0 * std::numbers::pi * k / n)) / (4.0 * n);
}

template <class T>
void doo_sabin_mask(const std::vector<T>& in, std::vector<T>& out) {
  thread_local MaskWeights weights(doo_sabin_weight);
  const uint32_t n = uint32_t(in.size());
  out.resize(n);
  apply_mask(in.data(), n, weights.row(n), out.data());
}
template void doo_sabin_mask<Vec3>(const std::vector<Vec3>&, std::vector<Vec3>&);
template void doo_sabin_mask<Vec2>(const std::vector<Vec2>&, std::vector<Vec2>&);

}  // namespace topmod
