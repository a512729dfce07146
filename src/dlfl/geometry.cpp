#include "dlfl/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
  // No modulo: this runs for every face of every drawn mesh (FaceTriangulator).
  for (size_t i = 0, d = p.size(); i < d; ++i) add_newell_side(n, p[i], p[i + 1 == d ? 0 : i + 1]);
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

ShadingNormals shading_normals(const Mesh& m, double crease_degrees) {
  ShadingNormals out;
  out.corner.assign(m.corner_capacity(), Vec3{});
  out.face_smooth.assign(m.face_capacity(), 0);
  std::vector<Vec3> fn(m.face_capacity());
  std::vector<uint8_t> shaded(m.face_capacity(), 0);
  std::vector<double> angle(m.corner_capacity(), 0.0);
  for (FaceId f : m.faces()) {
    if (m.degree(f) < 3 || m.is_boundary(f)) continue;
    shaded[f.idx] = 1;
    fn[f.idx] = face_normal(m, f);
    for (CornerId c : m.face_corners(f)) {
      const Vec3 p = m.position(m.vertex(c));
      const Vec3 a = unit(m.position(m.vertex(m.next(c))) - p), b = unit(m.position(m.vertex(m.prev(c))) - p);
      angle[c.idx] = std::acos(std::clamp(dot(a, b), -1.0, 1.0));
    }
  }
  // Below this cosine of the angle between two face normals, their edge is a crease.
  const bool all_flat = !(crease_degrees > 0), all_smooth = crease_degrees >= 180;
  const double min_cos = std::cos(crease_degrees * std::numbers::pi / 180);
  auto smooth_between = [&](CornerId a, CornerId b) {  // b = next_around_vertex(a)
    const uint32_t fa = m.face(a).idx, fb = m.face(b).idx;
    if (!shaded[fa] || !shaded[fb] || all_flat) return false;
    // Smoothing groups (OBJ `s`) split where they differ and around a face that is off.
    if (m.has_smoothing_groups()) {
      const uint32_t ga = m.smoothing_group(FaceId(fa)), gb = m.smoothing_group(FaceId(fb));
      if (ga == 0 || ga != gb) return false;
    }
    if (length(fn[fa]) < 0.5 || length(fn[fb]) < 0.5) return false;
    return all_smooth || dot(fn[fa], fn[fb]) > min_cos;
  };
  std::vector<CornerId> ring;
  std::vector<uint8_t> joined;  // joined[i]: ring[i] and ring[i + 1] are smoothed together
  for (VertexId v : m.vertices()) {
    if (m.is_point_sphere(v)) continue;
    ring.clear();
    for (CornerId c : m.vertex_corners(v)) ring.push_back(c);
    const size_t n = ring.size();
    joined.assign(n, 0);
    size_t start = n;  // a corner that starts a group: the one after a crease
    for (size_t i = 0; i < n; ++i) {
      joined[i] = smooth_between(ring[i], ring[(i + 1) % n]) ? 1 : 0;
      if (!joined[i] && start == n) start = (i + 1) % n;
    }
    Vec3 fallback_v;  // the vertex normal, made on first need
    auto assign = [&](size_t from, size_t count) {
      Vec3 s;
      for (size_t k = 0; k < count; ++k) {
        const CornerId c = ring[(from + k) % n];
        if (shaded[m.face(c).idx]) s += angle[c.idx] * fn[m.face(c).idx];
      }
      for (size_t k = 0; k < count; ++k) {
        const CornerId c = ring[(from + k) % n];
        Vec3 u = unit(s);
        if (!(length(u) > 0.5)) u = fn[m.face(c).idx];
        if (!(length(u) > 0.5)) {
          if (!(length(fallback_v) > 0.5)) fallback_v = vertex_normal(m, v);
          u = length(fallback_v) > 0.5 ? fallback_v : Vec3(0, 0, 1);
        }
        out.corner[c.idx] = u;
        if (count > 1) out.face_smooth[m.face(c).idx] = 1;
      }
    };
    if (start == n) {  // no crease around the vertex: one group
      assign(0, n);
      continue;
    }
    size_t from = start, count = 0;
    for (size_t k = 0; k < n; ++k) {
      const size_t i = (start + k) % n;
      ++count;
      if (!joined[i]) {
        assign(from, count);
        from = (i + 1) % n;
        count = 0;
      }
    }
  }
  return out;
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

namespace {

void fan(size_t d, std::vector<LocalTriangle>& out) {
  for (uint32_t i = 1; i + 1 < d; ++i) out.push_back({0, i, i + 1});
}

struct P2 {
  double x, y;
};

double cross2(const P2& a, const P2& b, const P2& c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// p inside triangle abc (counter-clockwise) or on its boundary, to within eps.
bool in_triangle(const P2& p, const P2& a, const P2& b, const P2& c, double eps) {
  return cross2(a, b, p) >= -eps && cross2(b, c, p) >= -eps && cross2(c, a, p) >= -eps;
}

// Ear clipping of a polygon whose unit normal is `n` (non-zero). Counter-clockwise in
// the plane basis (u, v) with u x v = n, which is how the Newell normal winds.
void ear_clip(const std::vector<Vec3>& poly, const Vec3& n, std::vector<LocalTriangle>& out) {
  const size_t d = poly.size();
  // A basis of the plane: u perpendicular to n, away from n's largest component.
  const Vec3 axis = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? Vec3{1, 0, 0}
                    : std::abs(n.y) <= std::abs(n.z)                                 ? Vec3{0, 1, 0}
                                                                                     : Vec3{0, 0, 1};
  const Vec3 u = unit(cross(n, axis)), v = cross(n, u);
  std::vector<P2> q(d);
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (size_t i = 0; i < d; ++i) {
    const Vec3 r = poly[i] - poly[0];
    q[i] = {dot(r, u), dot(r, v)};
    lo_x = std::min(lo_x, q[i].x);
    hi_x = std::max(hi_x, q[i].x);
    lo_y = std::min(lo_y, q[i].y);
    hi_y = std::max(hi_y, q[i].y);
  }
  // Areas below this count as zero (rounding at the polygon's own scale).
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  const double eps = 1e-12 * extent * extent;

  std::vector<uint32_t> prev(d), next(d);
  for (uint32_t i = 0; i < d; ++i) {
    prev[i] = i == 0 ? uint32_t(d - 1) : i - 1;
    next[i] = i + 1 == d ? 0 : i + 1;
  }
  std::vector<uint8_t> removed(d, 0);
  auto turn = [&](uint32_t i) { return cross2(q[prev[i]], q[i], q[next[i]]); };
  // Only reflex (or straight) points can lie inside an ear; the list is pruned lazily.
  std::vector<uint32_t> reflex;
  for (uint32_t i = 0; i < d; ++i)
    if (turn(i) <= eps) reflex.push_back(i);
  auto is_ear = [&](uint32_t i) {
    const uint32_t a = prev[i], c = next[i];
    if (turn(i) <= eps) return false;
    for (uint32_t r : reflex) {
      if (removed[r] || r == a || r == i || r == c) continue;
      if (in_triangle(q[r], q[a], q[i], q[c], eps)) return false;
    }
    return true;
  };
  auto clip = [&](uint32_t i) {
    const uint32_t a = prev[i], c = next[i];
    out.push_back({a, i, c});
    removed[i] = 1;
    next[a] = c;
    prev[c] = a;
  };

  size_t left = d;
  uint32_t i = 0;
  size_t tried = 0;  // candidates looked at since the last clip
  while (left > 3) {
    if (is_ear(i)) {
      const uint32_t a = prev[i];
      clip(i);
      --left;
      tried = 0;
      // Prune the reflex list now and then: points that turned convex stay convex.
      if (reflex.size() > 8 && (left & 15) == 0)
        reflex.erase(
            std::remove_if(reflex.begin(), reflex.end(), [&](uint32_t r) { return removed[r] || turn(r) > eps; }),
            reflex.end());
      i = a;  // the ear's neighbours are the likeliest next ears
      continue;
    }
    i = next[i];
    if (++tried < left) continue;
    // No ear: the polygon is not simple (or is degenerate). Clip its most convex point,
    // which keeps d-2 triangles and always terminates.
    uint32_t best = i;
    double best_turn = -1e300;
    uint32_t k = i;
    for (size_t s = 0; s < left; ++s, k = next[k])
      if (turn(k) > best_turn) best_turn = turn(k), best = k;
    i = prev[best];
    clip(best);
    --left;
    tried = 0;
  }
  out.push_back({prev[i], i, next[i]});
}

// Ear-clips `poly` into `out` unless the fan triangulates it; false when the fan does
// (convex, or no plane to clip in: all points on a line, or a figure eight of zero area,
// where any d-2 triangles do).
bool clip_unless_convex(const std::vector<Vec3>& poly, std::vector<LocalTriangle>& out) {
  const Vec3 n = newell_normal(poly);
  if (polygon_is_convex(poly, n)) return false;
  const Vec3 nu = unit(n);
  if (nu == Vec3{}) return false;
  out.reserve(poly.size() - 2);
  ear_clip(poly, nu, out);
  return true;
}

}  // namespace

bool polygon_is_convex(const std::vector<Vec3>& poly, const Vec3& n) {
  const size_t d = poly.size();
  if (d < 4) return true;
  const double nn = dot(n, n);
  if (!(nn > 0)) return false;
  double winding = 0;
  Vec3 e1 = poly[0] - poly[d - 1];
  double l1 = dot(e1, e1);
  for (size_t i = 0; i < d; ++i) {
    const Vec3 e2 = poly[i + 1 == d ? 0 : i + 1] - poly[i];
    const double l2 = dot(e2, e2);
    // s = |n| times the turn's sine times |e1| |e2|. A reflex turn beyond rounding,
    // s < -1e-9 |n| |e1| |e2|, is tested squared (no square roots: this runs for every
    // face of every drawn mesh).
    const double s = dot(cross(e1, e2), n);
    if (s < 0 && s * s > 1e-18 * nn * l1 * l2) return false;
    if (d >= 5) winding += std::atan2(s, dot(e1, e2) * std::sqrt(nn));
    e1 = e2;
    l1 = l2;
  }
  // Turns all one way but winding twice or more (a pentagram) is not convex either.
  // Quads cannot wind twice with all turns one way.
  return d < 5 || winding < 3 * std::numbers::pi;
}

void triangulate_polygon(const std::vector<Vec3>& poly, std::vector<LocalTriangle>& out) {
  out.clear();
  const size_t d = poly.size();
  if (d < 3) return;
  if (d == 3 || !clip_unless_convex(poly, out)) fan(d, out);
}

bool FaceTriangulator::run(const Mesh& m, FaceId f) {
  corners_.clear();
  points_.clear();
  triangles_.clear();
  for (CornerId c : m.face_corners(f)) {
    corners_.push_back(c.idx);
    points_.push_back(m.position(m.vertex(c)));
  }
  return corners_.size() >= 4 && clip_unless_convex(points_, triangles_);
}

}  // namespace topmod
