// Conversion schemes built directly from their corner layouts (see remesh/dense_mesh.h).
// Notation: x is an old corner, nx/pv its next/previous corner in its face, mt its
// mate (the corner starting the other side of its edge), vt its vertex, fc its face.
#include "remesh/conversion.h"

#include "remesh/conversion_kit.h"
#include "remesh/dual.h"
#include "remesh/holes.h"

namespace topmod {

Mesh double_stellate(const Mesh& m, const DoubleStellateParams& p) {
  double_stellate_params().check("double-stellate", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, F = d.nf, C = d.nc;
  // Vertices: old [0,V), first-level apex c_f at V+f, second-level apex d_x at V+F+x.
  // Faces: per corner x the three triangles of its fan triangle (c_f, p_x, p_nx):
  //   A_x = (d_x, c_f, p_x), B_x = (d_x, p_x, p_nx), C_x = (d_x, p_nx, c_f),
  // as faces 3x, 3x+1, 3x+2 with corners 9x + 3k + j.
  Output out(d, V + F + C, 3 * C, 9 * C);
  out.uniform_faces(0, 3 * C, 3, 0);
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  conversion_kit::FaceCornerGeometry g;
  for (uint32_t f = 0; f < F; ++f) {
    const Vec3 c = d.centroid(f);
    const Vec2 tc = d.tex_centroid(f);
    Vec3 lift;
    if (p.offset != 0.0) {
      g.compute(d, f);
      lift = g.mean_normal() * p.offset;
    }
    out.in.positions[V + f] = c + lift;
    const uint32_t cf = V + f;
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t n = d.nx[x];
      const uint32_t dx = V + F + x;
      out.in.positions[dx] = (c + d.p(x) + d.p(n)) / 3.0;  // from the unmoved apex
      const Vec2 td = (tc + d.t(x) + d.t(n)) / 3.0;
      const uint32_t a = 9 * x, b = a + 3, cc = a + 6;
      out.corner(a, dx, td), out.corner(a + 1, cf, tc), out.corner(a + 2, d.vt[x], d.t(x));
      out.corner(b, dx, td), out.corner(b + 1, d.vt[x], d.t(x)), out.corner(b + 2, d.vt[n], d.t(n));
      out.corner(cc, dx, td), out.corner(cc + 1, d.vt[n], d.t(n)), out.corner(cc + 2, cf, tc);
      out.pair(a, cc + 2);                                 // d -> c_f  /  c_f -> d
      out.pair(a + 2, b);                                  // p_x -> d  /  d -> p_x
      out.pair(b + 2, cc);                                 // p_nx -> d /  d -> p_nx
      out.pair(cc + 1, 9 * n + 1);                         // p_nx -> c_f / c_f -> p_nx (A of the next corner)
      if (d.primary[x]) out.pair(b + 1, 9 * d.mt[x] + 4);  // the old edge, B of the mate
      for (uint32_t k = 0; k < 3; ++k) out.face_parent(3 * x + k, f);
    }
  }
  return std::move(out).finish(d);
}

Mesh dual_twelve_six_four(const Mesh& m, const TwelveSixFourParams& p) {
  twelve_six_four_params().check("dual-1264", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, E = d.ne, F = d.nf, C = d.nc;
  const double s = p.scale < 0 ? -p.scale : p.scale;
  // Vertices: a_x = 2x (third-point near vt x on edge x), b_x = 2x+1 (near vt nx x).
  // Faces: the face copies (faces [0,F), corner 2x = a_x, 2x+1 = b_x); the edge quads
  // (b_c, a_c, b_c', a_c') for c the primary side and c' its mate (faces F+e, corners
  // 2C + 4e); the vertex faces (a_y, b_pv(y), a_around(y), ...) (faces F+E+v).
  const uint32_t q0 = 2 * C, v0 = 2 * C + 4 * E;
  Output out(d, 2 * C, F + E + V, v0 + 2 * C);
  for (uint32_t f = 0; f <= F; ++f) out.in.face_offsets[f] = 2 * d.face_begin[f];
  out.uniform_faces(F, E, 4, q0);
  // Vertex faces: the k-th corner around v sits at vpos[y] = base + 2k.
  std::vector<uint32_t> vpos(C);
  {
    uint32_t base = v0;
    for (uint32_t v = 0; v < V; ++v) {
      out.in.face_offsets[F + E + v] = base;
      const uint32_t y0 = d.vertex_corner[v];
      uint32_t y = y0;
      do {
        vpos[y] = base;
        base += 2;
        y = d.next_around(y);
      } while (y != y0);
    }
    out.in.face_offsets[F + E + V] = base;
  }
  for (uint32_t f = 0; f < F; ++f) {
    const Vec3 c = d.centroid(f);
    const Vec2 tc = d.tex_centroid(f);
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t n = d.nx[x];
      const Vec3 a = (d.p(x) * 2.0 + d.p(n)) / 3.0, b = (d.p(x) + d.p(n) * 2.0) / 3.0;
      out.in.positions[2 * x] = c + (a - c) * s;
      out.in.positions[2 * x + 1] = c + (b - c) * s;
      const Vec2 ta = (d.t(x) * 2.0 + d.t(n)) / 3.0, tb = (d.t(x) + d.t(n) * 2.0) / 3.0;
      const Vec2 sa = tc + (ta - tc) * s, sb = tc + (tb - tc) * s;
      out.corner(2 * x, 2 * x, sa);
      out.corner(2 * x + 1, 2 * x + 1, sb);
      out.face_parent(f, f);
      // Edge quad (b_c, a_c, b_c', a_c') of the edge whose primary side is c.
      const uint32_t e = d.ed[x];
      const uint32_t qpos = d.primary[x] ? 0 : 2;  // where b_x -> a_x sits in the quad
      out.corner(q0 + 4 * e + qpos, 2 * x + 1, sb);
      out.corner(q0 + 4 * e + qpos + 1, 2 * x, sa);
      out.pair(2 * x, q0 + 4 * e + qpos);                        // a_x -> b_x / b_x -> a_x
      out.pair(2 * x + 1, vpos[n]);                              // b_x -> a_nx / a_nx -> b_x
      out.pair(q0 + 4 * e + qpos + 1, vpos[d.nx[d.mt[x]]] + 1);  // a_x -> b_x' / b_x' -> a_x
      if (d.primary[x]) out.face_parent(F + e, f);
      // Vertex face corners of the vertex vt x: a_x, then b_pv(x).
      out.corner(vpos[x], 2 * x, sa);
      out.corner(vpos[n] + 1, 2 * x + 1, sb);
      out.face_parent(F + E + d.vt[x], f);
    }
  }
  return std::move(out).finish(d);
}

Mesh twelve_six_four(const Mesh& m, const TwelveSixFourParams& p) {
  twelve_six_four_params().check("1264", p);
  return around_point_spheres(m, [&](const Mesh& x) { return dual(dual_twelve_six_four(dual(x), p)); });
}

Mesh stellate_edge_removal(const Mesh& m) {
  // Every old edge becomes a quad across it, half in each face: along a hole that quad
  // would be half hole, half surface.
  refuse_open_mesh(m, "stellate-edge-removal", "the quad made across each edge of a hole would lie half in it");
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, E = d.ne, F = d.nf;
  // Vertices: old [0,V), centroid c_f at V+f. Faces: one quad per edge,
  // (c_f, vt c, c_g, vt c') with c the primary side in f and c' its mate in g.
  Output out(d, V + F, E, 4 * E);
  out.uniform_faces(0, E, 4, 0);
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  for (uint32_t f = 0; f < F; ++f) {
    out.in.positions[V + f] = d.centroid(f);
    const Vec2 tc = d.tex_centroid(f);
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t e = d.ed[x];
      const uint32_t at = 4 * e + (d.primary[x] ? 0 : 2);  // corner c_f of spoke c_f -> vt x
      out.corner(at, V + f, tc);
      out.corner(at + 1, d.vt[x], d.t(x));
      // The spoke vt x -> c_f ends the quad of the edge before x.
      const uint32_t pe = d.ed[d.pv[x]];
      const uint32_t in_at = 4 * pe + (d.primary[d.pv[x]] ? 3 : 1);
      out.pair(at, in_at);
      if (d.primary[x]) out.face_parent(e, f);
    }
  }
  return std::move(out).finish(d);
}

