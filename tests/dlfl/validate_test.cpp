// validate(): each invariant it checks, broken on its own in otherwise valid records, is
// reported with a message that names the element and the broken condition.
//
// The records reach validate() through adopt_mesh_arrays(check = false), the one path
// that builds a mesh from records as they are (the operators and setters cannot break
// connectivity). Its arrays hold live slots only and sizes and tallies it checks itself
// in every build, so the free-list, array-size and edge-count checks cannot be broken
// this way (the last test shows the refusal instead), and the Euler check cannot fail
// once every other check passes; those are not exercised here.
#include "dlfl/validate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {}  // namespace
}  // namespace topmod::testing

namespace topmod {
// The written records of a MeshArrays, open to the tests below (a builder can only write
// them through its setters).
struct MeshArraysTestAccess {
  static RecordArray<Mesh::CornerRecord>& corners(MeshArrays& a) { return a.corners_; }
  static RecordArray<Mesh::FaceRecord>& faces(MeshArrays& a) { return a.faces_; }
  static std::vector<uint32_t>& vertex_corners(MeshArrays& a) { return a.vertex_corner_; }
};
}  // namespace topmod

namespace topmod::testing {
namespace {

RecordArray<Mesh::CornerRecord>& corner_records(MeshArrays& a) { return MeshArraysTestAccess::corners(a); }
RecordArray<Mesh::FaceRecord>& face_records(MeshArrays& a) { return MeshArraysTestAccess::faces(a); }
std::vector<uint32_t>& vertex_corners(MeshArrays& a) { return MeshArraysTestAccess::vertex_corners(a); }

constexpr uint32_t kNone = Mesh::kNone;
constexpr uint32_t kPrimary = Mesh::kPrimaryBit;

// validate() of the mesh made of `a` unchecked. A debug build's adopt_mesh_arrays checks
// anyway and throws validate()'s first problem: that one is then the whole report.
ValidationReport report_of(MeshArrays a) {
  try {
    return validate(adopt_mesh_arrays(std::move(a), false));
  } catch (const BuildError& e) {
    return ValidationReport{{e.what()}};
  }
}

// Whether the report has a problem about `who` ("corner 3", or "" for the whole mesh)
// that says `what`.
::testing::AssertionResult reports(const ValidationReport& r, const std::string& who, const std::string& what) {
  for (const std::string& p : r.problems) {
    const bool names = who.empty() || (p.rfind(who, 0) == 0 && p.size() > who.size() &&
                                       (p[who.size()] == ' ' || p[who.size()] == ':'));
    if (names && p.find(what) != std::string::npos) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no problem of " << (who.empty() ? "the mesh" : who) << " saying \"" << what
                                       << "\" in:\n"
                                       << r.text();
}

std::string corner(uint32_t c) { return "corner " + std::to_string(c); }

// The records of the cube and the numbers of corner 0's neighbours in them.
struct CubeRecords {
  MeshArrays a;
  uint32_t next, prev, mate;  // of corner 0
  CubeRecords() : a(mesh_arrays_of(cube_mesh())) {
    const Mesh m = cube_mesh();
    next = m.next(CornerId(0)).idx;
    prev = m.prev(CornerId(0)).idx;
    mate = m.mate(CornerId(0)).idx;
  }
};

TEST(Validate, TheUntouchedRecordsAreValid) {
  // Every corruption below changes one thing in these: without it there is nothing to find.
  for (const Mesh& m : {cube_mesh(), torus_mesh(4, 3), genus3_mesh(), digon_cube_mesh()}) {
    const ValidationReport r = report_of(mesh_arrays_of(m));
    EXPECT_TRUE(r.ok()) << r.text();
  }
  EXPECT_TRUE(validate(Mesh()).ok());
}

TEST(Validate, ValidMeshesWithDeadSlotsAndPointSpheresPass) {
  Mesh m = cube_mesh();
  const CornerId c = m.first_corner(face_by_rank(m, 0));
  m.delete_edge(m.insert_edge(c, m.next(m.next(c))).edge);
  const VertexId gone = m.create_vertex({5, 5, 5}).vertex;
  m.create_vertex({6, 6, 6});
  m.delete_vertex(gone);
  ASSERT_FALSE(m.is_compact());
  EXPECT_VALID(m);
}

// ---- corners --------------------------------------------------------------------------------

TEST(Validate, CornerAtAMissingOrDeadVertex) {
  {
    CubeRecords k;
    corner_records(k.a)[0].vertex = uint32_t(k.a.positions.size());
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "refers to a dead or missing vertex"));
  }
  {
    CubeRecords k;
    vertex_corners(k.a)[corner_records(k.a)[0].vertex] = kNone;
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "refers to a dead or missing vertex"));
  }
}

TEST(Validate, CornerInAMissingOrDeadFace) {
  {
    CubeRecords k;
    corner_records(k.a)[0].face = uint32_t(face_records(k.a).size());
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "refers to a dead or missing face"));
  }
  {
    CubeRecords k;
    face_records(k.a)[corner_records(k.a)[0].face].first = kNone;
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "refers to a dead or missing face"));
  }
}

