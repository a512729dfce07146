#include "ops/elementary.h"

#include <string>

#include "dlfl/errors.h"
#include "dlfl/geometry.h"

namespace topmod {

SheetResult make_sheet(Mesh& m, const std::vector<Vec3>& points) {
  const size_t n = points.size();
  if (n < 2) throw InvalidInput("a sheet needs at least 2 points");
  SheetResult r;
  std::vector<CornerId> k(n);
  for (size_t i = 0; i < n; ++i) {
    auto cv = m.create_vertex(points[i]);
    r.vertices.push_back(cv.vertex);
    k[i] = cv.corner;
  }
  // A path p0 - p1 - .. - p(n-1): each join hangs the next point-sphere off the
  // previous one; k[i] ends up starting the side p_i -> p_(i-1).
  std::vector<CornerId> forward(n);  // the corner starting p_i -> p_(i+1)
  forward[0] = k[0];
  for (size_t i = 0; i + 1 < n; ++i) {
    auto r1 = m.insert_edge(k[i], k[i + 1]);
    if (i > 0) forward[i] = r1.c1_copy;
  }
  // Closing p(n-1) -> p0 splits the path's face into front and back.
  auto close = m.insert_edge(k[0], k[n - 1]);
  r.front = close.other_face;  // (p0 p1 .. p(n-1)), starting at k[0]
  r.back = close.face;         // (p(n-1) .. p1 p0*)
  m.set_first_corner(close.c1_copy);
  r.front_corners.resize(n);
  r.back_corners.resize(n);
  for (size_t i = 0; i + 1 < n; ++i) r.front_corners[i] = forward[i];
  r.front_corners[n - 1] = close.c2_copy;
  r.back_corners[0] = close.c1_copy;
  for (size_t i = 1; i < n; ++i) r.back_corners[i] = k[i];
  return r;
}

SplitEdgeResult split_edge(Mesh& m, EdgeId e, const Vec3& p) {
  // e = u-v with primary side a (u -> v, face F1) and side b (v -> u, face F2).
  //  1. a point-sphere w;  2. join(b, w): a dangling edge v-w inside F2;
  //  3. join(w, next(b)): cuts the triangle (w v u) off F2, which now runs v -> w -> u;
  //  4. delete e: the triangle merges into F1 (the primary side's face survives),
  //     which now runs u -> w -> v. Both faces keep their ids.
  const CornerId a = m.side(e, 0), b = m.side(e, 1);
  const CornerId na = m.next(a), nb = m.next(b);
  const Vec2 ta = m.texcoord(a), tna = m.texcoord(na), tb = m.texcoord(b), tnb = m.texcoord(nb);
  const Vec3 an = m.normal(a), nan = m.normal(na), bn = m.normal(b), nbn = m.normal(nb);

  auto w = m.create_vertex(p);
  auto j1 = m.insert_edge(b, w.corner);   // F2: (b* w b nb ..), b* runs v -> w
  auto j2 = m.insert_edge(w.corner, nb);  // F2 keeps (nb .. b* w*); triangle (w b nb*)
  m.delete_edge(e, false);                // F1: (.. nb* w na ..)
  SplitEdgeResult r;
  r.vertex = w.vertex;
  r.first = j2.edge;   // w-u
  r.second = j1.edge;  // v-w
  const CornerId w_in_f1 = w.corner, u_in_f1 = j2.c2_copy, w_in_f2 = j2.c1_copy;
  r.first_side = u_in_f1;
  r.second_side = j1.c1_copy;  // b*, at v in F2
  if (m.has_texcoords()) {
    m.set_texcoord(u_in_f1, ta);
    m.set_texcoord(w_in_f1, (ta + tna) * 0.5);
    m.set_texcoord(w_in_f2, (tb + tnb) * 0.5);
  }
  if (m.has_normals()) {
    m.set_normal(u_in_f1, an);
    m.set_normal(w_in_f1, (an + nan) * 0.5);
    m.set_normal(w_in_f2, (bn + nbn) * 0.5);
  }
  return r;
}

bool equalize_degrees(Mesh& m, CornerId& a, CornerId& b) {
  FaceId fa = m.face(a), fb = m.face(b);
  if (fa == fb) return false;
  while (m.degree(fa) != m.degree(fb)) {
    const bool a_small = m.degree(fa) < m.degree(fb);
    const CornerId start = a_small ? a : b;
    const FaceId small = m.face(start), other = a_small ? fb : fa;
    CornerId best;
    double best_len = -1;
    CornerId c = start;
    do {
      const CornerId mt = m.mate(c);
      const bool shared = mt.valid() && m.face(mt) == other;
      if (!shared) {
        const double len = distance(m.position(m.vertex(c)), m.position(m.vertex(m.next(c))));
        if (len > best_len) {
          best_len = len;
          best = c;
        }
      }
      c = m.next(c);
    } while (c != start);
    if (!best.valid()) return false;
    const EdgeId e = m.edge(best);
    const CornerId s0 = m.side(e, 0), s1 = m.side(e, 1);
    auto r = split_edge(m, e, (m.position(m.vertex(best)) + m.position(m.vertex(m.next(best)))) * 0.5);
    for (CornerId* x : {&a, &b}) {
      if (*x == s0)
        *x = r.first_side;
      else if (*x == s1)
        *x = r.second_side;
    }
    fa = m.face(a);
    fb = m.face(b);
    (void)small;
  }
  return true;
}

BridgeResult bridge(Mesh& m, CornerId a0, CornerId b0, bool triangulate) {
  if (!m.is_alive(a0) || !m.is_alive(b0)) throw InvalidInput("bridge: a corner does not exist");
  if (m.face(a0) == m.face(b0))
    throw InvalidInput("bridge: both corners lie in the same face " + std::to_string(m.face(a0).idx));
  if (m.is_point_sphere(m.face(a0)) || m.is_point_sphere(m.face(b0)))
    throw InvalidInput("bridge: a point-sphere has no face to bridge");
  if (m.degree(m.face(a0)) != m.degree(m.face(b0)) && !equalize_degrees(m, a0, b0))
    throw InvalidInput(
        "bridge: the faces' degrees cannot be equalised (every edge of the smaller face is shared with the other)");
  const uint32_t n = m.degree(m.face(a0));
  std::vector<CornerId> as(n), bs(n);
  for (uint32_t k = 0; k < n; ++k) {
    as[k] = k == 0 ? a0 : m.next(as[k - 1]);
    bs[k] = k == 0 ? b0 : m.prev(bs[k - 1]);
  }
  BridgeResult r;
  // The first join merges A and B; each later join (a_k, b_k) cuts the quad Q_(k-1)
  // off the remaining face, which keeps the original corners a_k.., b_k...
  auto first = m.insert_edge(as[0], bs[0]);
  r.edges.push_back(first.edge);
  for (uint32_t k = 1; k < n; ++k) {
    auto j = m.insert_edge(as[k], bs[k]);
    r.edges.push_back(j.edge);
    r.faces.push_back(j.face);  // (b_k, .., a_(k-1), a_k*): Q_(k-1)
  }
  r.faces.push_back(m.face(as[n - 1]));  // what remains is Q_(n-1)
  if (triangulate) {
    // Split each quad (a_k a_k+1 b_k+1 b_k) by the diagonal a_k+1 - b_k.
    std::vector<FaceId> quads = r.faces;
    r.faces.clear();
    for (uint32_t k = 0; k < n; ++k) {
      const FaceId q = quads[k];
      CornerId ca, cb;
      for (CornerId c : m.face_corners(q)) {
        if (m.vertex(c) == m.vertex(as[(k + 1) % n])) ca = c;
        if (m.vertex(c) == m.vertex(bs[k])) cb = c;
      }
      auto d = m.insert_edge(ca, cb);
      r.faces.push_back(d.face);
      r.faces.push_back(d.other_face);
    }
  }
  return r;
}

ConnectSidesResult connect_sides(Mesh& m, CornerId c1, CornerId c2, bool check) {
  const CornerId n1 = m.next(c1), n2 = m.next(c2);
  auto adjacent = [&](CornerId x, CornerId y) { return m.face(x) == m.face(y) && (m.next(x) == y || m.next(y) == x); };
  ConnectSidesResult r;
  if (!(check && adjacent(c1, n2))) r.first = m.insert_edge(c1, n2).edge;
  if (!(check && adjacent(n1, c2))) r.second = m.insert_edge(n1, c2).edge;
  return r;
}

std::vector<EdgeId> corner_cut(Mesh& m, VertexId v) {
  std::vector<CornerId> cs;
  for (CornerId c : m.vertex_corners(v)) cs.push_back(c);
  std::vector<EdgeId> out;
  for (CornerId c : cs) out.push_back(m.insert_edge(m.prev(c), m.next(c)).edge);
  return out;
}

FanResult fan(Mesh& m, FaceId f, const Vec3& apex) {
  FanResult r;
  auto p = m.create_vertex(apex);
  r.apex = p.vertex;
  m.insert_edge(m.first_corner(f), p.corner);
  CornerId a = p.corner;
  while (m.degree(m.face(a)) > 3) {
    auto j = m.insert_edge(a, m.next(m.next(a)));
    r.faces.push_back(j.other_face);  // the triangle (apex, p_i, p_i+1)
    a = j.c1_copy;
  }
  r.faces.push_back(m.face(a));
  return r;
}

}  // namespace topmod
