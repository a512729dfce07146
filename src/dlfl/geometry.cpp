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

bool is_winged(const Vec3& p, const Vec3& a, const Vec3& b) {
  return length(unit(a - p) + unit(b - p)) < 1e-5;
}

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

// Newell's normal of the polygon: robust orientation for the concavity test.
Vec3 newell(const std::vector<Vec3>& p) {
  Vec3 n;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

Vec3 raw_corner_normal(const Mesh& m, CornerId c) {
  const Vec3& p = m.position(m.vertex(c));
  const Vec3& a = m.position(m.vertex(m.next(c)));
  const Vec3& b = m.position(m.vertex(m.prev(c)));
  return unit(cross(a - p, b - p));
}

}  // namespace

Vec3 corner_normal(const Mesh& m, CornerId c) {
  const FaceId f = m.face(c);
  const uint32_t deg = m.degree(f);
  if (deg < 3) return {};
  auto pos = [&](CornerId x) { return m.position(m.vertex(x)); };
  if (deg >= 4 && is_winged(pos(c), pos(m.next(c)), pos(m.prev(c)))) {
    // Search forward and backward alternately for the nearest non-winged corner.
    CornerId fwd = c, bwd = c;
    for (uint32_t i = 0; i < deg / 2 + 1; ++i) {
      fwd = m.next(fwd);
      if (!is_winged(pos(fwd), pos(m.next(fwd)), pos(m.prev(fwd)))) return corner_normal(m, fwd);
      bwd = m.prev(bwd);
      if (!is_winged(pos(bwd), pos(m.next(bwd)), pos(m.prev(bwd)))) return corner_normal(m, bwd);
    }
    return {};
  }
  Vec3 u = raw_corner_normal(m, c);
  if (deg >= 4) {
    const Vec3 p = pos(c), a = pos(m.next(c)), b = pos(m.prev(c));
    const Vec3 dir = unit(a - p) + unit(b - p);
    const std::vector<Vec3> poly = face_positions(m, f);
    double scale = 0;
    for (const Vec3& q : poly) scale = std::max(scale, distance(q, p));
    const Vec3 probe = p + unit(dir) * (scale * 1e-4);
    if (!inside_polygon(poly, probe, newell(poly))) u = -u;
  }
  return u;
}

Vec3 face_normal(const Mesh& m, FaceId f) {
  Vec3 s;
  for (CornerId c : m.face_corners(f)) s += corner_normal(m, c);
  return unit(s);
}

Vec3 vertex_normal(const Mesh& m, VertexId v) {
  if (m.is_point_sphere(v)) return {};
  Vec3 s;
  for (CornerId c : m.vertex_corners(v)) s += corner_normal(m, c);
  return unit(s);
}

double face_area(const Mesh& m, FaceId f) { return 0.5 * length(newell(face_positions(m, f))); }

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
