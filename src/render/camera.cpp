#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace topmod {

Bounds mesh_bounds(const Mesh& mesh) {
  Bounds b;
  for (VertexId v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    b.add({p.x, p.y, p.z});
  }
  return b;
}

bool parse_view_preset(const std::string& name, ViewPreset* out) {
  static const std::pair<const char*, ViewPreset> names[] = {
      {"front", ViewPreset::Front},   {"back", ViewPreset::Back},  {"left", ViewPreset::Left},
      {"right", ViewPreset::Right},   {"side", ViewPreset::Right}, {"top", ViewPreset::Top},
      {"bottom", ViewPreset::Bottom}, {"iso", ViewPreset::Iso}};
  for (const auto& [n, v] : names)
    if (name == n) {
      *out = v;
      return true;
    }
  return false;
}

glm::dmat4 Camera::view() const {
  glm::dmat4 m(1.0);
  m = glm::translate(m, glm::dvec3(0, 0, -distance));
  m = glm::rotate(m, pitch, glm::dvec3(1, 0, 0));
  m = glm::rotate(m, -yaw, glm::dvec3(0, 1, 0));
  m = glm::translate(m, -target);
  return m;
}

glm::dmat4 Camera::projection() const {
  // Clip planes around the scene's sphere; near stays positive for perspective.
  const double r = std::max(scene_radius, 1e-9);
  const double far_plane = distance + 2.5 * r;
  double near_plane = std::max(distance - 2.5 * r, 1e-3 * far_plane);
  if (orthographic) {
    const double hh = distance * std::tan(fov_y * 0.5), hw = hh * aspect();
    return glm::ortho(-hw, hw, -hh, hh, distance - 2.5 * r, far_plane);
  }
  return glm::perspective(fov_y, aspect(), near_plane, far_plane);
}

glm::dvec3 Camera::eye() const { return glm::dvec3(glm::inverse(view()) * glm::dvec4(0, 0, 0, 1)); }
glm::dvec3 Camera::forward() const {
  return glm::normalize(glm::dvec3(glm::inverse(view()) * glm::dvec4(0, 0, -1, 0)));
}
glm::dvec3 Camera::up() const { return glm::normalize(glm::dvec3(glm::inverse(view()) * glm::dvec4(0, 1, 0, 0))); }
glm::dvec3 Camera::right() const { return glm::normalize(glm::dvec3(glm::inverse(view()) * glm::dvec4(1, 0, 0, 0))); }

Ray Camera::ray(double px, double py) const {
  const double nx = 2.0 * px / width - 1.0, ny = 1.0 - 2.0 * py / height;
  const glm::dmat4 inv = glm::inverse(view_projection());
  glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
  glm::dvec3 pa = glm::dvec3(a) / a.w, pb = glm::dvec3(b) / b.w;
  Ray r;
  r.direction = glm::normalize(pb - pa);
  // Start the ray behind the near plane so nothing in front of the eye is missed.
  r.origin = orthographic ? pa - r.direction * (2.0 * scene_radius) : eye();
  return r;
}

glm::dvec3 Camera::project(const glm::dvec3& p) const {
  glm::dvec4 c = view_projection() * glm::dvec4(p, 1.0);
  glm::dvec3 n = glm::dvec3(c) / c.w;
  return {(n.x + 1.0) * 0.5 * width, (1.0 - n.y) * 0.5 * height, (n.z + 1.0) * 0.5};
}

void Camera::orbit(double dx, double dy) {
  yaw -= dx * 0.01;
  pitch = std::clamp(pitch + dy * 0.01, -glm::half_pi<double>(), glm::half_pi<double>());
}

void Camera::pan(double dx, double dy) {
  // One pixel of drag moves the target by one pixel's size at the target's depth.
  const double pixel = 2.0 * distance * std::tan(fov_y * 0.5) / std::max(height, 1);
  target += (-dx * pixel) * right() + (dy * pixel) * up();
}

void Camera::dolly(double dy) { distance = std::max(distance * std::exp(-dy * 0.005), 1e-6); }

void Camera::zoom_toward(double px, double py, double factor) {
  // The point under the cursor on the plane through the target facing the camera.
  Ray r = ray(px, py);
  const glm::dvec3 f = forward();
  const double denom = glm::dot(r.direction, f);
  if (std::abs(denom) > 1e-12) {
    const double t = glm::dot(target - r.origin, f) / denom;
    const glm::dvec3 q = r.origin + t * r.direction;
    target = q + (target - q) * factor;
  }
  distance = std::max(distance * factor, 1e-6);
}

void Camera::frame(const Bounds& b) {
  target = b.center();
  scene_radius = std::max(b.radius(), 1e-6);
  const double half = std::min(fov_y, 2.0 * std::atan(std::tan(fov_y * 0.5) * aspect())) * 0.5;
  distance = orthographic ? scene_radius / std::tan(fov_y * 0.5) * 1.05 / std::min(1.0, aspect())
                          : scene_radius / std::sin(half) * 1.02;
}

void Camera::set_preset(ViewPreset v) {
  const double q = glm::half_pi<double>();
  orthographic = v != ViewPreset::Iso;
  switch (v) {
    case ViewPreset::Front:
      yaw = 0;
      pitch = 0;
      break;
    case ViewPreset::Back:
      yaw = 2 * q;
      pitch = 0;
      break;
    case ViewPreset::Right:
      yaw = q;
      pitch = 0;
      break;
    case ViewPreset::Left:
      yaw = -q;
      pitch = 0;
      break;
    case ViewPreset::Top:
      yaw = 0;
      pitch = q;
      break;
    case ViewPreset::Bottom:
      yaw = 0;
      pitch = -q;
      break;
    case ViewPreset::Iso:
      yaw = glm::radians(35.0);
      pitch = glm::radians(25.0);
      break;
  }
}

}  // namespace topmod
