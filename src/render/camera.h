#pragma once
// An orbiting camera: a target point, a distance, yaw and pitch. The same math drives
// the on-screen view, the off-screen renderer and picking (a pixel's ray), so what is
// drawn at a pixel is what a click there picks.
//
// Pixel coordinates have their origin at the top-left of the image, x to the right and
// y down; pixel (i, j) covers [i, i+1) x [j, j+1), its centre is (i + 0.5, j + 0.5).
#include <glm/glm.hpp>

#include "dlfl/mesh.h"

namespace topmod {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit length
};

struct Bounds {
  glm::dvec3 min{1e300}, max{-1e300};
  bool empty() const { return min.x > max.x; }
  void add(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  glm::dvec3 center() const { return empty() ? glm::dvec3(0.0) : (min + max) * 0.5; }
  double radius() const { return empty() ? 1.0 : glm::length(max - min) * 0.5; }
};

// Bounds of the mesh's live vertices.
Bounds mesh_bounds(const Mesh& mesh);

enum class ViewPreset { Front, Back, Left, Right, Top, Bottom, Iso };
// "front", "back", "left", "right" (or "side"), "top", "bottom", "iso"; false when unknown.
bool parse_view_preset(const std::string& name, ViewPreset* out);

class Camera {
 public:
  glm::dvec3 target{0.0};
  double distance = 5.0;
  double yaw = 0.0;    // radians about +y; 0 looks along -z (the eye on +z)
  double pitch = 0.0;  // radians; positive looks down from above
  double fov_y = glm::radians(40.0);
  bool orthographic = false;
  double scene_radius = 1.0;  // sets the clip planes
  int width = 800, height = 600;

  double aspect() const { return height > 0 ? double(width) / double(height) : 1.0; }
  glm::dmat4 view() const;
  glm::dmat4 projection() const;
  glm::dmat4 view_projection() const { return projection() * view(); }
  glm::dvec3 eye() const;
  glm::dvec3 forward() const;  // unit, from the eye toward the target
  glm::dvec3 up() const;       // unit, the screen's up direction in the world
  glm::dvec3 right() const;    // unit, the screen's right direction in the world

  // The ray from the eye through pixel position (px, py) (continuous coordinates).
  Ray ray(double px, double py) const;
  // The pixel position of a world point: x, y in pixels, z the window depth in [0, 1].
  glm::dvec3 project(const glm::dvec3& p) const;

  // Mouse gestures, in pixels of motion.
  void orbit(double dx, double dy);
  void pan(double dx, double dy);
  void dolly(double dy);  // drag down moves closer
  // Wheel zoom by `factor` (< 1 closer) keeping the point under (px, py) in place.
  void zoom_toward(double px, double py, double factor);

  // Looks at the bounds from the current direction so that they fill the view.
  void frame(const Bounds& b);
  void set_preset(ViewPreset v);
};

}  // namespace topmod
