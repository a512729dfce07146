// The OBJ writer's multi-edge check at a vertex of high valence.
//
// write_obj_text() looks for multi-edges from the lower-numbered end of each edge: a
// vertex keeps a 15-bit hash set of its higher-numbered neighbours, and a repeated bit
// has its rotation walked, first with a list of up to 32 neighbours (the fast path),
// and with a per-vertex mark array once more than 32 distinct higher neighbours turn
// up (the fallback). The cone below has its apex over a 100-gon:
//   - apex numbered first (vertex 0): the apex has 100 higher neighbours. 100 bits in
//     a 15-bit set must repeat, so its rotation is walked, and past the 32nd distinct
//     neighbour the walk takes the fallback;
//   - apex numbered last (vertex 100): every vertex has at most 3 higher neighbours,
//     so only the fast path ever runs.
// Both numberings must give the same text (up to the vertex order), the same warnings
// and the same reading back.
#include <algorithm>
#include <cmath>

#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

constexpr uint32_t kSides = 100;

// The cone over a kSides-gon at z = 0 with its apex at (0, 0, 1): kSides triangles
// (apex, b_i, b_i+1) and the base (b_0, b_n-1, ..., b_1), wound outwards.
// V = n+1, E = 2n, F = n+1, genus 0. `apex_first` puts the apex at vertex 0 (b_i at
// i+1), otherwise at vertex n (b_i at i).
struct Cone {
  Mesh mesh;
  uint32_t apex;
  uint32_t base(uint32_t i) const { return apex == 0 ? i + 1 : i; }
};

Cone cone(bool apex_first) {
  Cone c;
  c.apex = apex_first ? 0 : kSides;
  std::vector<Vec3> pos(kSides + 1);
  pos[c.apex] = {0, 0, 1};
  for (uint32_t i = 0; i < kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    pos[c.base(i)] = {std::cos(a), std::sin(a), 0};
  }
  std::vector<std::vector<uint32_t>> faces;
  std::vector<uint32_t> bottom;
  for (uint32_t i = 0; i < kSides; ++i) {
    faces.push_back({c.apex, c.base(i), c.base((i + 1) % kSides)});
    bottom.push_back(c.base((kSides - i) % kSides));
  }
  faces.push_back(bottom);
  c.mesh = make_mesh(pos, faces);
  return c;
}

// The corner at v whose side runs to w (the edge v-w seen from v).
CornerId side_to(const Mesh& m, uint32_t v, uint32_t w) {
  for (CornerId c : m.vertex_corners(VertexId(v)))
    if (m.vertex(m.next(c)).idx == w) return c;
  ADD_FAILURE() << "no edge " << v << "-" << w;
  return CornerId();
}

// A second edge apex-b_2, through the core operators:
//   delete b_0-b_1: the triangle (apex b_0 b_1) joins the base into the 101-gon
//     (apex b_0 b_n-1 ... b_2 b_1);
//   insert apex-b_2 in it: the 100-gon (apex b_0 b_n-1 ... b_2) and the triangle
//     (b_2 b_1 apex), which lies against (apex b_1 b_2).
// Then V = n+1, E = 2n, F = n+1 still, one multi-edge (apex-b_2), no 2-gon or self-loop.
void double_apex_edge(Cone& c) {
  Mesh& m = c.mesh;
  m.delete_edge(m.edge(side_to(m, c.base(0), c.base(1))));
  ASSERT_VALID(m);
  CornerId at_apex, at_b2;
  for (CornerId k : m.vertex_corners(VertexId(c.apex)))
    if (m.degree(m.face(k)) == kSides + 1) at_apex = k;
  ASSERT_TRUE(at_apex.valid());
  for (CornerId k : m.face_corners(m.face(at_apex)))
    if (m.vertex(k).idx == c.base(2)) at_b2 = k;
  ASSERT_TRUE(at_b2.valid());
  m.insert_edge(at_apex, at_b2);
  ASSERT_VALID(m);
}

// The edges between two vertices.
size_t edges_between(const Mesh& m, uint32_t v, uint32_t w) {
  size_t n = 0;
  for (CornerId c : m.vertex_corners(VertexId(v))) n += m.vertex(m.next(c)).idx == w;
  return n;
}

// The lines of an OBJ text that start with `keyword` and a blank.
size_t lines_of(const std::string& text, const std::string& keyword) {
  const std::string start = keyword + " ";
  size_t n = 0;
  for (size_t at = 0; at < text.size();) {
    n += text.compare(at, start.size(), start) == 0;
    const size_t eol = text.find('\n', at);
    if (eol == std::string::npos) break;
    at = eol + 1;
  }
  return n;
}

