#include "render/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dlfl/geometry.h"

namespace topmod {

namespace {

glm::dvec3 to_glm(const Vec3& v) { return {v.x, v.y, v.z}; }

// Moller & Trumbore (1997), both sides.
double intersect_triangle(const Ray& r, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(r.direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return -1;
  const double inv = 1.0 / det;
  const glm::dvec3 s = r.origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0 || u > 1) return -1;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(r.direction, q) * inv;
  if (v < 0 || u + v > 1) return -1;
  return glm::dot(e2, q) * inv;
}

// Slab test; returns the entry distance or +inf when the box is missed.
double intersect_box(const float lo[3], const float hi[3], const glm::dvec3& o, const glm::dvec3& inv_d, double t_max) {
  if (lo[0] > hi[0]) return std::numeric_limits<double>::infinity();  // emptied by refits
  double t0 = 0, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - o[k]) * inv_d[k], b = (hi[k] - o[k]) * inv_d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// The face's box in float, rounded outward so that it holds the double-precision face;
// false for a dead face or one without area (point-sphere, 1- or 2-gon).
bool face_box(const Mesh& mesh, uint32_t slot, float lo[3], float hi[3]) {
  const FaceId f(slot);
  if (!mesh.is_alive(f) || mesh.degree(f) < 3) return false;
  for (int k = 0; k < 3; ++k) lo[k] = 1e30f, hi[k] = -1e30f;
  for (CornerId c : mesh.face_corners(f)) {
    const Vec3& p = mesh.position(mesh.vertex(c));
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], std::nextafter(float(p[k]), -1e30f));
      hi[k] = std::max(hi[k], std::nextafter(float(p[k]), 1e30f));
    }
  }
  return true;
}

void grow(float lo[3], float hi[3], const float blo[3], const float bhi[3]) {
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(lo[k], blo[k]);
    hi[k] = std::max(hi[k], bhi[k]);
  }
}

double point_segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

}  // namespace

double intersect_face(const Mesh& mesh, FaceId f, const Ray& ray) {
  if (mesh.degree(f) < 3) return -1;
  // Tested as the triangles the renderer draws for it (a concave face ear-clipped), so
  // a click in a notch picks what is seen there, not the face.
  thread_local FaceTriangulator tri;
  tri.run(mesh, f);
  double best = -1;
  for (size_t k = 0; k < tri.num_triangles(); ++k) {
    const LocalTriangle t = tri.triangle(k);
    const auto& p = tri.points();
    const double d = intersect_triangle(ray, to_glm(p[t[0]]), to_glm(p[t[1]]), to_glm(p[t[2]]));
    if (d >= 0 && (best < 0 || d < best)) best = d;
  }
  return best;
}

void resolve_pick_targets(const Mesh& mesh, PickHit& hit) {
  double best_v = 1e300, best_e = 1e300;
  for (CornerId c : mesh.face_corners(hit.face)) {
    const glm::dvec3 p = to_glm(mesh.position(mesh.vertex(c)));
    const double dv = glm::length(p - hit.point);
    if (dv < best_v) {
      best_v = dv;
      hit.corner = c;
      hit.vertex = mesh.vertex(c);
    }
    if (mesh.edge(c).valid()) {
      const double de = point_segment_distance(hit.point, p, to_glm(mesh.position(mesh.vertex(mesh.next(c)))));
      if (de < best_e) {
        best_e = de;
        hit.edge = mesh.edge(c);
      }
    }
  }
}

