#include "render/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

double point_segment_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

}  // namespace

double intersect_face(const Mesh& mesh, FaceId f, const Ray& ray) {
  if (mesh.degree(f) < 3) return -1;
  const CornerId c0 = mesh.first_corner(f);
  const glm::dvec3 a = to_glm(mesh.position(mesh.vertex(c0)));
  double best = -1;
  for (CornerId c = mesh.next(c0); mesh.next(c) != c0; c = mesh.next(c)) {
    const double t = intersect_triangle(ray, a, to_glm(mesh.position(mesh.vertex(c))),
                                        to_glm(mesh.position(mesh.vertex(mesh.next(c)))));
    if (t >= 0 && (best < 0 || t < best)) best = t;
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
  faces_.clear();
  std::vector<float> boxes, centers;
  for (FaceId f : mesh.faces()) {
    if (mesh.degree(f) < 3) continue;  // point-spheres and 2-gons have no area to hit
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (CornerId c : mesh.face_corners(f)) {
      const Vec3& p = mesh.position(mesh.vertex(c));
      for (int k = 0; k < 3; ++k) {
        // Round outward so the float box contains the double-precision face.
        lo[k] = std::min(lo[k], std::nextafter(float(p[k]), -1e30f));
        hi[k] = std::max(hi[k], std::nextafter(float(p[k]), 1e30f));
      }
    }
    faces_.push_back(f.idx);
    for (int k = 0; k < 3; ++k) boxes.push_back(lo[k]);
    for (int k = 0; k < 3; ++k) boxes.push_back(hi[k]);
    for (int k = 0; k < 3; ++k) centers.push_back(0.5f * (lo[k] + hi[k]));
  }
  if (faces_.empty()) return;
  // faces_ holds indices into boxes/centers during the build, face slots after.
  std::vector<uint32_t> slots = faces_;
  for (uint32_t i = 0; i < faces_.size(); ++i) faces_[i] = i;
  nodes_.reserve(2 * faces_.size() / 2 + 1);
  nodes_.push_back({});
  build_range(0, uint32_t(faces_.size()), boxes, centers);
  for (auto& f : faces_) f = slots[f];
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
    std::nth_element(faces_.begin() + it.begin, faces_.begin() + mid, faces_.begin() + it.end,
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
  if (nodes_.empty()) return hit;
  const glm::dvec3 inv_d(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
  double best = std::numeric_limits<double>::infinity();
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (intersect_box(n.lo, n.hi, ray.origin, inv_d, best) == std::numeric_limits<double>::infinity()) continue;
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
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
  for (uint32_t slot : faces_) {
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

}  // namespace topmod
