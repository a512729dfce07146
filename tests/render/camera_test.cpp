// Camera math: the ray through a pixel and the projection of a point agree, presets
// look from where they say, framing puts the whole mesh in view.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

Camera framed_cube_camera(ViewPreset v, int w = 640, int h = 480) {
  Camera cam;
  cam.width = w;
  cam.height = h;
  cam.set_preset(v);
  cam.frame(mesh_bounds(cube_mesh()));
  return cam;
}

TEST(Camera, PresetsPutTheEyeOnTheirAxis) {
  struct Case {
    ViewPreset v;
    glm::dvec3 dir;
  } cases[] = {{ViewPreset::Front, {0, 0, 1}}, {ViewPreset::Back, {0, 0, -1}}, {ViewPreset::Right, {1, 0, 0}},
               {ViewPreset::Left, {-1, 0, 0}}, {ViewPreset::Top, {0, 1, 0}},   {ViewPreset::Bottom, {0, -1, 0}}};
  for (const auto& c : cases) {
    Camera cam = framed_cube_camera(c.v);
    const glm::dvec3 d = glm::normalize(cam.eye() - cam.target);
    EXPECT_NEAR(glm::length(d - c.dir), 0.0, 1e-9) << int(c.v);
    EXPECT_NEAR(glm::length(cam.eye() - cam.target), cam.distance, 1e-9);
  }
  // Top view: world -z is up on the screen, +x to the right.
  Camera top = framed_cube_camera(ViewPreset::Top);
  EXPECT_NEAR(glm::length(top.up() - glm::dvec3(0, 0, -1)), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(top.right() - glm::dvec3(1, 0, 0)), 0.0, 1e-9);
}

TEST(Camera, RayThroughTheProjectionOfAPointPassesThroughIt) {
  for (bool ortho : {false, true}) {
    Camera cam = framed_cube_camera(ViewPreset::Iso);
    cam.orthographic = ortho;
    cam.frame(mesh_bounds(cube_mesh()));
    for (glm::dvec3 p : {glm::dvec3(1, 1, 1), glm::dvec3(-1, 0.5, 0.25), glm::dvec3(0.3, -1, 0.9)}) {
      const glm::dvec3 s = cam.project(p);
      const Ray r = cam.ray(s.x, s.y);
      // Distance from p to the ray's line.
      const glm::dvec3 d = p - r.origin;
      const double off = glm::length(d - glm::dot(d, r.direction) * r.direction);
      EXPECT_LT(off, 1e-9) << "ortho=" << ortho;
      EXPECT_GT(glm::dot(d, r.direction), 0.0);
      EXPECT_NEAR(glm::length(r.direction), 1.0, 1e-12);
    }
  }
}

TEST(Camera, CentrePixelLooksAtTheTarget) {
  Camera cam = framed_cube_camera(ViewPreset::Iso);
  const glm::dvec3 s = cam.project(cam.target);
  EXPECT_NEAR(s.x, 320.0, 1e-9);
  EXPECT_NEAR(s.y, 240.0, 1e-9);
  EXPECT_GT(s.z, 0.0);
  EXPECT_LT(s.z, 1.0);
}

TEST(Camera, FramingKeepsTheWholeMeshInView) {
  for (ViewPreset v : {ViewPreset::Front, ViewPreset::Iso, ViewPreset::Top}) {
    for (auto [w, h] : {std::pair{640, 480}, std::pair{300, 900}}) {
      Camera cam = framed_cube_camera(v, w, h);
      for (int i = 0; i < 8; ++i) {
        glm::dvec3 p(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
        const glm::dvec3 s = cam.project(p);
        EXPECT_GE(s.x, 0.0);
        EXPECT_LE(s.x, w);
        EXPECT_GE(s.y, 0.0);
        EXPECT_LE(s.y, h);
        EXPECT_GT(s.z, 0.0);
        EXPECT_LT(s.z, 1.0);
      }
    }
  }
}

TEST(Camera, FrontOrthographicViewMapsXAndYLinearly) {
  Camera cam = framed_cube_camera(ViewPreset::Front);
  const glm::dvec3 a = cam.project({-1, -1, 1}), b = cam.project({1, 1, 1}), c = cam.project({1, 1, -1});
  EXPECT_LT(a.x, b.x);          // +x is to the right
  EXPECT_GT(a.y, b.y);          // +y is up (pixel y grows downward)
  EXPECT_NEAR(b.x, c.x, 1e-9);  // depth does not move a point in an orthographic view
  EXPECT_NEAR(b.y, c.y, 1e-9);
  EXPECT_LT(b.z, c.z);  // but it is farther
  // The square is centred: equal margins.
  EXPECT_NEAR(a.x, 640 - b.x, 1e-9);
  EXPECT_NEAR(b.y, 480 - a.y, 1e-9);
}

TEST(Camera, OrbitKeepsTheDistanceAndPanMovesThePointUnderTheCursor) {
  Camera cam = framed_cube_camera(ViewPreset::Iso);
  cam.orthographic = false;
  const double d = cam.distance;
  cam.orbit(37, -12);
  EXPECT_NEAR(glm::length(cam.eye() - cam.target), d, 1e-9);
  // Pan by (dx, dy) pixels: a point on the target's plane follows the cursor.
  const glm::dvec3 before = cam.project(cam.target);
  const glm::dvec3 p = cam.target;
  cam.pan(25, 10);
  const glm::dvec3 after = cam.project(p);
  EXPECT_NEAR(after.x - before.x, 25, 1e-6);
  EXPECT_NEAR(after.y - before.y, 10, 1e-6);
}

TEST(Camera, ZoomTowardTheCursorKeepsThePointUnderIt) {
  Camera cam = framed_cube_camera(ViewPreset::Front);
  cam.orthographic = false;
  cam.frame(mesh_bounds(cube_mesh()));
  // The point of the plane through the target under pixel (500, 100).
  const Ray r = cam.ray(500, 100);
  const double t = glm::dot(cam.target - r.origin, cam.forward()) / glm::dot(r.direction, cam.forward());
  const glm::dvec3 q = r.origin + t * r.direction;
  const double d = cam.distance;
  cam.zoom_toward(500, 100, 0.5);
  EXPECT_NEAR(cam.distance, d * 0.5, 1e-12);
  const glm::dvec3 s = cam.project(q);
  EXPECT_NEAR(s.x, 500, 1e-6);
  EXPECT_NEAR(s.y, 100, 1e-6);
}

TEST(Camera, ParsesViewNames) {
  ViewPreset v;
  EXPECT_TRUE(parse_view_preset("side", &v));
  EXPECT_EQ(v, ViewPreset::Right);
  EXPECT_TRUE(parse_view_preset("iso", &v));
  EXPECT_EQ(v, ViewPreset::Iso);
  EXPECT_FALSE(parse_view_preset("diagonal", &v));
}

}  // namespace
}  // namespace topmod::testing
