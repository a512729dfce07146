#include "remesh/triangulation.h"

#include "remesh/dual.h"
#include "remesh/face_copy.h"
#include "remesh/remesh_common.h"

namespace topmod {

namespace {

// Faces marked in `fan` become n triangles (v(k), v(nx k), c_f), one per corner k, with
// corners 3 at o(k) = out_offset(f) + 3(k - off(f)) + {0: v(k) (side along the old edge),
// 1: v(nx k) (side -> c_f, mate the fan corner 2 of nx k), 2: c_f}; other faces are
// copied. S(k) = the output corner starting the old edge's side of corner k.
Mesh fan_faces(const DenseMesh& t, const std::vector<uint8_t>& fan) {
  std::vector<uint32_t> out_off(size_t(t.nf) + 1), apex(t.nf, Mesh::kNone);
  uint32_t corners = 0, faces = 0, apexes = 0;
  for (uint32_t f = 0; f < t.nf; ++f) {
    out_off[f] = corners;
    if (fan[f]) {
      corners += 3 * t.degree(f);
      faces += t.degree(f);
      apex[f] = t.nv + apexes++;
    } else {
      corners += t.degree(f);
      faces += 1;
    }
  }
  out_off[t.nf] = corners;
  CornerMeshInput out = begin_output(t, size_t(t.nv) + apexes, faces, corners);
  for (uint32_t v = 0; v < t.nv; ++v) out.positions[v] = t.pos[v];
  const std::vector<Vec3> c = face_centroids(t);
  const std::vector<Vec2> tc = face_texcoord_centroids(t);
  auto side = [&](uint32_t k) {
    const uint32_t f = t.fc[k];
    return out_off[f] + (fan[f] ? 3 : 1) * (k - t.face_begin[f]);
  };
  uint32_t fo = 0;
  out.face_offsets[0] = 0;
  for (uint32_t f = 0; f < t.nf; ++f) {
    const uint32_t b = t.face_begin[f], n = t.degree(f);
    if (!fan[f]) {
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t k = b + i, o = out_off[f] + i;
        out.corner_vertex[o] = t.vt[k];
        out.corner_mate[o] = side(t.mt[k]);
        if (t.has_tex) out.texcoords[o] = t.tex[k];
      }
      if (t.has_face_attrs) out.face_parent[fo] = f;
      out.face_offsets[++fo] = out_off[f] + n;
      continue;
    }
    out.positions[apex[f]] = c[f];
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t k = b + i, nx = b + (i + 1) % n, pv = b + (i + n - 1) % n;
      const uint32_t o = out_off[f] + 3 * i;
      out.corner_vertex[o + 0] = t.vt[k];
      out.corner_vertex[o + 1] = t.vt[nx];
      out.corner_vertex[o + 2] = apex[f];
      out.corner_mate[o + 0] = side(t.mt[k]);
      out.corner_mate[o + 1] = out_off[f] + 3 * (nx - b) + 2;
      out.corner_mate[o + 2] = out_off[f] + 3 * (pv - b) + 1;
      if (t.has_tex) {
        out.texcoords[o + 0] = t.tex[k];
        out.texcoords[o + 1] = t.tex[nx];
        out.texcoords[o + 2] = tc[f];
      }
      if (t.has_face_attrs) out.face_parent[fo] = f;
      out.face_offsets[++fo] = o + 3;
    }
  }
  return finish_output(std::move(out), t);
}

}  // namespace

Mesh triangulate(const Mesh& mesh) {
  const DenseMesh t = dense_view(mesh);
  std::vector<uint8_t> fan(t.nf);
  for (uint32_t f = 0; f < t.nf; ++f) fan[f] = t.degree(f) != 3;
  return fan_faces(t, fan);
}

Mesh stellate(const Mesh& mesh) {
  const DenseMesh t = dense_view(mesh);
  return fan_faces(t, std::vector<uint8_t>(t.nf, 1));
}

Mesh root3(const Mesh& mesh) { return dual(honeycomb(dual(mesh))); }

}  // namespace topmod
