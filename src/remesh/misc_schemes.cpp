// Miscellaneous stellation schemes built directly from their corner layouts
// (see remesh/dense_mesh.h). Notation: x is an old corner, nx/pv its next/previous
// corner in its face, mt its mate, vt its vertex, ed its edge, fc its face.
#include "remesh/misc_schemes.h"

#include <algorithm>
#include <cmath>

#include "remesh/conversion_kit.h"

namespace topmod {

Mesh double_stellate_misc(const Mesh& m, const DoubleStellateMiscParams& p) {
  double_stellate_misc_params().check("double-stellate-misc", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, F = d.nf, C = d.nc;
  // Vertices: old [0,V), first-level apex c_f = V+f, second-level apex d_x = V+F+x
  // (of the fan triangle (c_f, p_x, p_nx)). Faces: the spoke quads
  // S_x = (d_x, c_f, d_pv x, p_x) as face x; the edge quads (d_c, vt c, d_c', vt c')
  // as face C+e, where corner x owns positions (d_x, vt x) at qb(x).
  Output out(d, V + F + C, C + d.ne, 4 * C + 4 * d.ne);
  out.uniform_faces(0, C + d.ne, 4, 0);
  auto qb = [&](uint32_t x) { return 4 * C + 4 * d.ed[x] + (d.primary[x] ? 0 : 2); };
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  conversion_kit::FaceCornerGeometry g;
  std::vector<Vec2> dtex(d.has_tex ? C : 0);
  for (uint32_t f = 0; f < F; ++f) {
    Vec3 c = d.centroid(f);
    const Vec2 tc = d.tex_centroid(f);
    if (p.height != 0.0) {
      g.compute(d, f);
      c += unit(g.mean_normal()) * p.height;
    }
    out.in.positions[V + f] = c;
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t n = d.nx[x];
      Vec3 dx = (c + d.p(x) + d.p(n)) / 3.0;
      if (p.curve != 0.0) dx += unit(cross(d.p(x) - c, d.p(n) - c)) * p.curve;
      out.in.positions[V + F + x] = dx;
      if (d.has_tex) dtex[x] = (tc + d.t(x) + d.t(n)) / 3.0;
    }
  }
  auto td = [&](uint32_t x) { return d.has_tex ? dtex[x] : Vec2{}; };
  for (uint32_t x = 0; x < C; ++x) {
    const uint32_t f = d.fc[x], pv = d.pv[x], b = 4 * x, q = qb(x);
    out.corner(b, V + F + x, td(x));
    out.corner(b + 1, V + f, d.tex_centroid(f));
    out.corner(b + 2, V + F + pv, td(pv));
    out.corner(b + 3, d.vt[x], d.t(x));
    out.corner(q, V + F + x, td(x));
    out.corner(q + 1, d.vt[x], d.t(x));
    out.pair(b, 4 * d.nx[x] + 1);       // d_x -> c_f / c_f -> d_x
    out.pair(b + 2, qb(d.mt[pv]) + 1);  // d_pv -> p_x / p_x -> d_pv
    out.pair(b + 3, q);                 // p_x -> d_x / d_x -> p_x
    out.face_parent(x, f);
    if (d.primary[x]) out.face_parent(C + d.ed[x], f);
  }
  return std::move(out).finish(d);
}

Mesh fractal(const Mesh& m, const FractalParams& p) {
  fractal_params().check("fractal", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, E = d.ne, F = d.nf, C = d.nc;
  // Vertices: old [0,V), midpoint M_e = V+e, apex a_f = V+E+f. Faces: the corner
  // triangles T_x = (vt x, M_x, M_pv x) as face x; the apex triangles
  // A_x = (a_f, M_x, M_nx x) as face C+x.
  Output out(d, V + E + F, 2 * C, 6 * C);
  out.uniform_faces(0, 2 * C, 3, 0);
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  auto mid = [&](uint32_t x) { return (d.p(x) + d.p(d.nx[x])) * 0.5; };
  conversion_kit::FaceCornerGeometry g;
  for (uint32_t f = 0; f < F; ++f) {
    const uint32_t b = d.face_begin[f], n = d.degree(f);
    g.compute(d, f);
    // In the split 2n-gon (v0 m0 v1 m1 ...), m_0 is at index 1; x is at index 1+n.
    const Vec3 m0 = mid(b), m1 = mid(d.nx[b]);
    const uint32_t ix = (1 + n) % (2 * n);
    const Vec3 xp = ix % 2 == 0 ? d.p(b + ix / 2) : mid(b + ix / 2);
    const double l1 = distance(m0, xp) / 2.0, l2 = distance(m0, m1);
    const double h = p.multiplier * std::sqrt(std::max(0.0, l2 * l2 - l1 * l1));
    out.in.positions[V + E + f] = d.centroid(f) + g.mean_normal() * h;
    const Vec2 tc = d.tex_centroid(f);
    for (uint32_t x = b; x < b + n; ++x) {
      const uint32_t nn = d.nx[x], pv = d.pv[x];
      if (d.primary[x]) out.in.positions[V + d.ed[x]] = mid(x);
      const Vec2 tm = (d.t(x) + d.t(nn)) * 0.5, tpm = (d.t(pv) + d.t(x)) * 0.5;
      const Vec2 tnm = (d.t(nn) + d.t(d.nx[nn])) * 0.5;
      const uint32_t t = 3 * x, a = 3 * C + 3 * x;
      out.corner(t, d.vt[x], d.t(x));
      out.corner(t + 1, V + d.ed[x], tm);
      out.corner(t + 2, V + d.ed[pv], tpm);
      out.corner(a, V + E + f, tc);
      out.corner(a + 1, V + d.ed[x], tm);
      out.corner(a + 2, V + d.ed[nn], tnm);
      out.pair(t, 3 * d.nx[d.mt[x]] + 2);   // half of edge x at vt x, both sides
      out.pair(t + 1, 3 * C + 3 * pv + 1);  // M_x -> M_pv / M_pv -> M_x
      out.pair(a, 3 * C + 3 * pv + 2);      // a_f -> M_x / M_x -> a_f
      out.face_parent(x, f);
      out.face_parent(C + x, f);
    }
  }
  return std::move(out).finish(d);
}

}  // namespace topmod