TEST(Validate, CornerLinkedToAMissingCorner) {
  for (bool next : {true, false}) {
    CubeRecords k;
    (next ? corner_records(k.a)[0].next : corner_records(k.a)[0].prev) = uint32_t(corner_records(k.a).size());
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "links to a dead corner"));
  }
}

TEST(Validate, NextAndPrevThatAreNotInverse) {
  {
    CubeRecords k;
    corner_records(k.a)[0].next = corner_records(k.a)[k.next].next;  // skips a corner, which still points back
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "next(c).prev != c"));
  }
  {
    CubeRecords k;
    corner_records(k.a)[0].prev = k.next;
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "prev(c).next != c"));
  }
}

TEST(Validate, SuccessorInAnotherFace) {
  CubeRecords k;
  // Corner 0 and its mate's successor x (another face) linked both ways.
  const uint32_t x = corner_records(k.a)[k.mate].next;
  ASSERT_NE(corner_records(k.a)[x].face, corner_records(k.a)[0].face);
  corner_records(k.a)[0].next = x;
  corner_records(k.a)[x].prev = 0;
  EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "lie in different faces"));
}

TEST(Validate, CornerWithoutAnEdgeOutsideAPointSphere) {
  CubeRecords k;
  corner_records(k.a)[0].mate = kNone;
  EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "starts no edge but is not the corner of a point-sphere"));
}

TEST(Validate, MateThatIsMissingItselfOrOneSided) {
  {
    CubeRecords k;
    corner_records(k.a)[0].mate = uint32_t(corner_records(k.a).size()) | (corner_records(k.a)[0].mate & kPrimary);
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "is paired with a dead corner"));
  }
  {
    CubeRecords k;
    corner_records(k.a)[0].mate = 0 | (corner_records(k.a)[0].mate & kPrimary);
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "is paired with itself"));
  }
  {
    CubeRecords k;
    corner_records(k.a)[0].mate = k.next | (corner_records(k.a)[0].mate & kPrimary);  // next(0)'s mate is not 0
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "its mate is not paired back with it"));
  }
}

TEST(Validate, EdgeWithTwoOrNoPrimarySides) {
  for (bool both : {true, false}) {
    CubeRecords k;
    uint32_t& a = corner_records(k.a)[0].mate;
    uint32_t& b = corner_records(k.a)[k.mate].mate;
    // Give both sides the primary bit, or take it from both.
    if (both) {
      a |= kPrimary;
      b |= kPrimary;
    } else {
      a &= ~kPrimary;
      b &= ~kPrimary;
    }
    EXPECT_TRUE(reports(report_of(std::move(k.a)), corner(0), "exactly one side of an edge must be primary"));
  }
}

TEST(Validate, MatesRunningTheSameWay) {
  CubeRecords k;
  // Corners 0 and next(0) trade mates: every pair is still symmetric with one primary
  // side, but 0 is paired with a side that does not come back from vertex(next(0)).
  const uint32_t q = k.mate, r = k.next, s = corner_records(k.a)[r].mate & Mesh::kIndexMask;
  const uint32_t p0 = corner_records(k.a)[0].mate & kPrimary, pr = corner_records(k.a)[r].mate & kPrimary;
  corner_records(k.a)[0].mate = s | p0;
  corner_records(k.a)[s].mate = 0 | (p0 ^ kPrimary);
  corner_records(k.a)[r].mate = q | pr;
  corner_records(k.a)[q].mate = r | (pr ^ kPrimary);
  const ValidationReport rep = report_of(std::move(k.a));
  EXPECT_TRUE(reports(rep, corner(0), "and its mate " + corner(s) + " do not run in opposite directions"));
}

// ---- faces ----------------------------------------------------------------------------------

TEST(Validate, FaceWhoseFirstCornerIsElsewhere) {
  CubeRecords k;
  const uint32_t f = corner_records(k.a)[0].face;
  face_records(k.a)[f].first = k.mate;
  EXPECT_TRUE(reports(report_of(std::move(k.a)), "face " + std::to_string(f), "its first corner is not in it"));
}

TEST(Validate, FaceSizeThatIsNotItsCycle) {
  CubeRecords k;
  const uint32_t f = corner_records(k.a)[0].face;
  face_records(k.a)[f].size += 1;
  EXPECT_TRUE(reports(report_of(std::move(k.a)), "face " + std::to_string(f), "has 4 corners but records 5"));
}

TEST(Validate, CornersOutsideEveryFaceCycle) {
  // The one-vertex torus (one face of four corners, all at its one vertex, opposite
  // sides mates): cut its cycle (c0 c1 c2 c3) into (c0 c1) and (c2 c3). Every corner still
  // faces its mate, but the face walks two of its four corners and c2, c3 are in no cycle.
  const Mesh torus = one_vertex_torus();
  ASSERT_EQ(counts(torus), (Counts{1, 2, 1, 1, 1}));
  MeshArrays a = mesh_arrays_of(torus);
  const uint32_t c0 = torus.first_corner(FaceId(0)).idx;
  const uint32_t c1 = corner_records(a)[c0].next, c2 = corner_records(a)[c1].next, c3 = corner_records(a)[c2].next;
  corner_records(a)[c1].next = c0;
  corner_records(a)[c0].prev = c1;
  corner_records(a)[c3].next = c2;
  corner_records(a)[c2].prev = c3;
  const ValidationReport r = report_of(std::move(a));
  EXPECT_TRUE(reports(r, "face 0", "has 2 corners but records 4"));
#ifdef NDEBUG  // a debug build reports the first problem only
  EXPECT_TRUE(reports(r, corner(c2), "is in no face cycle"));
  EXPECT_TRUE(reports(r, corner(c3), "is in no face cycle"));
#endif
}

