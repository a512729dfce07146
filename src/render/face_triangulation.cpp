#include "render/face_triangulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dlfl/geometry.h"

namespace topmod {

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
  const Vec3 n = newell_normal(poly);
  if (d == 3 || polygon_is_convex(poly, n)) return fan(d, out);
  const Vec3 nu = unit(n);
  // No plane (all points on a line, or a figure eight of zero area): any d-2 triangles.
  if (nu == Vec3{}) return fan(d, out);
  out.reserve(d - 2);
  ear_clip(poly, nu, out);
}

bool FaceTriangulator::run(const Mesh& m, FaceId f) {
  corners_.clear();
  points_.clear();
  triangles_.clear();
  for (CornerId c : m.face_corners(f)) {
    corners_.push_back(c.idx);
    points_.push_back(m.position(m.vertex(c)));
  }
  if (corners_.size() < 4) return false;
  Vec3 n;  // Newell's normal, inline
  for (size_t i = 0, d = points_.size(); i < d; ++i) {
    const Vec3& a = points_[i];
    const Vec3& b = points_[i + 1 == d ? 0 : i + 1];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  if (polygon_is_convex(points_, n)) return false;
  const Vec3 nu = unit(n);
  if (nu == Vec3{}) return false;
  ear_clip(points_, nu, triangles_);
  return true;
}

}  // namespace topmod
