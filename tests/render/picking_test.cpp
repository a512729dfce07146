// Picking: a ray through a known pixel hits the known face and corner; the hierarchy
// finds what a brute-force test of every face finds, also after it has been refitted to
// random edits instead of rebuilt.
#include "render/picking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>

#include "dlfl/geometry.h"
#include "dlfl/validate.h"
#include "ops/extrude.h"
#include "render/draw_data.h"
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

TEST(Picking, AConcaveFaceIsHitWhereItIsDrawnAndNotInItsNotch) {
  // An L-shaped sheet (the hexagon and its reverse), the first corner at (2, 0), from
  // which the fan would reach into the notch x, y in (1, 2): the fan triangle
  // ((2,0), (1,1), (1,2)) holds (1.2, 1.3). The renderer ear-clips the face instead.
  Mesh m = make_mesh({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}},
                     {{1, 2, 3, 4, 5, 0}, {0, 5, 4, 3, 2, 1}});
  EXPECT_VALID(m);
  ASSERT_EQ(m.vertex(m.first_corner(FaceId(0))), VertexId(1));
  FaceTriangulator tri;
  ASSERT_TRUE(tri.run(m, FaceId(0)));  // concave: not the fan
  // (1.2, 1.3) is inside the fan triangle: on the inner side of each of its edges.
  auto side = [](double ax, double ay, double bx, double by, double px, double py) {
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  };
  ASSERT_LT(side(2, 0, 1, 1, 1.2, 1.3), 0);  // the triangle winds clockwise
  ASSERT_LT(side(1, 1, 1, 2, 1.2, 1.3), 0);
  ASSERT_LT(side(1, 2, 2, 0, 1.2, 1.3), 0);
  PickBvh bvh(m);
  auto down = [](double x, double y) {
    Ray r;
    r.origin = {x, y, 5};
    r.direction = {0, 0, -1};
    return r;
  };
  EXPECT_FALSE(bvh.cast(m, down(1.2, 1.3)).hit);
  EXPECT_FALSE(bvh.cast(m, down(1.5, 1.5)).hit);
  for (auto [x, y] : {std::pair{0.5, 0.5}, {1.5, 0.5}, {0.5, 1.5}, {0.9, 1.9}}) {
    const PickHit h = bvh.cast(m, down(x, y));
    ASSERT_TRUE(h.hit) << x << "," << y;
    EXPECT_NEAR(h.t, 5.0, 1e-12);
    EXPECT_TRUE(h.face == FaceId(0) || h.face == FaceId(1));  // the two sides lie in one plane
  }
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

size_t faces_with_area(const Mesh& m) {
  size_t n = 0;
  for (FaceId f : m.faces()) n += m.degree(f) >= 3 ? 1 : 0;
  return n;
}

// The nearest face along r, testing every face.
PickHit brute_force(const Mesh& m, const Ray& r) {
  PickHit h;
  double best = -1;
  for (FaceId f : m.faces()) {
    const double t = intersect_face(m, f, r);
    if (t >= 0 && (best < 0 || t < best)) {
      best = t;
      h.face = f;
    }
  }
  h.hit = best >= 0;
  h.t = best;
  return h;
}

Ray random_ray(std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> u(-1, 1);
  Ray r;
  r.origin = glm::dvec3(u(rng), u(rng), u(rng)) * reach;
  r.direction = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) * 0.3 * reach - r.origin);
  return r;
}

// `bvh` answers every ray as a brute-force cast and a freshly built hierarchy do (same
// distance; the same face unless another face is hit at that very distance, on a shared
// edge). Returns the number of hits.
int expect_picks_match(const Mesh& m, const PickBvh& bvh, std::mt19937& rng, int rays, double reach) {
  const PickBvh fresh(m);
  int hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Ray r = random_ray(rng, reach);
    const PickHit want = brute_force(m, r), got = bvh.cast(m, r), rebuilt = fresh.cast(m, r);
    EXPECT_EQ(got.hit, want.hit) << "ray " << i;
    EXPECT_EQ(rebuilt.hit, want.hit) << "ray " << i;
    if (!got.hit || !want.hit) continue;
    ++hits;
    EXPECT_EQ(got.t, want.t) << "ray " << i;
    EXPECT_EQ(got.t, rebuilt.t) << "ray " << i;
    if (got.face != want.face) {
      EXPECT_EQ(intersect_face(m, got.face, r), want.t) << "ray " << i;
    }
    EXPECT_TRUE(m.is_alive(got.face));
  }
  return hits;
}

