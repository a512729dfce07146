// Preservation schemes built directly from their corner layouts (see remesh/dense_mesh.h).
// Notation: x is an old corner, nx/pv its next/previous corner in its face, mt its
// mate, vt its vertex, ed its edge, fc its face.
#include "remesh/preservation.h"

#include "remesh/conversion_kit.h"
#include "remesh/dual.h"
#include "remesh/subdivision.h"

namespace topmod {

Mesh loop_style(const Mesh& m, const LoopStyleParams& p) {
  loop_style_params().check("loop-style", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, E = d.ne, F = d.nf, C = d.nc;
  const double lam = p.length;
  // Vertices: old [0,V), midpoint M_e = V+e. Faces: the central midpoint faces
  // (face f, corner x = M_ed(x)), then T_x = (vt x, M_ed(x), M_ed(pv x)) as face F+x.
  Output out(d, V + E, F + C, 4 * C);
  out.input_faces(d, 0, 0);
  out.uniform_faces(F, C, 3, C);
  std::vector<Vec3> acc(V);
  for (uint32_t x = 0; x < C; ++x) {
    const uint32_t e = d.ed[x];
    if (d.primary[x]) out.in.positions[V + e] = (d.p(x) + d.p(d.nx[x])) * 0.5;
    acc[d.vt[x]] += (d.p(x) + d.p(d.nx[x])) * 0.5;
  }
  for (uint32_t v = 0; v < V; ++v) {
    uint32_t deg = 0;
    const uint32_t y0 = d.vertex_corner[v];
    uint32_t y = y0;
    do {
      ++deg;
      y = d.next_around(y);
    } while (y != y0);
    out.in.positions[v] = d.pos[v] * lam + acc[v] * ((1.0 - lam) / double(deg));
  }
  for (uint32_t f = 0; f < F; ++f) {
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t n = d.nx[x], pv = d.pv[x];
      const Vec2 tm = (d.t(x) + d.t(n)) * 0.5, tpm = (d.t(pv) + d.t(x)) * 0.5;
      out.corner(x, V + d.ed[x], tm);
      const uint32_t b = C + 3 * x;
      out.corner(b, d.vt[x], d.t(x) * lam + (tm + tpm) * (0.5 * (1.0 - lam)));
      out.corner(b + 1, V + d.ed[x], tm);
      out.corner(b + 2, V + d.ed[pv], tpm);
      out.pair(x, C + 3 * n + 1);              // central M_x -> M_nx / T_nx: M_nx -> M_x
      out.pair(b, C + 3 * d.nx[d.mt[x]] + 2);  // half of edge x at vt x, both sides
      out.face_parent(f, f);
      out.face_parent(F + x, f);
    }
  }
  return std::move(out).finish(d);
}

Mesh dual_loop_style(const Mesh& m, const DualLoopStyleParams& p) {
  dual_loop_style_params().check("dual-loop-style", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, E = d.ne, F = d.nf, C = d.nc;
  const double tw = p.twist, a = p.weight;
  // Vertices: old [0,V), Q_x = V+x. Faces: the face copies (face f, corner x = Q_x);
  // the hexagon of edge e (vt c, Q_nx(c'), Q_c', vt c', Q_nx(c), Q_c) as face F+e.
  // Corner x owns hexagon positions base..base+2 = (vt nx x, Q_nx x, Q_x) with
  // base = 3 when x is the primary side c, else 0.
  Output out(d, V + C, F + E, C + 6 * E);
  out.input_faces(d, 0, 0);
  out.uniform_faces(F, E, 6, C);
  auto hex = [&](uint32_t x) { return C + 6 * d.ed[x] + (d.primary[x] ? 3 : 0); };
  std::vector<Vec3> mpos, qpos;
  std::vector<Vec2> mtex, qtex;
  std::vector<Vec2> corner_qtex(d.has_tex ? C : 0);
  conversion_kit::HoneycombMask mask;
  for (uint32_t f = 0; f < F; ++f) {
    const uint32_t b = d.face_begin[f], n = d.degree(f);
    mpos.resize(n);
    for (uint32_t k = 0; k < n; ++k) mpos[k] = d.p(b + k) * (1.0 - tw) + d.p(d.nx[b + k]) * tw;
    mask.apply(mpos, qpos);
    if (d.has_tex) {
      mtex.resize(n);
      for (uint32_t k = 0; k < n; ++k) mtex[k] = d.t(b + k) * (1.0 - tw) + d.t(d.nx[b + k]) * tw;
      mask.apply(mtex, qtex);
      for (uint32_t k = 0; k < n; ++k) corner_qtex[b + k] = qtex[k];
    }
    for (uint32_t k = 0; k < n; ++k) out.in.positions[V + b + k] = qpos[k];
    out.face_parent(f, f);
  }
  auto tq = [&](uint32_t x) { return d.has_tex ? corner_qtex[x] : Vec2{}; };
  std::vector<Vec3> acc(V);
  std::vector<uint32_t> cnt(V, 0);
  for (uint32_t x = 0; x < C; ++x) {
    acc[d.vt[x]] += out.in.positions[V + x];
    ++cnt[d.vt[x]];
    const uint32_t n = d.nx[x], h = hex(x);
    out.corner(x, V + x, tq(x));
    out.corner(h, d.vt[n], d.t(n) * (1.0 - a) + tq(n) * a);
    out.corner(h + 1, V + n, tq(n));
    out.corner(h + 2, V + x, tq(x));
    out.pair(x, h + 1);             // Q_x -> Q_nx in the copy / Q_nx -> Q_x in the hexagon
    out.pair(h + 2, hex(d.pv[x]));  // Q_x -> vt x / vt x -> Q_x (the spoke of x)
    if (d.primary[x]) out.face_parent(F + d.ed[x], d.fc[x]);
  }
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = acc[v] * (a / double(cnt[v])) + d.pos[v] * (1.0 - a);
  return std::move(out).finish(d);
}

Mesh dual_loop(const Mesh& m) {
  return around_point_spheres(m, [](const Mesh& x) { return dual(loop(dual(x))); });
}

Mesh dual_hexagon_preserving(const Mesh& m, const DualLoopStyleParams& p) {
  dual_loop_style_params().check("dual-hexagon-preserving", p);
  return around_point_spheres(m, [&](const Mesh& x) { return dual(dual_loop_style(dual(x), p)); });
}

Mesh checkerboard(const Mesh& m, const CheckerboardParams& p) {
  checkerboard_params().check("checkerboard", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, F = d.nf, C = d.nc;
  const double t = p.thickness;
  // Vertices: old [0,V), inset I_x = V+x, edge split S_x = V+C+x (on edge x at t|e|
  // from vt x). Faces: inset faces (face f, corner x = I_x);
  // E_x = (S_x, S_mt x, I_nx x, I_x) as face F+x (corners C+4x);
  // K_x = (vt x, S_x, I_x, S_mt(pv x)) as face F+C+x (corners 5C+4x).
  Output out(d, V + 2 * C, F + 2 * C, 9 * C);
  out.input_faces(d, 0, 0);
  out.uniform_faces(F, 2 * C, 4, C);
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  conversion_kit::FaceCornerGeometry g;
  std::vector<Vec2> itex(d.has_tex ? C : 0);
  for (uint32_t f = 0; f < F; ++f) {
    const uint32_t b = d.face_begin[f], n = d.degree(f);
    if (n >= 4) g.compute(d, f);
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t x = b + k;
      const Vec3 &pp = d.p(x), &pa = d.p(d.nx[x]), &pb = d.p(d.pv[x]);
      Vec3 q = pp + ((pb - pp) + (pa - pp)) * t;
      Vec2 tt = d.t(x) + ((d.t(d.pv[x]) - d.t(x)) + (d.t(d.nx[x]) - d.t(x))) * t;
      if (n >= 4 && g.winged[k]) {
        q = pp + unit(cross(g.normal[k], pa - pp)) * t;
      } else if (n >= 4 && g.concave[k]) {
        q = pp - ((pb - pp) + (pa - pp)) * t;
        tt = d.t(x) - ((d.t(d.pv[x]) - d.t(x)) + (d.t(d.nx[x]) - d.t(x))) * t;
      }
      out.in.positions[V + x] = q;
      out.in.positions[V + C + x] = pp + (pa - pp) * t;
      if (d.has_tex) itex[x] = tt;
    }
    out.face_parent(f, f);
  }
  auto ti = [&](uint32_t x) { return d.has_tex ? itex[x] : Vec2{}; };
  for (uint32_t x = 0; x < C; ++x) {
    const uint32_t n = d.nx[x], pv = d.pv[x], mx = d.mt[x];
    const uint32_t e = C + 4 * x, k = 5 * C + 4 * x;
    out.corner(x, V + x, ti(x));
    out.corner(e, V + C + x, d.t(x) * (1.0 - t) + d.t(n) * t);
    out.corner(e + 1, V + C + mx, d.t(x) * t + d.t(n) * (1.0 - t));
    out.corner(e + 2, V + n, ti(n));
    out.corner(e + 3, V + x, ti(x));
    out.corner(k, d.vt[x], d.t(x));
    out.corner(k + 1, V + C + x, d.t(x) * (1.0 - t) + d.t(n) * t);
    out.corner(k + 2, V + x, ti(x));
    out.corner(k + 3, V + C + d.mt[pv], d.t(x) * (1.0 - t) + d.t(pv) * t);
    out.pair(x, e + 2);                         // inset edge I_x -> I_nx
    if (d.primary[x]) out.pair(e, C + 4 * mx);  // middle piece of the old edge
    out.pair(e + 1, 5 * C + 4 * n + 2);         // S_mx -> I_nx / I_nx -> S_mx
    out.pair(e + 3, k + 1);                     // I_x -> S_x / S_x -> I_x
    out.pair(k, 5 * C + 4 * d.nx[mx] + 3);      // end piece of the old edge at vt x
    out.face_parent(F + x, d.fc[x]);
    out.face_parent(F + C + x, d.fc[x]);
  }
  return std::move(out).finish(d);
}

Mesh dual_checkerboard(const Mesh& m, const CheckerboardParams& p) {
  checkerboard_params().check("dual-checkerboard", p);
  return around_point_spheres(m, [&](const Mesh& x) { return dual(checkerboard(dual(x), p)); });
}

Mesh pentagon_preserving(const Mesh& m, const PentagonPreservingParams& p) {
  pentagon_preserving_params().check("pentagon-preserving", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, E = d.ne, F = d.nf, C = d.nc;
  const double s = p.scale;
  // Vertices: old [0,V), midpoint M_e = V+e, inner Q_x = V+E+x. Faces: the inner
  // faces (face f, corner x = Q_x); P_x = (M_ed(pv x), vt x, M_ed(x), Q_x, Q_pv x) as
  // face F+x (corners C+5x).
  Output out(d, V + E + C, F + C, 6 * C);
  out.input_faces(d, 0, 0);
  out.uniform_faces(F, C, 5, C);
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  for (uint32_t f = 0; f < F; ++f) {
    const Vec3 c = d.centroid(f);  // also the centroid of the face's midpoints
    const Vec2 tc = d.tex_centroid(f);
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t n = d.nx[x], pv = d.pv[x];
      const Vec3 mid = (d.p(x) + d.p(n)) * 0.5;
      if (d.primary[x]) out.in.positions[V + d.ed[x]] = mid;
      out.in.positions[V + E + x] = c + (mid - c) * s;
      const Vec2 tm = (d.t(x) + d.t(n)) * 0.5, tpm = (d.t(pv) + d.t(x)) * 0.5;
      const Vec2 tq = tc + (tm - tc) * s, tpq = tc + (tpm - tc) * s;
      const uint32_t b = C + 5 * x;
      out.corner(x, V + E + x, tq);
      out.corner(b, V + d.ed[pv], tpm);
      out.corner(b + 1, d.vt[x], d.t(x));
      out.corner(b + 2, V + d.ed[x], tm);
      out.corner(b + 3, V + E + x, tq);
      out.corner(b + 4, V + E + pv, tpq);
      out.pair(b + 1, C + 5 * d.nx[d.mt[x]]);  // half of edge x at vt x, both sides
      out.pair(b + 2, C + 5 * n + 4);          // M_x -> Q_x / Q_x -> M_x
      out.pair(b + 3, pv);                     // Q_x -> Q_pv / inner Q_pv -> Q_x
      out.face_parent(f, f);
      out.face_parent(F + x, f);
    }
  }
  return std::move(out).finish(d);
}

Mesh dual_pentagon_preserving(const Mesh& m, const PentagonPreservingParams& p) {
  pentagon_preserving_params().check("dual-pentagon-preserving", p);
  return around_point_spheres(m, [&](const Mesh& x) { return dual(pentagon_preserving(dual(x), p)); });
}

}  // namespace topmod