void PickBvh::build(const Mesh& mesh) {
  nodes_.clear();
  parent_.clear();
  faces_.clear();
  overflow_.clear();
  where_.assign(mesh.face_capacity(), kNowhere);
  tree_faces_ = removed_ = 0;
  std::vector<float> boxes, centers;
  for (FaceId f : mesh.faces()) {
    float lo[3], hi[3];
    if (!face_box(mesh, f.idx, lo, hi)) continue;  // point-spheres and 2-gons have no area to hit
    faces_.push_back(f.idx);
    for (int k = 0; k < 3; ++k) boxes.push_back(lo[k]);
    for (int k = 0; k < 3; ++k) boxes.push_back(hi[k]);
    for (int k = 0; k < 3; ++k) centers.push_back(0.5f * (lo[k] + hi[k]));
  }
  tree_faces_ = faces_.size();
  if (faces_.empty()) return;
  // faces_ holds indices into boxes/centers during the build, face slots after.
  std::vector<uint32_t> slots = faces_;
  for (uint32_t i = 0; i < faces_.size(); ++i) faces_[i] = i;
  nodes_.reserve(2 * faces_.size() / 2 + 1);
  nodes_.push_back({});
  build_range(0, uint32_t(faces_.size()), boxes, centers);
  for (auto& f : faces_) f = slots[f];
  parent_.assign(nodes_.size(), kNowhere);
  for (uint32_t n = 0; n < nodes_.size(); ++n) {
    const Node& nd = nodes_[n];
    if (nd.count == 0) {
      parent_[nd.first] = parent_[nd.first + 1] = n;
    } else {
      for (uint32_t i = nd.first; i < nd.first + nd.count; ++i) where_[faces_[i]] = n;
    }
  }
}

void PickBvh::refit_leaf(const Mesh& mesh, uint32_t leaf) {
  Node& n = nodes_[leaf];
  for (int k = 0; k < 3; ++k) n.lo[k] = 1e30f, n.hi[k] = -1e30f;
  for (uint32_t i = n.first; i < n.first + n.count; ++i) {
    float lo[3], hi[3];
    if (faces_[i] != kRemoved && face_box(mesh, faces_[i], lo, hi)) grow(n.lo, n.hi, lo, hi);
  }
}

bool PickBvh::union_children(uint32_t node) {
  Node& n = nodes_[node];
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (uint32_t c : {n.first, n.first + 1})
    if (nodes_[c].lo[0] <= nodes_[c].hi[0]) grow(lo, hi, nodes_[c].lo, nodes_[c].hi);
  bool same = true;
  for (int k = 0; k < 3; ++k) same = same && lo[k] == n.lo[k] && hi[k] == n.hi[k];
  std::copy_n(lo, 3, n.lo);
  std::copy_n(hi, 3, n.hi);
  return !same;
}

bool PickBvh::refit(const Mesh& mesh, const std::vector<uint32_t>& touched) {
  if (where_.size() < mesh.face_capacity()) where_.resize(mesh.face_capacity(), kNowhere);
  std::vector<uint32_t> leaves;
  for (uint32_t f : touched) {
    if (f >= where_.size()) continue;  // never held, and not a face of this mesh
    float lo[3], hi[3];
    const bool live = f < mesh.face_capacity() && face_box(mesh, f, lo, hi);
    const uint32_t w = where_[f];
    if (w != kNowhere && (w & kLoose)) {
      Loose& e = overflow_[w & ~kLoose];
      if (live) {
        std::copy_n(lo, 3, e.lo);
        std::copy_n(hi, 3, e.hi);
        continue;
      }
      // Swap-remove from the overflow list.
      e = overflow_.back();
      where_[e.face] = w;
      overflow_.pop_back();
      where_[f] = kNowhere;
      continue;
    }
    bool loose = live;
    if (w != kNowhere) {
      const Node& n = nodes_[w];
      // A face stays in its leaf while its centre is near the leaf's box (a vertex
      // nudged); one that moved far (or a reused slot elsewhere) would blow the box
      // up, so it leaves for the overflow list.
      bool near = live;
      for (int k = 0; k < 3 && near; ++k) {
        const float margin = 0.5f * std::max(n.hi[k] - n.lo[k], 0.0f);
        const float c = 0.5f * (lo[k] + hi[k]);
        near = c >= n.lo[k] - margin && c <= n.hi[k] + margin;
      }
      leaves.push_back(w);
      if (near) continue;
      for (uint32_t i = n.first; i < n.first + n.count; ++i)
        if (faces_[i] == f) faces_[i] = kRemoved;
      ++removed_;
      where_[f] = kNowhere;
    }
    if (loose) {
      Loose e{f, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
      where_[f] = kLoose | uint32_t(overflow_.size());
      overflow_.push_back(e);
    }
  }
  // Past a fraction of the tree, a linear overflow test or dead leaf entries would cost
  // more than a rebuild saves.
  if (overflow_.size() > 64 + tree_faces_ / 32 || removed_ > 64 + tree_faces_ / 4) {
    build(mesh);
    return true;
  }
  std::sort(leaves.begin(), leaves.end());
  leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());
  for (uint32_t leaf : leaves) refit_leaf(mesh, leaf);
  if (leaves.size() > nodes_.size() / 16) {
    // Many leaves: one sweep from the bottom (children come after their parent).
    for (size_t n = nodes_.size(); n-- > 0;)
      if (nodes_[n].count == 0) union_children(uint32_t(n));
  } else {
    // Each leaf's ancestors, up to the first whose box is unchanged: the boxes above
    // it already hold everything below.
    for (uint32_t leaf : leaves)
      for (uint32_t n = parent_[leaf]; n != kNowhere && union_children(n); n = parent_[n]) {
      }
  }
  return false;
}

