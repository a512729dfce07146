#include "remesh/conversion_kit.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dlfl/errors.h"

namespace topmod::conversion_kit {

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
  std::vector<uint32_t> corner_map(m.corner_capacity(), kNone);
  std::vector<uint32_t> vertex_map(m.vertex_capacity(), kNone);
  d.has_tex = m.has_texcoords();
  d.material_names = m.material_names();
  const bool mats = m.has_materials();

  // Vertices in slot order, point-spheres set aside (they are met again as faces).
  d.pos.reserve(m.num_vertices());
  for (uint32_t v = 0; v < vc.size(); ++v) {
    if (vc[v] == kNone || cr[vc[v]].mate == kNone) continue;
    vertex_map[v] = d.nv++;
    d.pos.push_back(positions[v]);
  }

  // Faces in slot order; corners face by face from each face's first corner.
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
    if (n == 1 && cr[first].mate == kNone) {
      d.ps_pos.push_back(positions[cr[first].vertex]);
      d.ps_tex.push_back(m.texcoord(CornerId(first)));
      d.ps_material.push_back(m.material(FaceId(f)));
      continue;
    }
    const uint32_t df = d.nf++;
    d.orig_face.push_back(FaceId(f));
    if (mats) d.material.push_back(m.material(FaceId(f)));
    const uint32_t b = x;
    uint32_t c = first;
    for (uint32_t k = 0; k < n; ++k, ++x) {
      corner_map[c] = x;
      d.vt[x] = vertex_map[cr[c].vertex];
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

  // Mates and edges: an edge is numbered at its primary side, in dense corner order.
  d.mt.resize(x);
  d.ed.resize(x);
  d.primary.resize(x);
  d.vertex_corner.assign(d.nv, kNone);
  for (uint32_t y = 0; y < x; ++y) {
    const uint32_t mate = cr[d.orig_corner[y].idx].mate;
    d.mt[y] = corner_map[mate & Mesh::kIndexMask];
    d.primary[y] = (mate & Mesh::kPrimaryBit) ? 1 : 0;
    if (d.primary[y]) d.ed[y] = d.ne++;
    if (d.vertex_corner[d.vt[y]] == kNone) d.vertex_corner[d.vt[y]] = y;
  }
  for (uint32_t y = 0; y < x; ++y)
    if (!d.primary[y]) d.ed[y] = d.ed[d.mt[y]];
  return d;
}

Output::Output(const DenseMesh& d, size_t nv, size_t nf, size_t nc) {
  tex = d.has_tex;
  mat = !d.material.empty();
  const size_t nps = d.ps_pos.size();
  in.positions.resize(nv);
  in.positions.reserve(nv + nps);
  in.face_offsets.resize(nf + 1);
  in.face_offsets.reserve(nf + nps + 1);
  in.corner_vertex.resize(nc);
  in.corner_vertex.reserve(nc + nps);
  in.corner_mate.resize(nc);
  in.corner_mate.reserve(nc + nps);
  if (tex) in.texcoords.resize(nc);
  if (mat) in.face_materials.resize(nf);
}

void Output::uniform_faces(uint32_t f0, uint32_t count, uint32_t degree, uint32_t c0) {
  for (uint32_t i = 0; i <= count; ++i) in.face_offsets[f0 + i] = c0 + i * degree;
}

void Output::input_faces(const DenseMesh& d, uint32_t f0, uint32_t c0) {
  for (uint32_t f = 0; f <= d.nf; ++f) in.face_offsets[f0 + f] = c0 + d.face_begin[f];
}

Mesh finish_scheme(Output&& out, const DenseMesh& d) {
  CornerMeshInput& in = out.in;
  const bool any_ps_material = !d.ps_material.empty() && std::any_of(d.ps_material.begin(), d.ps_material.end(),
                                                                     [](uint32_t m) { return m != 0; });
  if (any_ps_material && !out.mat) {
    in.face_materials.assign(in.face_offsets.size() - 1, 0);
    out.mat = true;
  }
  for (size_t i = 0; i < d.ps_pos.size(); ++i) {
    const uint32_t v = uint32_t(in.positions.size());
    in.positions.push_back(d.ps_pos[i]);
    in.corner_vertex.push_back(v);
    in.corner_mate.push_back(kNone);
    in.face_offsets.push_back(uint32_t(in.corner_vertex.size()));
    if (out.tex) in.texcoords.push_back(d.ps_tex[i]);
    if (out.mat) in.face_materials.push_back(d.ps_material[i]);
  }
  if (out.mat) in.material_names = d.material_names;
  return build_corner_mesh(std::move(in), /*check=*/false);
}

void FaceCornerGeometry::compute(const DenseMesh& d, uint32_t f) {
  const uint32_t b = d.face_begin[f], n = d.degree(f);
  poly.resize(n);
  for (uint32_t k = 0; k < n; ++k) poly[k] = d.pos[d.vt[b + k]];
  polygon_corner_normals(poly, *this);
}

Vec3 FaceCornerGeometry::mean_normal() const {
  Vec3 s;
  for (const Vec3& u : normal) s += u;
  return normal.empty() ? s : s / double(normal.size());
}

Mesh around_point_spheres(const Mesh& m, const std::function<Mesh(const Mesh&)>& scheme) {
  std::vector<VertexId> spheres;
  for (VertexId v : m.vertices())
    if (m.is_point_sphere(v)) spheres.push_back(v);
  if (spheres.empty()) return scheme(m);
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

void HoneycombMask::prepare(size_t n) {
  if (n == n_) return;
  n_ = n;
  cos_.resize(n);
  sin_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const double th = 2.0 * M_PI * double(j) / double(n);
    cos_[j] = std::cos(th);
    sin_[j] = std::sin(th);
  }
}

template <class T>
void HoneycombMask::apply(const std::vector<T>& m, std::vector<T>& q) {
  const size_t n = m.size();
  q.resize(n);
  if (n == 1) {
    q[0] = m[0];
    return;
  }
  prepare(n);
  const double a = 1.0 / std::sqrt(2.0) - 0.25 + 5.0 / (4.0 * double(n));
  const double k = (1.0 - a) / (3.0 * double(n) - 5.0);
  T s{}, ca{}, sb{};
  for (size_t j = 0; j < n; ++j) {
    s += m[j];
    ca += m[j] * cos_[j];
    sb += m[j] * sin_[j];
  }
  // sum_(j != i) (3 + 2cos(th_i - th_j)) m_j = 3S + 2(cos th_i A + sin th_i B) - 5 m_i.
  for (size_t i = 0; i < n; ++i)
    q[i] = m[i] * a + (s * 3.0 + ca * (2.0 * cos_[i]) + sb * (2.0 * sin_[i]) + m[i] * -5.0) * k;
}

template void HoneycombMask::apply<Vec3>(const std::vector<Vec3>&, std::vector<Vec3>&);
template void HoneycombMask::apply<Vec2>(const std::vector<Vec2>&, std::vector<Vec2>&);

void check_range(const char* scheme, const char* param, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream o;
    o << scheme << ": parameter '" << param << "' = " << value << " is outside its range [" << lo << ", " << hi << "]";
    throw InvalidInput(o.str());
  }
}

}  // namespace topmod::conversion_kit