// ---- vertices -------------------------------------------------------------------------------

TEST(Validate, VertexWhoseCornerIsElsewhere) {
  CubeRecords k;
  const uint32_t v = corner_records(k.a)[0].vertex;
  vertex_corners(k.a)[v] = k.next;
  EXPECT_TRUE(reports(report_of(std::move(k.a)), "vertex " + std::to_string(v), "its corner is not at it"));
}

TEST(Validate, PointSphereVertexWithOtherCorners) {
  // The cube and a point-sphere, whose corner is then moved to cube vertex v and made v's
  // corner: v looks like a point-sphere but has three more corners.
  Mesh m = cube_mesh();
  const uint32_t ps = m.create_vertex({5, 5, 5}).corner.idx;
  MeshArrays a = mesh_arrays_of(m);
  const uint32_t v = corner_records(a)[0].vertex;
  corner_records(a)[ps].vertex = v;
  vertex_corners(a)[v] = ps;
  EXPECT_TRUE(
      reports(report_of(std::move(a)), "vertex " + std::to_string(v), "is a point-sphere but has other corners"));
}

TEST(Validate, TwoVerticesPinchedIntoOne) {
  // Every corner of the vertex opposite v relabelled as v: the links still agree, but v's
  // rotation walks only its own three of its six corners.
  const Mesh m = cube_mesh();
  MeshArrays a = mesh_arrays_of(m);
  const VertexId v = m.vertex(CornerId(0));
  VertexId far;
  for (VertexId w : m.vertices())
    if (m.position(w) == -m.position(v)) far = w;
  ASSERT_TRUE(far.valid());
  for (auto& r : corner_records(a))
    if (r.vertex == far.idx) r.vertex = v.idx;
  EXPECT_TRUE(reports(report_of(std::move(a)), "vertex " + std::to_string(v.idx),
                      "is non-manifold: its rotation visits 3 of its 6 corners"));
}

TEST(Validate, NonFinitePosition) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Mesh m = cube_mesh();
    const VertexId v = vertex_by_rank(m, 5);
    m.set_position(v, {0, bad, 0});
    EXPECT_TRUE(reports(validate(m), "vertex " + std::to_string(v.idx), "has a non-finite position"));
  }
}

// ---- slots and counts -----------------------------------------------------------------------

TEST(Validate, RecordsWhoseCountsDoNotAddUpAreRefusedBeforeValidation) {
  // adopt_mesh_arrays() checks sizes and tallies in every build, so a dead slot on no free
  // list or a wrong edge count cannot be written: validate()'s checks of those guard the
  // operators' own bookkeeping, not what a builder hands in.
  for (int which = 0; which < 3; ++which) {
    CubeRecords k;
    if (which == 0) corner_records(k.a).push_back({0, kNone, kNone, kNone, kNone});
    if (which == 1) face_records(k.a).push_back({kNone, 0});
    if (which == 2) vertex_corners(k.a).push_back(kNone);
    EXPECT_THROW(adopt_mesh_arrays(std::move(k.a), false), BuildError) << which;
  }
  CubeRecords k;
  const Mesh::FaceRecord f0 = face_records(k.a)[0];
  k.a.set_face(0, f0.first, f0.size);  // written twice: the faces' tally has 4 corners too many
  try {
    adopt_mesh_arrays(std::move(k.a), false);
    ADD_FAILURE() << "the faces' corner tally was not checked";
  } catch (const BuildError& e) {
    EXPECT_STREQ(e.what(), "the faces have 28 corners in all, not 24");
  }
}

// ---- the report -----------------------------------------------------------------------------

TEST(Validate, ReportTextShowsTwentyProblemsThenACount) {
  ValidationReport r;
  for (int i = 0; i < 23; ++i) r.problems.push_back("problem " + std::to_string(i));
  const std::string t = r.text();
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 21);
  EXPECT_NE(t.find("problem 19\n"), std::string::npos);
  EXPECT_EQ(t.find("problem 20"), std::string::npos);
  EXPECT_NE(t.find("... and 3 more\n"), std::string::npos);
  EXPECT_TRUE(ValidationReport().ok());
  EXPECT_EQ(ValidationReport().text(), "");
}

TEST(Validate, KeepsAtMostOneThousandProblems) {
  Mesh m = torus_mesh(40, 30);  // 1200 vertices
  for (VertexId v : m.vertices()) m.set_position(v, {std::nan(""), 0, 0});
  EXPECT_EQ(validate(m).problems.size(), 1000u);
}

}  // namespace
}  // namespace topmod::testing