Mesh pentagonalization(const Mesh& m, const PentagonalizationParams& p) {
  pentagonalization_params().check("pentagonalization", p);
  const DenseMesh d = dense_view(m);
  const uint32_t V = d.nv, F = d.nf, C = d.nc;
  const double o = p.offset;
  // Vertices: old [0,V), T_x = V+x (the trisection point of edge x nearest vt x),
  // centroid c_f = V+C+f. Faces: P_x = (c_f, T_x, T_mt(x), vt nx(x), T_nx(x)), face x.
  Output out(d, V + C + F, C, 5 * C);
  out.uniform_faces(0, C, 5, 0);
  for (uint32_t v = 0; v < V; ++v) out.in.positions[v] = d.pos[v];
  for (uint32_t f = 0; f < F; ++f) {
    const Vec3 c = d.centroid(f);
    const Vec2 tc = d.tex_centroid(f);
    out.in.positions[V + C + f] = c;
    for (uint32_t x = d.face_begin[f]; x < d.face_begin[f + 1]; ++x) {
      const uint32_t n = d.nx[x], mx = d.mt[x];
      // T_x is the spoke point of this face only: it moves toward c_f.
      const Vec3 t = (d.p(x) * 2.0 + d.p(n)) / 3.0;
      out.in.positions[V + x] = t + (c - t) * o;
      const Vec2 t1 = (d.t(x) * 2.0 + d.t(n)) / 3.0;
      const Vec2 t2 = (d.t(x) + d.t(n) * 2.0) / 3.0;
      const Vec2 t4 = (d.t(n) * 2.0 + d.t(d.nx[n])) / 3.0;
      const uint32_t b = 5 * x;
      out.corner(b, V + C + f, tc);
      out.corner(b + 1, V + x, t1 + (tc - t1) * o);
      out.corner(b + 2, V + mx, t2);
      out.corner(b + 3, d.vt[n], d.t(n));
      out.corner(b + 4, V + n, t4 + (tc - t4) * o);
      out.pair(b, 5 * d.pv[x] + 4);                   // c_f -> T_x / T_x -> c_f
      if (d.primary[x]) out.pair(b + 1, 5 * mx + 1);  // the middle third of edge x
      out.pair(b + 3, 5 * d.mt[n] + 2);               // vt nx -> T_nx / T_nx -> vt nx
      out.face_parent(x, f);
    }
  }
  return std::move(out).finish(d);
}

Mesh cubic_pentagonalization(const Mesh& m, const PentagonalizationParams& p) {
  pentagonalization_params().check("cubic-pentagonalization", p);
  return around_point_spheres(m, [&](const Mesh& x) { return dual(dual(pentagonalization(x, p))); });
}

Mesh dual_pentagonalization(const Mesh& m, const PentagonalizationParams& p) {
  pentagonalization_params().check("dual-pentagonalization", p);
  return around_point_spheres(m, [&](const Mesh& x) { return dual(pentagonalization(dual(x), p)); });
}

}  // namespace topmod
