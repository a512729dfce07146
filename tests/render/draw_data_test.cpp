// The renderer's arrays: a full build draws exactly the mesh's triangles, edges and
// vertices; an incremental update after any sequence of edits gives the very arrays a
// fresh build gives, while rewriting only the slots near the edit.
#include "render/draw_data.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <set>

#include "dlfl/mesh_delta.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

size_t live_triangles(const MeshDrawData& d) {
  size_t n = 0;
  const auto& t = d.triangles();
  for (size_t i = 0; i < t.size(); i += 3)
    if (!(t[i] == t[i + 1] && t[i + 1] == t[i + 2])) ++n;
  return n;
}
size_t visible(const std::vector<uint8_t>& states) {
  size_t n = 0;
  for (uint8_t s : states) n += (s & kStateHidden) ? 0 : 1;
  return n;
}

// The compact draw lists hold exactly the live entries of the slot arrays (a dead
// triangle slot repeats one index three times, a dead or empty line slot twice).
template <size_t K>
std::multiset<std::array<uint32_t, K>> entries(const std::vector<uint32_t>& list, bool skip_dead) {
  std::multiset<std::array<uint32_t, K>> out;
  for (size_t i = 0; i + K <= list.size(); i += K) {
    std::array<uint32_t, K> e;
    bool all_equal = true;
    for (size_t k = 0; k < K; ++k) {
      e[k] = list[i + k];
      all_equal = all_equal && e[k] == e[0];
    }
    if (skip_dead && all_equal) continue;
    out.insert(e);
  }
  return out;
}

void expect_compact_lists_match_slots(const MeshDrawData& d) {
  EXPECT_EQ((entries<3>(d.draw_triangles(), false)), (entries<3>(d.triangles(), true)));
  EXPECT_EQ((entries<2>(d.draw_lines(), false)), (entries<2>(d.lines(), true)));
}

void expect_same_arrays(const MeshDrawData& a, const MeshDrawData& b) {
  expect_compact_lists_match_slots(a);
  expect_compact_lists_match_slots(b);
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  for (size_t i = 0; i < a.vertices().size(); ++i) {
    const DrawVertex &x = a.vertices()[i], &y = b.vertices()[i];
    ASSERT_EQ(std::memcmp(&x, &y, sizeof x), 0) << "corner slot " << i;
  }
  EXPECT_EQ(a.triangles(), b.triangles());
  EXPECT_EQ(a.lines(), b.lines());
  EXPECT_EQ(a.points(), b.points());
  EXPECT_EQ(a.face_states(), b.face_states());
  EXPECT_EQ(a.edge_states(), b.edge_states());
  EXPECT_EQ(a.vertex_states(), b.vertex_states());
}

TEST(DrawData, FullBuildOfTheCube) {
  Mesh m = cube_mesh();
  MeshDrawData d;
  auto st = d.update(m);
  EXPECT_TRUE(st.full);
  EXPECT_EQ(live_triangles(d), 12u);  // 6 quads, 2 triangles each
  EXPECT_EQ(visible(d.edge_states()), 12u);
  EXPECT_EQ(visible(d.vertex_states()), 8u);
  EXPECT_EQ(visible(d.face_states()), 6u);
  // Every corner carries its vertex's position and its face.
  for (CornerId c : m.corners()) {
    const DrawVertex& v = d.vertices()[c.idx];
    EXPECT_EQ(v.face, m.face(c).idx);
    EXPECT_EQ(v.position[0], float(m.position(m.vertex(c)).x));
  }
  // Each live line joins the two ends of its edge.
  for (EdgeId e : m.edges()) {
    const uint32_t a = d.lines()[2 * e.idx], b = d.lines()[2 * e.idx + 1];
    EXPECT_EQ(m.vertex(CornerId(a)), m.edge_vertex(e, 0));
    EXPECT_EQ(m.vertex(CornerId(b)), m.edge_vertex(e, 1));
  }
  // A second update with nothing changed rewrites nothing.
  d.take_changes();
  auto again = d.update(m);
  EXPECT_FALSE(again.full);
  EXPECT_EQ(again.corner_slots, 0u);
  EXPECT_EQ(d.take_changes().bytes(), 0u);
}