// The face lines of an OBJ text as vertex numbers (1-based) of the apex-last numbering
// (mapped when the text has the apex first), each line rotated to start at its
// smallest number, sorted: the same faces whatever the numbering.
std::vector<std::vector<uint32_t>> faces_of(const std::string& text, bool apex_first) {
  std::vector<std::vector<uint32_t>> out;
  size_t at = 0;
  while ((at = text.find("\nf ", at)) != std::string::npos) {
    const size_t end = text.find('\n', at + 1);
    std::vector<uint32_t> f;
    const std::string line = text.substr(at + 2, end - at - 2);
    for (size_t p = 0; p < line.size();) {
      uint32_t v = uint32_t(std::stoul(line.substr(p)));
      if (apex_first) v = v == 1 ? kSides + 1 : v - 1;
      f.push_back(v);
      p = line.find(' ', p + 1);
      if (p == std::string::npos) break;
      ++p;
    }
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    out.push_back(f);
    at = end;
  }
  std::sort(out.begin(), out.end());
  return out;
}

class ObjHighValence : public ::testing::TestWithParam<bool> {};

TEST_P(ObjHighValence, ConeRoundTripsExactly) {
  const bool apex_first = GetParam();
  const Cone c = cone(apex_first);
  ASSERT_VALID(c.mesh);
  ASSERT_EQ(counts(c.mesh), (Counts{kSides + 1, 2 * kSides, kSides + 1, 1, 0}));
  ASSERT_EQ(c.mesh.valence(VertexId(c.apex)), kSides);

  std::vector<std::string> warnings;
  WriteOptions no_normals;  // the cone has none; written ones would come back
  no_normals.normals = NormalsMode::none;
  const std::string once = write_obj_text(c.mesh, no_normals, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(lines_of(once, "v"), kSides + 1);
  EXPECT_EQ(lines_of(once, "f"), kSides + 1);

  ReadResult back = read_obj_text(once, "cone.obj");
  EXPECT_VALID(back.mesh);
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_EQ(counts(back.mesh), counts(c.mesh));
  EXPECT_EQ(back.mesh.valence(VertexId(c.apex)), kSides);
  EXPECT_TRUE(back.mesh == c.mesh);
  warnings.clear();
  EXPECT_EQ(write_obj_text(back.mesh, no_normals, &warnings), once);
  EXPECT_TRUE(warnings.empty());
}

TEST_P(ObjHighValence, MultiEdgeAtTheApexIsReportedOnce) {
  const bool apex_first = GetParam();
  Cone c = cone(apex_first);
  ASSERT_NO_FATAL_FAILURE(double_apex_edge(c));
  const Mesh& m = c.mesh;
  ASSERT_EQ(counts(m), (Counts{kSides + 1, 2 * kSides, kSides + 1, 1, 0}));
  ASSERT_EQ(edges_between(m, c.apex, c.base(2)), 2u);
  ASSERT_EQ(m.valence(VertexId(c.apex)), kSides + 1);

  std::vector<std::string> warnings;
  const std::string text = write_obj_text(m, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "OBJ cannot hold this mesh exactly (1 multi-edge): reading the file back drops or refuses them; save as "
            ".dlfl to keep them");
  // The faces are written as they are, multi-edge and all.
  EXPECT_EQ(lines_of(text, "v"), kSides + 1);
  EXPECT_EQ(lines_of(text, "f"), kSides + 1);
  // What the text holds is refused on reading, pointing to .dlfl.
  EXPECT_MESSAGE_HAS(io_error([&] { read_obj_text(text, "cone.obj"); }), "cone.obj", ".dlfl");
  // The same face lines under either numbering.
  Cone other = cone(!apex_first);
  ASSERT_NO_FATAL_FAILURE(double_apex_edge(other));
  EXPECT_EQ(faces_of("\n" + text, apex_first), faces_of("\n" + write_obj_text(other.mesh), !apex_first));
}

// The OBJ writer feeds the check side by side from its own walk of the faces; the OFF
// writer has it walk every face itself (exactness_report): the same finding.
TEST_P(ObjHighValence, OffWriterFindsTheSame) {
  Cone c = cone(GetParam());
  ASSERT_NO_FATAL_FAILURE(double_apex_edge(c));
  std::vector<std::string> off_warnings;
  write_off_text(c.mesh, &off_warnings);
  ASSERT_EQ(off_warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(off_warnings[0], "OFF cannot hold this mesh exactly (1 multi-edge)");
}

INSTANTIATE_TEST_SUITE_P(Numbering, ObjHighValence, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return i.param ? std::string("ApexFirstFallbackPath") : std::string("ApexLastFastPath");
                         });

}  // namespace
}  // namespace topmod::testing