uint32_t PickBvh::build_range(uint32_t begin, uint32_t end, std::vector<float>& boxes, std::vector<float>& centers) {
  // The node for [begin, end) was pushed by the caller; fill it in place.
  const uint32_t node = uint32_t(nodes_.size() - 1);
  struct Item {
    uint32_t node, begin, end;
  };
  std::vector<Item> stack{{node, begin, end}};
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    Node n{};
    for (int k = 0; k < 3; ++k) n.lo[k] = 1e30f, n.hi[k] = -1e30f;
    float clo[3] = {1e30f, 1e30f, 1e30f}, chi[3] = {-1e30f, -1e30f, -1e30f};
    for (uint32_t i = it.begin; i < it.end; ++i) {
      const float* b = &boxes[6 * size_t(faces_[i])];
      const float* c = &centers[3 * size_t(faces_[i])];
      for (int k = 0; k < 3; ++k) {
        n.lo[k] = std::min(n.lo[k], b[k]);
        n.hi[k] = std::max(n.hi[k], b[3 + k]);
        clo[k] = std::min(clo[k], c[k]);
        chi[k] = std::max(chi[k], c[k]);
      }
    }
    const uint32_t count = it.end - it.begin;
    if (count <= 4) {
      n.first = it.begin;
      n.count = count;
      nodes_[it.node] = n;
      continue;
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
    const uint32_t mid = it.begin + count / 2;
    std::nth_element(
        faces_.begin() + it.begin, faces_.begin() + mid, faces_.begin() + it.end,
        [&](uint32_t a, uint32_t b) { return centers[3 * size_t(a) + axis] < centers[3 * size_t(b) + axis]; });
    n.first = uint32_t(nodes_.size());
    n.count = 0;
    nodes_[it.node] = n;
    nodes_.push_back({});
    nodes_.push_back({});
    stack.push_back({n.first, it.begin, mid});
    stack.push_back({n.first + 1, mid, it.end});
  }
  return node;
}