TEST(DrawData, SplittingAFaceRewritesOnlyItsNeighbourhood) {
  Mesh m = torus_mesh(40, 40);  // 1600 quads
  MeshDrawData d;
  d.update(m);
  d.take_changes();
  const FaceId f(100);
  const CornerId c0 = m.first_corner(f), c2 = m.next(m.next(c0));
  m.insert_edge(c0, c2);
  auto st = d.update(m);
  EXPECT_FALSE(st.full);
  // The split quad became two triangles of one fan triangle each: 1599 * 2 + 1 + 1.
  EXPECT_EQ(live_triangles(d), 3200u);
  EXPECT_EQ(visible(d.edge_states()), m.num_edges());
  auto ch = d.take_changes();
  // The neighbourhood: corners at the 4 vertices of the quad and of the faces around
  // them, a small fraction of the 6400 corners.
  EXPECT_GT(ch.corners.slots(), 0u);
  EXPECT_LT(ch.corners.slots(), 200u);
  MeshDrawData fresh;
  fresh.update(m);
  expect_same_arrays(d, fresh);
}

TEST(DrawData, RandomEditsKeepIncrementalEqualToFresh) {
  Mesh m = torus_mesh(8, 6);
  MeshDrawData d;
  d.update(m);
  std::mt19937 rng(11);
  for (int step = 0; step < 300; ++step) {
    std::vector<CornerId> cs;
    for (CornerId c : m.corners()) cs.push_back(c);
    std::vector<EdgeId> es;
    for (EdgeId e : m.edges()) es.push_back(e);
    const int kind = int(rng() % 4);
    if (kind == 0 && !es.empty() && m.num_edges() > 20) {
      m.delete_edge(es[rng() % es.size()]);
    } else if (kind == 1) {
      std::vector<VertexId> vs;
      for (VertexId v : m.vertices()) vs.push_back(v);
      VertexId v = vs[rng() % vs.size()];
      Vec3 p = m.position(v);
      m.set_position(v, p + Vec3(0.01 * (rng() % 7), -0.02, 0.005 * (rng() % 5)));
    } else {
      // Two corners of one face (a split) or of two faces (a merge).
      CornerId a = cs[rng() % cs.size()];
      CornerId b = kind == 2 ? m.next(m.next(a)) : cs[rng() % cs.size()];
      m.insert_edge(a, b);
    }
    ASSERT_VALID(m);
    d.update(m);
    if (step % 10 == 0) d.take_changes();
    MeshDrawData fresh;
    fresh.update(m);
    expect_same_arrays(d, fresh);
    if (::testing::Test::HasFailure()) FAIL() << "step " << step;
  }
}

void expect_same_changes(const MeshDrawData::Changes& a, const MeshDrawData::Changes& b) {
  auto same = [](const SlotRanges& x, const SlotRanges& y, const char* what) {
    EXPECT_EQ(x.full, y.full) << what;
    EXPECT_EQ(x.ranges, y.ranges) << what;
  };
  same(a.corners, b.corners, "corners");
  same(a.vertices, b.vertices, "vertices");
  same(a.face_states, b.face_states, "face states");
  same(a.edge_states, b.edge_states, "edge states");
  same(a.vertex_states, b.vertex_states, "vertex states");
  same(a.draw_triangles, b.draw_triangles, "draw triangles");
  same(a.draw_lines, b.draw_lines, "draw lines");
}

