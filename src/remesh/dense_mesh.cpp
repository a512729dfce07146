#include "remesh/dense_mesh.h"

#include "dlfl/errors.h"
#include "dlfl/mesh_records.h"

namespace topmod {

namespace {
constexpr uint32_t kNone = Mesh::kNone;
}

Vec3 DenseMesh::centroid(uint32_t f) const {
  Vec3 s;
  for (uint32_t x = face_begin[f]; x < face_begin[f + 1]; ++x) s += pos[vt[x]];
  return s / double(degree(f));
}

Vec2 DenseMesh::tex_centroid(uint32_t f) const {
  if (!has_tex) return {};
  Vec2 s;
  for (uint32_t x = face_begin[f]; x < face_begin[f + 1]; ++x) s += tex[x];
  return s / double(degree(f));
}

DenseMesh dense_view(const Mesh& m) {
  DenseMesh d;
  const auto& cr = m.corner_records();
  const auto& fr = m.face_records();
  const auto& vc = m.vertex_corner_records();
  const auto& positions = m.positions();
  d.has_tex = m.has_texcoords();
  d.has_face_attrs = m.has_face_attributes();
  d.source = &m;

  // Vertices in slot order, point-spheres set aside (they are met again as faces). The
  // numbering is the identity when there are neither dead vertex slots nor point-spheres
  // (found from the face records: a scan of the corners per vertex would be a random
  // access per vertex).
  const bool spheres = has_point_spheres(m);
  const bool identity = !spheres && m.free_vertices().empty();
  std::vector<uint32_t> vertex_map;
  if (identity) {
    d.nv = uint32_t(m.num_vertices());
    d.pos.assign(positions.begin(), positions.begin() + d.nv);
  } else {
    vertex_map.assign(m.vertex_capacity(), kNone);
    std::vector<uint8_t> sphere(spheres ? m.vertex_capacity() : 0, 0);
    if (spheres)
      for (const Mesh::FaceRecord& f : fr)
        if (f.first != kNone && f.size == 1 && !record_has_mate(cr[f.first])) sphere[cr[f.first].vertex] = 1;
    d.pos.reserve(m.num_vertices());
    for (uint32_t v = 0; v < vc.size(); ++v) {
      if (vc[v] == kNone || (spheres && sphere[v])) continue;
      vertex_map[v] = d.nv++;
      d.pos.push_back(positions[v]);
    }
  }

  // Faces in slot order; corners face by face from each face's first corner. When the
  // input already stores them so (a compact mesh made by a builder, e.g. every scheme's
  // output), dense corner numbers are slot numbers and no corner map is needed.
  bool in_order = !spheres && m.is_compact();
  for (uint32_t f = 0, k = 0; in_order && f < fr.size(); ++f) {
    const uint32_t first = fr[f].first, end = k + fr[f].size;
    in_order = first == k;
    for (; in_order && k + 1 < end; ++k) in_order = cr[k].next == k + 1;
    in_order = in_order && cr[k].next == first;
    ++k;
  }
  std::vector<uint32_t> corner_map(in_order ? 0 : m.corner_capacity(), kNone);
  const size_t nc = m.num_corners();
  d.face_begin.reserve(m.num_faces() + 1);
  d.face_begin.push_back(0);
  d.orig_face.reserve(m.num_faces());
  d.vt.resize(nc);
  d.fc.resize(nc);
  d.nx.resize(nc);
  d.pv.resize(nc);
  d.orig_corner.resize(nc);
  if (d.has_tex) d.tex.resize(nc);
  uint32_t x = 0;
  for (uint32_t f = 0; f < fr.size(); ++f) {
    const uint32_t first = fr[f].first, n = fr[f].size;
    if (first == kNone) continue;
    if (n == 1 && !record_has_mate(cr[first])) {
      d.ps_pos.push_back(positions[cr[first].vertex]);
      d.ps_tex.push_back(m.texcoord(CornerId(first)));
      d.ps_face.push_back(FaceId(f));
      continue;
    }
    const uint32_t df = d.nf++;
    d.orig_face.push_back(FaceId(f));
    const uint32_t b = x;
    uint32_t c = first;
    for (uint32_t k = 0; k < n; ++k, ++x) {
      if (!in_order) corner_map[c] = x;
      d.vt[x] = identity ? cr[c].vertex : vertex_map[cr[c].vertex];
      d.fc[x] = df;
      d.nx[x] = x + 1;
      d.pv[x] = x - 1;
      d.orig_corner[x] = CornerId(c);
      if (d.has_tex) d.tex[x] = m.texcoord(CornerId(c));
      c = cr[c].next;
    }
    d.nx[x - 1] = b;
    d.pv[b] = x - 1;
    d.face_begin.push_back(x);
  }
  d.nc = x;
  d.vt.resize(x), d.fc.resize(x), d.nx.resize(x), d.pv.resize(x), d.orig_corner.resize(x);
  if (d.has_tex) d.tex.resize(x);

  // Mates and edges: an edge is numbered at its primary side, in dense corner order (and
  // the number written to both sides at once: no second pass through the mates).
  d.mt.resize(x);
  d.ed.resize(x);
  d.primary.resize(x);
  d.edge_corner.reserve(x / 2);
  d.vertex_corner.assign(d.nv, kNone);
  for (uint32_t y = 0; y < x; ++y) {
    const Mesh::CornerRecord& r = cr[d.orig_corner[y].idx];
    const uint32_t my = in_order ? record_mate(r) : corner_map[record_mate(r)];
    d.mt[y] = my;
    d.primary[y] = record_is_primary(r) ? 1 : 0;
    if (d.primary[y]) {
      d.ed[y] = d.ed[my] = d.ne++;
      d.edge_corner.push_back(y);
    }
  }
  for (uint32_t y = x; y-- > 0;) d.vertex_corner[d.vt[y]] = y;  // the lowest corner wins
  return d;
}

std::vector<Vec3> face_centroids(const DenseMesh& d) {
  std::vector<Vec3> c(d.nf);
  for (uint32_t f = 0; f < d.nf; ++f) c[f] = d.centroid(f);
  return c;
}

std::vector<Vec2> face_texcoord_centroids(const DenseMesh& d) {
  std::vector<Vec2> c;
  if (!d.has_tex) return c;
  c.resize(d.nf);
  for (uint32_t f = 0; f < d.nf; ++f) c[f] = d.tex_centroid(f);
  return c;
}

VertexBlocks vertex_blocks(const DenseMesh& d, bool forward) {
  VertexBlocks b;
  b.offset.resize(size_t(d.nv) + 1);
  b.position.resize(d.nc);
  b.order.resize(d.nc);
  uint32_t o = 0;
  for (uint32_t v = 0; v < d.nv; ++v) {
    b.offset[v] = o;
    const uint32_t start = d.vertex_corner[v];
    uint32_t k = start, i = 0;
    do {
      b.position[k] = i++;
      b.order[o++] = k;
      k = forward ? d.next_around(k) : d.prev_around(k);
    } while (k != start);
  }
  b.offset[d.nv] = o;
  return b;
}

CornerMeshInput begin_output(const DenseMesh& d, size_t vertices, size_t faces, size_t corners) {
  const size_t nps = d.ps_pos.size();
  CornerMeshInput out;
  out.positions.reserve(vertices + nps);
  out.positions.resize(vertices);
  out.face_offsets.reserve(faces + nps + 1);
  out.face_offsets.resize(faces + 1);
  out.corner_vertex.reserve(corners + nps);
  out.corner_vertex.resize(corners);
  out.corner_mate.reserve(corners + nps);
  out.corner_mate.resize(corners);
  if (d.has_tex) {
    out.texcoords.reserve(corners + nps);
    out.texcoords.resize(corners);
  }
  if (d.has_face_attrs) {
    out.face_parent.reserve(faces + nps);
    out.face_parent.resize(faces, kNone);
  }
  return out;
}

Mesh finish_output(CornerMeshInput&& out, const DenseMesh& d) {
  for (size_t i = 0; i < d.ps_pos.size(); ++i) {
    const uint32_t v = uint32_t(out.positions.size());
    out.positions.push_back(d.ps_pos[i]);
    out.corner_vertex.push_back(v);
    out.corner_mate.push_back(kNone);
    out.face_offsets.push_back(uint32_t(out.corner_vertex.size()));
    if (d.has_tex) out.texcoords.push_back(d.ps_tex[i]);
    if (d.has_face_attrs) out.face_parent.push_back(d.ps_face[i].idx);
  }
  if (d.has_face_attrs) {
    const size_t own = out.face_parent.size() - d.ps_face.size();
    for (size_t f = 0; f < own; ++f)
      if (out.face_parent[f] != kNone) out.face_parent[f] = d.orig_face[out.face_parent[f]].idx;
    out.parent_mesh = d.source;
  }
  return build_corner_mesh(std::move(out), /*check=*/false);
}

void require_min_degree(const Mesh& mesh, const DenseMesh& d, uint32_t min_degree, const std::string& scheme,
                        const std::string& why) {
  for (uint32_t f = 0; f < d.nf; ++f)
    if (d.degree(f) < min_degree)
      throw InvalidInput(scheme + ": face " + std::to_string(rank_of(mesh, d.orig_face[f])) + " has " +
                         std::to_string(d.degree(f)) + " corner(s); " + why);
}

bool has_point_spheres(const Mesh& m) {
  const auto& cr = m.corner_records();
  for (const Mesh::FaceRecord& f : m.face_records())
    if (f.first != kNone && f.size == 1 && !record_has_mate(cr[f.first])) return true;
  return false;
}

Mesh around_point_spheres(const Mesh& m, const std::function<Mesh(const Mesh&)>& scheme) {
  if (!has_point_spheres(m)) return scheme(m);
  std::vector<VertexId> spheres;
  for (VertexId v : m.vertices())
    if (m.is_point_sphere(v)) spheres.push_back(v);
  Mesh rest = m;
  std::vector<Vec3> pos;
  std::vector<Vec2> tex;
  std::vector<uint32_t> mat;
  for (VertexId v : spheres) {
    const CornerId c = m.corner(v);
    pos.push_back(m.position(v));
    tex.push_back(m.texcoord(c));
    mat.push_back(m.material(m.face(c)));
    rest.delete_vertex(v);
  }
  Mesh out = scheme(rest);
  for (size_t i = 0; i < pos.size(); ++i) {
    const CreateVertexResult r = out.create_vertex(pos[i]);
    if (out.has_texcoords()) out.set_texcoord(r.corner, tex[i]);
    if (mat[i] != 0) {
      const uint32_t k = out.add_material(m.material_names()[mat[i]]);
      out.set_material(r.face, k);
    }
  }
  return out;
}

Mesh split_all_edges(const Mesh& mesh, uint32_t pieces) {
  if (pieces < 1) throw InvalidInput("split edges: the number of pieces must be at least 1");
  if (pieces == 1) return mesh;
  const DenseMesh d = dense_view(mesh);
  const uint32_t p = pieces, s = pieces - 1;
  CornerMeshInput out = begin_output(d, size_t(d.nv) + size_t(s) * d.ne, d.nf, size_t(p) * d.nc);
  std::copy(d.pos.begin(), d.pos.end(), out.positions.begin());
  for (uint32_t e = 0; e < d.ne; ++e) {
    const uint32_t k = d.edge_corner[e];
    const Vec3& a = d.p(k);
    const Vec3& b = d.p(d.mt[k]);
    for (uint32_t i = 1; i < p; ++i) out.positions[d.nv + size_t(s) * e + (i - 1)] = lerp(a, b, double(i) / p);
  }
  for (uint32_t f = 0; f <= d.nf; ++f) out.face_offsets[f] = p * d.face_begin[f];
  for (uint32_t k = 0; k < d.nc; ++k) {
    const uint32_t e = d.ed[k], m = d.mt[k];
    for (uint32_t i = 0; i < p; ++i) {
      const size_t o = size_t(p) * k + i;
      out.corner_vertex[o] = i == 0 ? d.vt[k] : d.nv + s * e + (d.primary[k] ? i - 1 : p - i - 1);
      out.corner_mate[o] = p * m + (p - 1 - i);
    }
    if (d.has_tex) {
      const Vec2 ta = d.tex[k], tb = d.tex[d.nx[k]];
      for (uint32_t i = 0; i < p; ++i) out.texcoords[size_t(p) * k + i] = ta + (tb - ta) * (double(i) / p);
    }
  }
  if (d.has_face_attrs)
    for (uint32_t f = 0; f < d.nf; ++f) out.face_parent[f] = f;
  return finish_output(std::move(out), d);
}

}  // namespace topmod