// Brings `bvh` in line with `m` the way the viewport does: the draw arrays find the
// touched faces, the hierarchy refits them (or rebuilds after a full update).
bool follow(MeshDrawData& data, PickBvh& bvh, const Mesh& m) {
  const DrawUpdateStats u = data.update(m);
  if (u.full) {
    bvh.build(m);
    return true;
  }
  return bvh.refit(m, data.touched_faces());
}

// One random edit through the core operators or an extrusion; returns what it did.
std::string random_edit(Mesh& m, std::mt19937& rng) {
  std::vector<FaceId> faces;
  for (FaceId f : m.faces()) faces.push_back(f);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const FaceId f = faces[pick(faces.size())];
  switch (pick(6)) {
    case 0: {  // split a face along a chord
      if (m.degree(f) < 4) return "none";
      const CornerId c = m.corner_at(f, uint32_t(pick(m.degree(f))));
      m.insert_edge(c, m.next(m.next(c)));
      return "split";
    }
    case 1: {  // merge two faces by deleting an edge between them
      const CornerId c = m.corner_at(f, uint32_t(pick(m.degree(f))));
      const EdgeId e = m.edge(c);
      if (!e.valid() || m.face(m.mate(c)) == f || m.degree(m.face(m.mate(c))) + m.degree(f) < 6) return "none";
      m.delete_edge(e);
      return "merge";
    }
    case 2: {  // extrude a face
      if (!can_extrude(m, f)) return "none";
      CubicalExtrudeParams p;
      p.length = 0.3;
      p.scale = 0.7;
      extrude_cubical(m, {f}, p);
      return "extrude";
    }
    case 3: {  // nudge a vertex of the face
      const VertexId v = m.vertex(m.corner_at(f, uint32_t(pick(m.degree(f)))));
      std::uniform_real_distribution<double> u(-0.05, 0.05);
      const Vec3 p = m.position(v);
      m.set_position(v, {p.x + u(rng), p.y + u(rng), p.z + u(rng)});
      return "nudge";
    }
    case 4: {  // move a vertex far away (its faces leave their leaves)
      const VertexId v = m.vertex(m.corner_at(f, uint32_t(pick(m.degree(f)))));
      std::uniform_real_distribution<double> u(-3, 3);
      m.set_position(v, {u(rng), u(rng), u(rng)});
      return "move";
    }
    default: {  // a new vertex joined to a corner of the face by an edge
      const Vec3 p = centroid(m, f);
      const CreateVertexResult cv = m.create_vertex({p.x, p.y + 0.1, p.z});
      m.insert_edge(m.first_corner(f), cv.corner);
      return "spike";
    }
  }
}

TEST(PickingRefit, AfterEveryRandomEditPicksMatchBruteForceAndAFreshBuild) {
  Mesh m = torus_mesh(32, 20, 2.0, 0.75);
  MeshDrawData data;
  PickBvh bvh;
  follow(data, bvh, m);
  std::mt19937 rng(11);
  std::map<std::string, int> kinds;
  int rebuilds = 0, hits = 0;
  for (int step = 0; step < 400; ++step) {
    const std::string what = random_edit(m, rng);
    ++kinds[what];
    EXPECT_VALID(m);
    rebuilds += follow(data, bvh, m);
    ASSERT_TRUE(bvh.consistent(m)) << "step " << step << " (" << what << ")";
    ASSERT_EQ(bvh.face_count(), faces_with_area(m)) << "step " << step;
    if (step % 8 == 0) hits += expect_picks_match(m, bvh, rng, 150, 6.0);
  }
  hits += expect_picks_match(m, bvh, rng, 1000, 6.0);
  // Every kind of edit happened, most rays aimed near the mesh hit it, and most edits
  // were refits (the hierarchy rebuilt only now and then).
  for (const char* k : {"split", "merge", "extrude", "nudge", "move", "spike"}) EXPECT_GT(kinds[k], 20) << k;
  EXPECT_GT(hits, 2000);
  EXPECT_GT(rebuilds, 0);
  EXPECT_LT(rebuilds, 40);
}