PickHit PickBvh::cast(const Mesh& mesh, const Ray& ray) const {
  PickHit hit;
  const glm::dvec3 inv_d(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
  double best = std::numeric_limits<double>::infinity();
  uint32_t stack[128];
  int top = 0;
  if (!nodes_.empty()) stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (intersect_box(n.lo, n.hi, ray.origin, inv_d, best) == std::numeric_limits<double>::infinity()) continue;
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        if (faces_[i] == kRemoved) continue;
        const FaceId f(faces_[i]);
        const double t = intersect_face(mesh, f, ray);
        if (t >= 0 && t < best) {
          best = t;
          hit.hit = true;
          hit.face = f;
        }
      }
      continue;
    }
    // Visit the nearer child first so that the far one is often culled by `best`.
    const double tl = intersect_box(nodes_[n.first].lo, nodes_[n.first].hi, ray.origin, inv_d, best);
    const double tr = intersect_box(nodes_[n.first + 1].lo, nodes_[n.first + 1].hi, ray.origin, inv_d, best);
    if (tl <= tr) {
      if (tr != std::numeric_limits<double>::infinity()) stack[top++] = n.first + 1;
      if (tl != std::numeric_limits<double>::infinity()) stack[top++] = n.first;
    } else {
      if (tl != std::numeric_limits<double>::infinity()) stack[top++] = n.first;
      stack[top++] = n.first + 1;
    }
  }
  for (const Loose& e : overflow_) {
    if (intersect_box(e.lo, e.hi, ray.origin, inv_d, best) == std::numeric_limits<double>::infinity()) continue;
    const double t = intersect_face(mesh, FaceId(e.face), ray);
    if (t >= 0 && t < best) {
      best = t;
      hit.hit = true;
      hit.face = FaceId(e.face);
    }
  }
  if (hit.hit) {
    hit.t = best;
    hit.point = ray.origin + best * ray.direction;
    resolve_pick_targets(mesh, hit);
  }
  return hit;
}

std::vector<FaceId> PickBvh::faces_in_rect(const Mesh& mesh, const Camera& cam, double x0, double y0, double x1,
                                           double y1) const {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  std::vector<FaceId> out;
  std::vector<uint32_t> held;
  held.reserve(face_count());
  for (uint32_t slot : faces_)
    if (slot != kRemoved) held.push_back(slot);
  for (const Loose& e : overflow_) held.push_back(e.face);
  for (uint32_t slot : held) {
    const FaceId f(slot);
    glm::dvec3 c(0.0);
    for (CornerId k : mesh.face_corners(f)) c += to_glm(mesh.position(mesh.vertex(k)));
    c /= double(mesh.degree(f));
    const glm::dvec3 s = cam.project(c);
    if (s.x < x0 || s.x > x1 || s.y < y0 || s.y > y1 || s.z < 0 || s.z > 1) continue;
    // Visible when the ray through the centroid's pixel hits this face first.
    PickHit h = cast(mesh, cam.ray(s.x, s.y));
    if (h.hit && h.face == f) out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool PickBvh::consistent(const Mesh& mesh) const {
  std::vector<int> seen(mesh.face_capacity(), 0);
  auto inside = [](const float lo[3], const float hi[3], const float olo[3], const float ohi[3]) {
    for (int k = 0; k < 3; ++k)
      if (lo[k] < olo[k] || hi[k] > ohi[k]) return false;
    return true;
  };
  for (uint32_t n = 0; n < nodes_.size(); ++n) {
    const Node& nd = nodes_[n];
    if (nd.count == 0) {
      for (uint32_t c : {nd.first, nd.first + 1}) {
        if (parent_[c] != n) return false;
        if (nodes_[c].lo[0] <= nodes_[c].hi[0] && !inside(nodes_[c].lo, nodes_[c].hi, nd.lo, nd.hi)) return false;
      }
      continue;
    }
    for (uint32_t i = nd.first; i < nd.first + nd.count; ++i) {
      if (faces_[i] == kRemoved) continue;
      float lo[3], hi[3];
      if (faces_[i] >= seen.size() || !face_box(mesh, faces_[i], lo, hi)) return false;
      if (!inside(lo, hi, nd.lo, nd.hi) || where_[faces_[i]] != n) return false;
      ++seen[faces_[i]];
    }
  }
  for (size_t i = 0; i < overflow_.size(); ++i) {
    const Loose& e = overflow_[i];
    float lo[3], hi[3];
    if (e.face >= seen.size() || !face_box(mesh, e.face, lo, hi)) return false;
    if (!inside(lo, hi, e.lo, e.hi) || where_[e.face] != (kLoose | uint32_t(i))) return false;
    ++seen[e.face];
  }
  for (FaceId f : mesh.faces())
    if (seen[f.idx] != (mesh.degree(f) >= 3 ? 1 : 0)) return false;
  return true;
}

}  // namespace topmod