TEST(DrawData, TrackedUpdatesFindExactlyWhatTheWholeComparisonFinds) {
  // Two draw data follow one mesh, one through the mesh's change log, one comparing the
  // whole mesh every time: after every edit they hold the same arrays and compact lists
  // (entry for entry: the order of the slots found decides the list order), report the
  // same stats, touched faces and changed ranges, and equal a fresh build.
  Mesh m = torus_mesh(48, 48);  // 2304 quads: 184 KB of corner records, 45 blocks
  MeshDrawData tracked, whole;
  whole.set_change_tracking(false);
  tracked.update(m);
  whole.update(m);
  std::mt19937 rng(23);
  auto live_corner = [&] {
    for (;;) {
      CornerId c(uint32_t(rng() % m.corner_capacity()));
      if (m.is_alive(c)) return c;
    }
  };
  std::vector<MeshDelta> undo;
  Mesh shadow = m;
  Mesh::SyncPoint since = m.take_sync_point();
  int local = 0, edits = 0;
  for (int step = 0; step < 300; ++step) {
    const int kind = int(rng() % 12);
    if (kind < 3) {
      const CornerId a = live_corner();
      const CornerId b = kind < 2 ? m.next(m.next(a)) : live_corner();
      if (a == b) continue;
      m.insert_edge(a, b);
    } else if (kind < 5 && m.num_edges() > 100) {
      EdgeId e;
      while (!m.is_alive(e)) e = EdgeId(uint32_t(rng() % m.edge_capacity()));
      m.delete_edge(e, rng() % 2 == 0);
    } else if (kind < 7) {
      VertexId v;
      while (!m.is_alive(v)) v = VertexId(uint32_t(rng() % m.vertex_capacity()));
      m.set_position(v, m.position(v) + Vec3(0.01 * (rng() % 7), -0.02, 0.005 * (rng() % 5)));
    } else if (kind == 7) {
      m.create_vertex({double(rng() % 5), 1, 2});
    } else if (kind == 8 && !undo.empty()) {
      // An undo through MeshDelta, as the document makes it.
      undo.back().apply(m);
      undo.back().copy_changes(m, shadow);
      since = m.take_sync_point();
      undo.pop_back();
    } else if (kind == 9 && rng() % 4 == 0) {
      // Another mesh object, then assigned back: both mean "compare everything".
      Mesh other = m;
      const CornerId c = live_corner();
      other.insert_edge(c, other.next(other.next(c)));
      tracked.update(other);
      whole.update(other);
      m = other;
    } else if (kind == 10 && rng() % 6 == 0) {
      m.compact();  // shrinks: a full rebuild
    } else {
      m.set_first_corner(live_corner());
    }
    ASSERT_VALID(m);
    if (kind != 8) {
      undo.push_back(MeshDelta::record(shadow, m, since));
      since = m.take_sync_point();
    }
    const DrawUpdateStats a = tracked.update(m), b = whole.update(m);
    ++edits;
    EXPECT_EQ(a.full, b.full);
    EXPECT_EQ(a.corner_slots, b.corner_slots);
    EXPECT_EQ(a.vertex_slots, b.vertex_slots);
    EXPECT_EQ(tracked.touched_faces(), whole.touched_faces());
    EXPECT_EQ(tracked.draw_triangles(), whole.draw_triangles());
    EXPECT_EQ(tracked.draw_lines(), whole.draw_lines());
    expect_same_arrays(tracked, whole);
    local += !a.full && tracked.compared_bytes() * 8 < whole.compared_bytes();
    if (step % 3 == 0) expect_same_changes(tracked.take_changes(), whole.take_changes());
    if (step % 25 == 0) {
      MeshDrawData fresh;
      fresh.update(m);
      expect_same_arrays(tracked, fresh);
    }
    if (::testing::Test::HasFailure()) FAIL() << "step " << step << " kind " << kind;
  }
  EXPECT_GT(local, edits / 2);
}

TEST(DrawData, HighlightMarksOnlyChangedSlots) {
  Mesh m = cube_mesh();
  MeshDrawData d;
  d.update(m);
  d.take_changes();
  Highlight h;
  h.faces = {FaceId(4)};
  h.hover_edge = EdgeId(0);
  d.set_highlight(m, h);
  EXPECT_EQ(d.face_states()[4], kStateSelected);
  EXPECT_EQ(d.edge_states()[0], kStateHover);
  auto ch = d.take_changes();
  EXPECT_EQ(ch.face_states.slots(), 1u);
  EXPECT_EQ(ch.edge_states.slots(), 1u);
  EXPECT_EQ(ch.corners.slots(), 0u);
  // Moving the hover to another edge: the old one is cleared.
  h.hover_edge = EdgeId(1);
  d.set_highlight(m, h);
  EXPECT_EQ(d.edge_states()[0], 0);
  EXPECT_EQ(d.edge_states()[1], kStateHover);
  EXPECT_EQ(d.face_states()[4], kStateSelected);
}

TEST(DrawData, PackedNormalsRoundTrip) {
  const uint32_t p = pack_normal({0, 0, 1});
  EXPECT_EQ(p & 0x3ff, 0u);
  EXPECT_EQ((p >> 10) & 0x3ff, 0u);
  EXPECT_EQ((p >> 20) & 0x3ff, 511u);
  const uint32_t q = pack_normal({-1, 0, 0});
  EXPECT_EQ(q & 0x3ff, uint32_t(-511 & 0x3ff));
}

}  // namespace
}  // namespace topmod::testing
