// Picking: a ray through a known pixel hits the known face and corner; the hierarchy
// finds what a brute-force test of every face finds.
#include <gtest/gtest.h>

#include <random>

#include "render/picking.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

Camera front_camera(const Mesh& m) {
  Camera cam;
  cam.width = 400;
  cam.height = 300;
  cam.set_preset(ViewPreset::Front);
  cam.frame(mesh_bounds(m));
  return cam;
}

// Cube face 4 is (7 4 0 3), the face at z = +1: the one a front view sees.
constexpr uint32_t kFrontFace = 4;

TEST(Picking, CentrePixelOfTheFrontViewHitsTheFrontFace) {
  Mesh m = cube_mesh();
  Camera cam = front_camera(m);
  PickBvh bvh(m);
  PickHit h = bvh.cast(m, cam.ray(200, 150));
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.face, FaceId(kFrontFace));
  EXPECT_NEAR(h.point.z, 1.0, 1e-9);
  EXPECT_NEAR(h.point.x, 0.0, 1e-9);
  EXPECT_NEAR(h.point.y, 0.0, 1e-9);
  EXPECT_NEAR(h.t, glm::length(cam.ray(200, 150).origin - h.point), 1e-9);
}

TEST(Picking, APixelNearAVertexPicksThatCorner) {
  Mesh m = cube_mesh();
  Camera cam = front_camera(m);
  PickBvh bvh(m);
  // Each vertex of the front face, and a pixel 6 pixels inside the square from it.
  for (uint32_t vi : {7u, 4u, 0u, 3u}) {
    const Vec3& p = m.position(VertexId(vi));
    const glm::dvec3 s = cam.project({p.x, p.y, p.z});
    const glm::dvec3 c = cam.project({0, 0, 1});
    const double px = s.x + (c.x > s.x ? 6 : -6), py = s.y + (c.y > s.y ? 6 : -6);
    PickHit h = bvh.cast(m, cam.ray(px, py));
    ASSERT_TRUE(h.hit);
    EXPECT_EQ(h.face, FaceId(kFrontFace));
    EXPECT_EQ(h.vertex, VertexId(vi));
    EXPECT_EQ(m.vertex(h.corner), VertexId(vi));
    EXPECT_EQ(m.face(h.corner), FaceId(kFrontFace));
  }
}

TEST(Picking, APixelNearAnEdgeMidpointPicksThatEdge) {
  Mesh m = cube_mesh();
  Camera cam = front_camera(m);
  PickBvh bvh(m);
  // Just inside the front face's top edge, between vertices 0 (1,1,1) and 3 (-1,1,1).
  const glm::dvec3 s = cam.project({0, 0.97, 1});
  PickHit h = bvh.cast(m, cam.ray(s.x, s.y));
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.face, FaceId(kFrontFace));
  ASSERT_TRUE(h.edge.valid());
  const VertexId a = m.edge_vertex(h.edge, 0), b = m.edge_vertex(h.edge, 1);
  EXPECT_TRUE((a == VertexId(0) && b == VertexId(3)) || (a == VertexId(3) && b == VertexId(0)));
}

TEST(Picking, PixelsOffTheMeshMissIt) {
  Mesh m = cube_mesh();
  Camera cam = front_camera(m);
  PickBvh bvh(m);
  EXPECT_FALSE(bvh.cast(m, cam.ray(2, 2)).hit);
  EXPECT_FALSE(bvh.cast(m, cam.ray(398, 150)).hit);
}

TEST(Picking, HierarchyAgreesWithBruteForce) {
  Mesh m = torus_mesh(24, 16, 2.0, 0.75);
  PickBvh bvh(m);
  EXPECT_EQ(bvh.face_count(), m.num_faces());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    Ray r;
    r.origin = glm::dvec3(u(rng), u(rng), u(rng)) * 6.0;
    r.direction = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) * 0.3 - r.origin);
    double best = -1;
    FaceId best_f;
    for (FaceId f : m.faces()) {
      const double t = intersect_face(m, f, r);
      if (t >= 0 && (best < 0 || t < best)) {
        best = t;
        best_f = f;
      }
    }
    const PickHit h = bvh.cast(m, r);
    ASSERT_EQ(h.hit, best >= 0) << i;
    if (h.hit) {
      ++hits;
      EXPECT_NEAR(h.t, best, 1e-9);
      // Ties on a shared edge may go either way; the distance may not.
      if (h.face != best_f) {
        EXPECT_NEAR(intersect_face(m, h.face, r), best, 1e-9);
      }
    }
  }
  EXPECT_GT(hits, 100);  // the rays aim near the torus: most must hit for the test to mean anything
}

TEST(Picking, RectangleSelectsTheVisibleFacesInside) {
  Mesh m = cube_mesh();
  Camera cam = front_camera(m);
  PickBvh bvh(m);
  // The whole window: only the front face's centroid is visible (the back face's projects
  // to the same pixel but is hidden; the side faces' centroids are seen edge-on).
  auto faces = bvh.faces_in_rect(m, cam, 0, 0, 400, 300);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_EQ(faces[0], FaceId(kFrontFace));
  EXPECT_TRUE(bvh.faces_in_rect(m, cam, 0, 0, 20, 20).empty());
}

}  // namespace
}  // namespace topmod::testing
