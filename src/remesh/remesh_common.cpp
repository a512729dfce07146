#include "remesh/remesh_common.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>


namespace topmod {

namespace {
constexpr uint32_t kNone = Mesh::kNone;
}

Topology make_topology(const Mesh& mesh, const std::string& scheme) {
  Topology t;
  const auto& cr = mesh.corner_records();
  const auto& fr = mesh.face_records();
  const auto& vr = mesh.vertex_corner_records();

  // Dense vertex numbers (identity on a compact mesh).
  std::vector<uint32_t> vmap;
  const bool vertices_compact = mesh.free_vertices().empty();
  if (!vertices_compact) {
    vmap.assign(vr.size(), kNone);
    uint32_t n = 0;
    for (uint32_t v = 0; v < vr.size(); ++v)
      if (vr[v] != kNone) vmap[v] = n++;
  }
  auto dense_vertex = [&](uint32_t v) { return vertices_compact ? v : vmap[v]; };

  t.V = uint32_t(mesh.num_vertices());
  t.F = uint32_t(mesh.num_faces());
  t.N = uint32_t(mesh.num_corners());
  t.face_offset.resize(size_t(t.F) + 1);
  t.corner_vertex.resize(t.N);
  t.corner_mate.resize(t.N);
  t.corner_face.resize(t.N);
  t.corner_edge.resize(t.N);
  std::vector<uint32_t> slot(t.N);
  std::vector<uint32_t> cmap(cr.size(), kNone);

  uint32_t k = 0, f = 0;
  for (uint32_t fs = 0; fs < fr.size(); ++fs) {
    if (fr[fs].first == kNone) continue;
    t.face_offset[f] = k;
    uint32_t c = fr[fs].first;
    for (uint32_t i = 0; i < fr[fs].size; ++i) {
      if (cr[c].mate == kNone) {
        throw InvalidInput(scheme + ": the mesh has an isolated vertex (point-sphere at vertex " +
                           std::to_string(rank_of(mesh, VertexId(cr[c].vertex))) +
                           "); remeshing schemes need a closed surface, delete it first");
      }
      slot[k] = c;
      cmap[c] = k;
      t.corner_face[k] = f;
      t.corner_vertex[k] = dense_vertex(cr[c].vertex);
      ++k;
      c = cr[c].next;
    }
    ++f;
  }
  t.face_offset[f] = k;
  t.E = t.N / 2;
  t.edge_corner.reserve(t.E);
  for (k = 0; k < t.N; ++k) {
    const uint32_t m = cmap[cr[slot[k]].mate & Mesh::kIndexMask];
    t.corner_mate[k] = m;
    if (m > k) {
      t.corner_edge[k] = t.corner_edge[m] = uint32_t(t.edge_corner.size());
      t.edge_corner.push_back(k);
    }
  }
  t.vertex_corner.assign(t.V, kNone);
  for (k = t.N; k-- > 0;) t.vertex_corner[t.corner_vertex[k]] = k;

  t.positions.resize(t.V);
  const auto& pos = mesh.positions();
  if (vertices_compact) {
    std::copy(pos.begin(), pos.begin() + t.V, t.positions.begin());
  } else {
    for (uint32_t v = 0; v < vr.size(); ++v)
      if (vmap[v] != kNone) t.positions[vmap[v]] = pos[v];
  }
  if (mesh.has_texcoords()) {
    t.texcoords.resize(t.N);
    const auto& tc = mesh.texcoord_records();
    for (k = 0; k < t.N; ++k) t.texcoords[k] = tc[slot[k]];
  }
  if (mesh.has_materials()) {
    t.material_names = mesh.material_names();
    t.face_material.resize(t.F);
    f = 0;
    for (uint32_t fs = 0; fs < fr.size(); ++fs)
      if (fr[fs].first != kNone) t.face_material[f++] = mesh.material(FaceId(fs));
  }
  return t;
}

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
  in.mat = m->has_materials() ? m->face_material_records().data() : nullptr;
  in.material_names = &m->material_names();
  in.V = uint32_t(m->num_vertices());
  in.F = uint32_t(m->num_faces());
  in.N = uint32_t(m->num_corners());
  in.E = uint32_t(m->num_edges());
  for (uint32_t f = 0; f < in.F; ++f) {
    if (in.fr[f].size == 1 && in.cr[in.fr[f].first].mate == kNone)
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

void fix_late_edge_numbers(const RecordView& in, std::vector<uint32_t>& eid) {
  for (uint32_t k = 0; k < in.N; ++k)
    if (!in.primary(k) && in.mate(k) > k) eid[k] = eid[in.mate(k)];
}

void require_output_size(const std::string& scheme, size_t corners) {
  if (corners >= Mesh::kIndexMask)
    throw InvalidInput(scheme + ": the result would have " + std::to_string(corners) +
                       " corners, more than a mesh can index (2^31 - 1)");
}

void copy_material_names(const RecordView& in, MeshArrays& out) {
  if (in.mat) out.material_names = *in.material_names;
}

std::vector<uint32_t> vertex_valences(const Topology& t) {
  std::vector<uint32_t> d(t.V, 0);
  for (uint32_t k = 0; k < t.N; ++k) ++d[t.corner_vertex[k]];
  return d;
}

std::vector<Vec3> face_centroids(const Topology& t) {
  std::vector<Vec3> c(t.F);
  for (uint32_t f = 0; f < t.F; ++f) {
    Vec3 s;
    for (uint32_t k = t.face_offset[f]; k < t.face_offset[f + 1]; ++k) s += t.positions[t.corner_vertex[k]];
    c[f] = s / double(t.degree(f));
  }
  return c;
}

std::vector<Vec2> face_texcoord_centroids(const Topology& t) {
  std::vector<Vec2> c;
  if (!t.has_texcoords()) return c;
  c.resize(t.F);
  for (uint32_t f = 0; f < t.F; ++f) {
    Vec2 s;
    for (uint32_t k = t.face_offset[f]; k < t.face_offset[f + 1]; ++k) s += t.texcoords[k];
    c[f] = s / double(t.degree(f));
  }
  return c;
}

VertexBlocks vertex_blocks(const Topology& t, bool forward) {
  VertexBlocks b;
  b.offset.resize(size_t(t.V) + 1);
  b.position.resize(t.N);
  b.order.resize(t.N);
  uint32_t o = 0;
  for (uint32_t v = 0; v < t.V; ++v) {
    b.offset[v] = o;
    const uint32_t start = t.vertex_corner[v];
    uint32_t k = start, i = 0;
    do {
      b.position[k] = i++;
      b.order[o++] = k;
      k = forward ? t.next_around(k) : t.prev_around(k);
    } while (k != start);
  }
  b.offset[t.V] = o;
  return b;
}

CornerMeshInput begin_output(const Topology& t, size_t vertices, size_t faces, size_t corners) {
  CornerMeshInput out;
  out.positions.resize(vertices);
  out.face_offsets.resize(faces + 1);
  out.corner_vertex.resize(corners);
  out.corner_mate.resize(corners);
  if (t.has_texcoords()) out.texcoords.resize(corners);
  if (!t.face_material.empty()) {
    out.face_materials.resize(faces);
    out.material_names = t.material_names;
  }
  return out;
}

void require_min_degree(const Topology& t, uint32_t min_degree, const std::string& scheme, const std::string& why) {
  for (uint32_t f = 0; f < t.F; ++f)
    if (t.degree(f) < min_degree)
      throw InvalidInput(scheme + ": face " + std::to_string(f) + " has " + std::to_string(t.degree(f)) +
                         " corner(s); " + why);
}

void require_range(const std::string& scheme, const std::string& name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << scheme << ": parameter " << name << " = " << value << " is outside its range [" << lo << ", " << hi << "]";
    throw InvalidInput(s.str());
  }
}

//   a ------------- b        a --x1--x2-- b      (pieces = 3: two new vertices
//   (one edge)          ->   (three edges)        per edge, each of valence 2)
Mesh split_all_edges(const Mesh& mesh, uint32_t pieces) {
  if (pieces < 1) throw InvalidInput("split edges: the number of pieces must be at least 1");
  if (pieces == 1) return mesh;
  const Topology t = make_topology(mesh, "split edges");
  const uint32_t p = pieces, s = pieces - 1;
  CornerMeshInput out = begin_output(t, size_t(t.V) + size_t(s) * t.E, t.F, size_t(p) * t.N);
  std::copy(t.positions.begin(), t.positions.end(), out.positions.begin());
  for (uint32_t e = 0; e < t.E; ++e) {
    const uint32_t k = t.edge_corner[e];
    const Vec3& a = t.pos_of_corner(k);
    const Vec3& b = t.pos_of_corner(t.mate(k));
    for (uint32_t i = 1; i < p; ++i) out.positions[t.V + size_t(s) * e + (i - 1)] = lerp(a, b, double(i) / p);
  }
  for (uint32_t f = 0; f <= t.F; ++f) out.face_offsets[f] = p * t.face_offset[f];
  for (uint32_t k = 0; k < t.N; ++k) {
    const uint32_t e = t.corner_edge[k], m = t.mate(k);
    const bool primary = t.edge_corner[e] == k;
    for (uint32_t i = 0; i < p; ++i) {
      const size_t o = size_t(p) * k + i;
      out.corner_vertex[o] = i == 0 ? t.corner_vertex[k] : t.V + s * e + (primary ? i - 1 : p - i - 1);
      out.corner_mate[o] = p * m + (p - 1 - i);
    }
    if (t.has_texcoords()) {
      const Vec2 ta = t.texcoords[k], tb = t.texcoords[t.next(k)];
      for (uint32_t i = 0; i < p; ++i) out.texcoords[size_t(p) * k + i] = ta + (tb - ta) * (double(i) / p);
    }
  }
  if (!t.face_material.empty()) out.face_materials = t.face_material;
  return build_corner_mesh(std::move(out), false);
}

void collapse_digons(CornerMeshInput& out, const std::vector<uint8_t>& remove_in) {
  const uint32_t F = uint32_t(out.face_offsets.size() - 1);
  const uint32_t NC = uint32_t(out.corner_vertex.size());
  std::vector<uint8_t> remove(F, 0);
  bool any = false;
  for (uint32_t f = 0; f < F; ++f) {
    if (!remove_in[f]) continue;
    const uint32_t a = out.face_offsets[f];
    if (out.face_offsets[f + 1] - a != 2) continue;
    if (out.corner_mate[a] == a + 1) continue;  // both sides are one edge: nothing to glue
    remove[f] = 1;
    any = true;
  }
  if (!any) return;
  std::vector<uint32_t> face_of(NC);
  for (uint32_t f = 0; f < F; ++f)
    for (uint32_t c = out.face_offsets[f]; c < out.face_offsets[f + 1]; ++c) face_of[c] = f;
  // New mates of surviving corners: walk through removed 2-gons (enter at one side,
  // leave by the other) until a surviving corner is reached.
  std::vector<uint32_t> new_index(NC, Mesh::kNone);
  uint32_t n = 0;
  for (uint32_t c = 0; c < NC; ++c)
    if (!remove[face_of[c]]) new_index[c] = n++;
  CornerMeshInput r;
  r.positions = std::move(out.positions);
  r.material_names = std::move(out.material_names);
  r.corner_vertex.reserve(n);
  r.corner_mate.reserve(n);
  if (!out.texcoords.empty()) r.texcoords.reserve(n);
  r.face_offsets.clear();
  r.face_offsets.push_back(0);
  for (uint32_t f = 0; f < F; ++f) {
    if (remove[f]) continue;
    for (uint32_t c = out.face_offsets[f]; c < out.face_offsets[f + 1]; ++c) {
      uint32_t m = out.corner_mate[c];
      while (remove[face_of[m]]) {
        const uint32_t b = out.face_offsets[face_of[m]];
        const uint32_t other = m == b ? b + 1 : b;
        m = out.corner_mate[other];
      }
      r.corner_vertex.push_back(out.corner_vertex[c]);
      r.corner_mate.push_back(new_index[m]);
      if (!out.texcoords.empty()) r.texcoords.push_back(out.texcoords[c]);
    }
    r.face_offsets.push_back(uint32_t(r.corner_vertex.size()));
    if (!out.face_materials.empty()) r.face_materials.push_back(out.face_materials[f]);
  }
  out = std::move(r);
}

}  // namespace topmod

namespace topmod {

double doo_sabin_weight(uint32_t n, uint32_t k) {
  if (k == 0) return 0.25 + 5.0 / (4.0 * n);
  return (3.0 + 2.0 * std::cos(2.0 * std::numbers::pi * k / n)) / (4.0 * n);
}

template <class T>
void doo_sabin_mask(const std::vector<T>& in, std::vector<T>& out) {
  const uint32_t n = uint32_t(in.size());
  out.assign(n, T{});
  thread_local std::vector<double> w;
  w.resize(n);
  for (uint32_t k = 0; k < n; ++k) w[k] = doo_sabin_weight(n, k);
  for (uint32_t i = 0; i < n; ++i) {
    T s{};
    for (uint32_t j = 0; j < n; ++j) s += in[j] * w[(j + n - i) % n];
    out[i] = s;
  }
}
template void doo_sabin_mask<Vec3>(const std::vector<Vec3>&, std::vector<Vec3>&);
template void doo_sabin_mask<Vec2>(const std::vector<Vec2>&, std::vector<Vec2>&);

}  // namespace topmod