TEST(PickingRefit, AnEditTouchesOnlyItsFacesAndTheirLeaves) {
  Mesh m = torus_mesh(40, 24, 2.0, 0.75);
  MeshDrawData data;
  data.update(m);
  PickBvh bvh(m);
  // Split one quad: the face keeps its slot and a new face appears; the draw arrays
  // report exactly those two.
  const FaceId f(100);
  const CornerId c = m.first_corner(f);
  const InsertEdgeResult r = m.insert_edge(c, m.next(m.next(c)));
  ASSERT_TRUE(r.split);
  EXPECT_FALSE(data.update(m).full);
  std::vector<uint32_t> want{r.face.idx, r.other_face.idx};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(data.touched_faces(), want);
  EXPECT_FALSE(bvh.refit(m, data.touched_faces()));
  // The new triangle sits in the overflow list; the old face stays in its leaf.
  EXPECT_EQ(bvh.overflow_count(), 1u);
  EXPECT_EQ(bvh.face_count(), m.num_faces());
  EXPECT_TRUE(bvh.consistent(m));
  std::mt19937 rng(5);
  EXPECT_GT(expect_picks_match(m, bvh, rng, 400, 5.0), 100);
  // Joined back: the new face is gone from the overflow list.
  m.delete_edge(r.edge);
  data.update(m);
  EXPECT_EQ(data.touched_faces(), want);
  EXPECT_FALSE(bvh.refit(m, data.touched_faces()));
  EXPECT_EQ(bvh.overflow_count(), 0u);
  EXPECT_TRUE(bvh.consistent(m));
  EXPECT_GT(expect_picks_match(m, bvh, rng, 400, 5.0), 100);
}

TEST(PickingRefit, AMovedVertexTouchesItsFacesAndPicksFollowIt) {
  Mesh m = cube_mesh();
  MeshDrawData data;
  data.update(m);
  PickBvh bvh(m);
  // Vertex 0 (1,1,1) lies on three faces of the cube; pull it out along the diagonal.
  m.set_position(VertexId(0), {2, 2, 2});
  data.update(m);
  std::vector<uint32_t> want;
  for (CornerId c : m.vertex_corners(VertexId(0))) want.push_back(m.face(c).idx);
  std::sort(want.begin(), want.end());
  ASSERT_EQ(want.size(), 3u);
  EXPECT_EQ(data.touched_faces(), want);
  bvh.refit(m, data.touched_faces());
  EXPECT_TRUE(bvh.consistent(m));
  // A ray along the diagonal toward the centre meets the new corner's faces at (2,2,2).
  Ray r;
  r.origin = {5, 5, 5};
  r.direction = glm::normalize(glm::dvec3(-1, -1, -1));
  const PickHit h = bvh.cast(m, r);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, std::sqrt(27.0), 1e-9);
  EXPECT_EQ(h.vertex, VertexId(0));
  std::mt19937 rng(9);
  EXPECT_GT(expect_picks_match(m, bvh, rng, 500, 4.0), 100);
}

TEST(PickingRefit, ManyNewFacesEndInOneRebuild) {
  Mesh m = torus_mesh(24, 16, 2.0, 0.75);  // 384 quads
  MeshDrawData data;
  data.update(m);
  PickBvh bvh(m);
  // Split quads one by one: each adds a face to the overflow list until the list passes
  // 64 + 384/32 = 76 faces, when the next refit rebuilds and empties it.
  int splits = 0;
  bool rebuilt = false;
  for (uint32_t fi = 0; fi < 384 && !rebuilt; ++fi) {
    const CornerId c = m.first_corner(FaceId(fi));
    m.insert_edge(c, m.next(m.next(c)));
    ++splits;
    data.update(m);
    rebuilt = bvh.refit(m, data.touched_faces());
    if (!rebuilt) {
      EXPECT_EQ(bvh.overflow_count(), size_t(splits));
    }
  }
  EXPECT_TRUE(rebuilt);
  EXPECT_EQ(splits, 77);
  EXPECT_EQ(bvh.overflow_count(), 0u);
  EXPECT_EQ(bvh.face_count(), m.num_faces());
  EXPECT_TRUE(bvh.consistent(m));
  std::mt19937 rng(2);
  EXPECT_GT(expect_picks_match(m, bvh, rng, 400, 6.0), 100);
}

TEST(PickingRefit, RectangleSelectionSeesOverflowFaces) {
  Mesh m = cube_mesh();
  MeshDrawData data;
  data.update(m);
  PickBvh bvh(m);
  // Split the front face (7 4 0 3) along a diagonal: both halves are visible from the
  // front, one of them from the overflow list.
  const CornerId c = m.first_corner(FaceId(kFrontFace));
  const InsertEdgeResult r = m.insert_edge(c, m.next(m.next(c)));
  data.update(m);
  bvh.refit(m, data.touched_faces());
  EXPECT_EQ(bvh.overflow_count(), 1u);
  const Camera cam = front_camera(m);
  std::vector<FaceId> want{r.face, r.other_face};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(bvh.faces_in_rect(m, cam, 0, 0, 400, 300), want);
}

}  // namespace
}  // namespace topmod::testing
