#include "dlfl/geometry.h"

#include <algorithm>
#include <cmath>

namespace topmod {

Vec3 centroid(const Mesh& m, FaceId f) {
  Vec3 s;
  uint32_t n = 0;
  for (CornerId c : m.face_corners(f)) {
    s += m.position(m.vertex(c));
    ++n;
  }
  return n ? s / double(n) : s;
}

Vec3 centroid(const Mesh& m, const std::vector<VertexId>& vs) {
  Vec3 s;
  for (VertexId v : vs) s += m.position(v);
  return vs.empty() ? s : s / double(vs.size());
}

std::vector<Vec3> face_positions(const Mesh& m, FaceId f) {
  std::vector<Vec3> p;
  p.reserve(m.degree(f));
  for (CornerId c : m.face_corners(f)) p.push_back(m.position(m.vertex(c)));
  return p;
}

std::vector<VertexId> face_vertices(const Mesh& m, FaceId f) {
  std::vector<VertexId> p;
  p.reserve(m.degree(f));
  for (CornerId c : m.face_corners(f)) p.push_back(m.vertex(c));
  return p;
}

namespace {

bool is_winged(const Vec3& p, const Vec3& a, const Vec3& b) { return length(unit(a - p) + unit(b - p)) < 1e-5; }

// Even-odd test of q against the polygon, projected on the axis plane most
// orthogonal to the polygon's normal n.
bool inside_polygon(const std::vector<Vec3>& poly, const Vec3& q, const Vec3& n) {
  int drop = 0;
  if (std::fabs(n.y) > std::fabs(n[drop])) drop = 1;
  if (std::fabs(n.z) > std::fabs(n[drop])) drop = 2;
  const int i0 = drop == 0 ? 1 : 0, i1 = drop == 2 ? 1 : 2;
  bool in = false;
  const size_t k = poly.size();
  for (size_t i = 0, j = k - 1; i < k; j = i++) {
    const double xi = poly[i][i0], yi = poly[i][i1], xj = poly[j][i0], yj = poly[j][i1];
    if ((yi > q[i1]) != (yj > q[i1]) && q[i0] < (xj - xi) * (q[i1] - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

// A quad whose four turns, seen in the axis plane the concavity test projects on,
// all agree with the Newell normal is convex there: every probe of the test lies
// inside, so the ray casts can be skipped (the common case on quad meshes).
bool is_convex_quad(const std::vector<Vec3>& poly, const Vec3& nw) {
  int drop = 0;
  if (std::fabs(nw.y) > std::fabs(nw[drop])) drop = 1;
  if (std::fabs(nw.z) > std::fabs(nw[drop])) drop = 2;
  for (uint32_t k = 0; k < 4; ++k) {
    const Vec3& p = poly[k];
    if (!(cross(poly[(k + 1) % 4] - p, poly[(k + 3) % 4] - p)[drop] * nw[drop] > 0)) return false;
  }
  return true;
}

}  // namespace

namespace {
// One side a -> b of Newell's sum.
inline void add_newell_side(Vec3& n, const Vec3& a, const Vec3& b) {
  n.x += (a.y - b.y) * (a.z + b.z);
  n.y += (a.z - b.z) * (a.x + b.x);
  n.z += (a.x - b.x) * (a.y + b.y);
}
}  // namespace

Vec3 newell_normal(const std::vector<Vec3>& p) {
  Vec3 n;
  for (size_t i = 0; i < p.size(); ++i) add_newell_side(n, p[i], p[(i + 1) % p.size()]);
  return n;
}

Vec3 newell_normal(const Mesh& m, FaceId f) {
  Vec3 n;
  for (CornerId c : m.face_corners(f)) add_newell_side(n, m.position(m.vertex(c)), m.position(m.vertex(m.next(c))));
  return n;
}

void polygon_corner_normals(const std::vector<Vec3>& poly, PolygonCornerNormals& out) {
  const size_t n = poly.size();
  out.normal.assign(n, Vec3{});
  out.concave.assign(n, 0);
  out.winged.assign(n, 0);
  if (n < 3) return;
  const Vec3 nw = n >= 4 ? newell_normal(poly) : Vec3{};
  const bool convex_quad = n == 4 && is_convex_quad(poly, nw);
  bool any_winged = false;
  for (size_t k = 0; k < n; ++k) {
    const Vec3& p = poly[k];
    const Vec3& a = poly[k + 1 == n ? 0 : k + 1];
    const Vec3& b = poly[k == 0 ? n - 1 : k - 1];
    if (n >= 4 && is_winged(p, a, b)) {
      out.winged[k] = 1;
      any_winged = true;
      continue;
    }
    Vec3 u = unit(cross(a - p, b - p));
    if (n >= 4 && !convex_quad) {
      // Concave when a point moved a tiny way into the corner's angle lies outside.
      double scale = 0;
      for (const Vec3& q : poly) scale = std::max(scale, distance(q, p));
      const Vec3 probe = p + unit(unit(a - p) + unit(b - p)) * (scale * 1e-4);
      if (!inside_polygon(poly, probe, nw)) {
        u = -u;
        out.concave[k] = 1;
      }
    }
    out.normal[k] = u;
  }
  if (!any_winged) return;
  // A winged corner takes the normal of the nearest non-winged corner, searching
  // forward and backward alternately.
  for (size_t k = 0; k < n; ++k) {
    if (!out.winged[k]) continue;
    size_t fwd = k, bwd = k;
    for (size_t i = 0; i < n / 2 + 1; ++i) {
      fwd = fwd + 1 == n ? 0 : fwd + 1;
      if (!out.winged[fwd]) {
        out.normal[k] = out.normal[fwd];
        break;
      }
      bwd = bwd == 0 ? n - 1 : bwd - 1;
      if (!out.winged[bwd]) {
        out.normal[k] = out.normal[bwd];
        break;
      }
    }
  }
}

Vec3 polygon_normal(const std::vector<Vec3>& poly) {
  PolygonCornerNormals cn;
  polygon_corner_normals(poly, cn);
  Vec3 s;
  for (const Vec3& u : cn.normal) s += u;
  return unit(s);
}

Vec3 corner_normal(const Mesh& m, CornerId c) {
  const FaceId f = m.face(c);
  if (m.degree(f) < 3) return {};
  PolygonCornerNormals cn;
  polygon_corner_normals(face_positions(m, f), cn);
  uint32_t k = 0;
  for (CornerId x = m.first_corner(f); x != c; x = m.next(x)) ++k;
  return cn.normal[k];
}

Vec3 face_normal(const Mesh& m, FaceId f) { return polygon_normal(face_positions(m, f)); }

Vec3 vertex_normal(const Mesh& m, VertexId v) {
  if (m.is_point_sphere(v)) return {};
  Vec3 s;
  for (CornerId c : m.vertex_corners(v)) s += corner_normal(m, c);
  return unit(s);
}

double face_area(const Mesh& m, FaceId f) { return 0.5 * length(newell_normal(face_positions(m, f))); }

double signed_volume(const Mesh& m) {
  double vol = 0;
  for (FaceId f : m.faces()) {
    const std::vector<Vec3> p = face_positions(m, f);
    for (size_t i = 1; i + 1 < p.size(); ++i) vol += dot(p[0], cross(p[i], p[i + 1]));
  }
  return vol / 6.0;
}

Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(axis, v) * s + axis * (dot(axis, v) * (1 - c));
}

}  // namespace topmod
