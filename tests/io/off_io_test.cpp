// OFF reading and writing.
#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

ReadResult off(const std::string& text, const ReadOptions& o = {}) { return read_off_text(text, "t.off", o); }
std::string off_error(const std::string& text) {
  return io_error([&] { off(text); });
}

const char* const kCubeOff =
    "OFF\n"
    "8 6 12\n"
    "-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
    "4 3 2 1 0\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

TEST(OffRead, CubeMatchesTheObjCube) {
  ReadResult r = off(kCubeOff);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
  EXPECT_TRUE(r.mesh == read_obj_text(kCubeObj, "t.obj").mesh);
}

TEST(OffRead, VariantsCommentsColoursAndLayout) {
  const Mesh ref = off(kCubeOff).mesh;
  // Counts on the header line, comments, blank lines, CRLF.
  std::string t1 = "# cube\r\nOFF 8 6 0\r\n\r\n";
  const std::string body = std::string(kCubeOff).substr(std::string(kCubeOff).find("-1 -1 -1"));
  for (char c : body) t1 += c == '\n' ? std::string("  # note\r\n") : std::string(1, c);
  EXPECT_TRUE(off(t1).mesh == ref);
  // COFF: a colour after each vertex and each face; NOFF: a normal after each vertex.
  std::string coff = "COFF\n8 6 12\n", noff = "NOFF\n8 6 12\n";
  size_t at = std::string(kCubeOff).find("-1 -1 -1");
  std::string rest = std::string(kCubeOff).substr(at);
  int line = 0;
  for (size_t p = 0; p < rest.size();) {
    const size_t e = rest.find('\n', p);
    const std::string l = rest.substr(p, e - p);
    coff += l + (line < 8 ? " 0.5 0.5 0.5 1" : " 255 0 0") + "\n";
    noff += l + (line < 8 ? " 0 0 1" : "") + "\n";
    ++line;
    p = e + 1;
  }
  EXPECT_TRUE(off(coff).mesh == ref);
  EXPECT_TRUE(off(noff).mesh == ref);
  EXPECT_TRUE(off("\xef\xbb\xbf" + std::string(kCubeOff)).mesh == ref);
}

TEST(OffRead, OpenMeshAndDroppedVertices) {
  // The cube without its top, plus a vertex no face uses.
  const std::string text =
      "OFF\n9 5 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n9 9 9\n"
      "4 3 2 1 0\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  ReadResult r = off(text);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(r.boundary_faces, 1u);
  EXPECT_EQ(r.dropped_vertices, 1u);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
  // Written back, the boundary face stays out (the unused vertex is gone).
  EXPECT_EQ(write_off_text(r.mesh),
            "OFF\n8 5 12\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
            "4 3 2 1 0\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
}

TEST(OffWrite, OurOwnOutputRoundTripsTextExactly) {
  EXPECT_EQ(write_off_text(off(kCubeOff).mesh), kCubeOff);
  std::vector<std::string> warnings;
  ReadResult tex = read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1 1\nf 1/1 2/1 3/1\n", "t.obj");
  write_off_text(tex.mesh, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(warnings[0], "texture coordinates");
}

TEST(OffRefuse, HeaderAndCounts) {
  EXPECT_MESSAGE_HAS(off_error(""), "t.off:", "empty");
  EXPECT_MESSAGE_HAS(off_error("PLY\n3 1 0\n"), "t.off:1:", "OFF header", "'PLY'");
  EXPECT_MESSAGE_HAS(off_error("4OFF\n1 1 0\n0 0 0 0\n"), "t.off:1:", "not supported");
  EXPECT_MESSAGE_HAS(off_error("OFF BINARY\n"), "t.off:1:", "binary OFF");
  EXPECT_MESSAGE_HAS(off_error("OFF\n"), "t.off:1:", "counts");
  EXPECT_MESSAGE_HAS(off_error("OFF\nx 1 0\n"), "t.off:2:", "number of vertices");
  EXPECT_MESSAGE_HAS(off_error("OFF\n3 -1 0\n"), "t.off:2:", "negative");
}

TEST(OffRefuse, HugeCountsAreBoundedByTheFileSize) {
  // The counts would need terabytes; nothing is allocated from them.
  EXPECT_MESSAGE_HAS(off_error("OFF\n4000000000000 1 0\n0 0 0\n"), "t.off:2:", "announces",
                     "more than the rest of the file");
  EXPECT_MESSAGE_HAS(off_error("OFF\n3 9223372036854775807 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                     "t.off:2:", "announces");
  EXPECT_MESSAGE_HAS(off_error("OFF\n99999999999999999999999 1 0\n"), "t.off:2:", "announces");
  // A face claiming more corners than its line holds.
  EXPECT_MESSAGE_HAS(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"), "t.off:6:", "lists 3");
}

TEST(OffRefuse, BadVerticesAndFaces) {
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  EXPECT_MESSAGE_HAS(off_error(head + "0 nan 0\n3 0 1 2\n"), "t.off:5:", "finite");
  EXPECT_MESSAGE_HAS(off_error(head + "0 inf 0\n3 0 1 2\n"), "t.off:5:", "finite");
  EXPECT_MESSAGE_HAS(off_error(head + "0 1\n3 0 1 2\n"), "t.off:5:", "three coordinates");
  EXPECT_MESSAGE_HAS(off_error(head + "0 1 0\n3 0 1 3\n"), "t.off:6:", "vertex index 3", "0 to 2");
  EXPECT_MESSAGE_HAS(off_error(head + "0 1 0\n3 0 -1 2\n"), "t.off:6:", "vertex index -1");
  EXPECT_MESSAGE_HAS(off_error(head + "0 1 0\n0\n"), "t.off:6:", "empty face");
  EXPECT_MESSAGE_HAS(off_error(head + "0 1 0\n3 0 1 x\n"), "t.off:6:", "'x'");
  // Too short for its counts: refused by the size bound, or (with room to spare) at its end.
  EXPECT_MESSAGE_HAS(off_error("OFF\n3 1 0\n0 0 0\n"), "t.off:2:", "announces");
  EXPECT_MESSAGE_HAS(off_error(head + "0 1 0\n# a long comment line\n"), "t.off:", "ends after 0 of the 1 faces");
  EXPECT_MESSAGE_HAS(off_error("OFF\n3 1 0\n0.000000 0.000000 0.000000\n"), "ends after 1 of the 3 vertices");
  EXPECT_MESSAGE_HAS(off_error("OFF\n0 0 0\n"), "no faces");
  EXPECT_MESSAGE_HAS(off_error(std::string("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\x00\n", 36)), "binary");
  EXPECT_MESSAGE_HAS(off_error("\xff\xfeO\0F\0F\0"), "UTF-16");
}

}  // namespace
}  // namespace topmod::testing
