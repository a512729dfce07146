// OBJ reading and writing: every statement form, the repairs, every refusal, and
// exact round trips.
#include <algorithm>
#include <cmath>
#include <limits>

#include "io/mesh_io.h"
#include "io/polygon_source.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

ReadResult obj(const std::string& text, const ReadOptions& o = {}) { return read_obj_text(text, "t.obj", o); }
std::string obj_error(const std::string& text, const ReadOptions& o = {}) {
  return io_error([&] { obj(text, o); });
}

// ---- reading -----------------------------------------------------------------------

TEST(ObjRead, CubeHasExactCountsAndFileOrder) {
  ReadResult r = obj(kCubeObj);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
  EXPECT_TRUE(r.warnings.empty());
  // Vertices and faces keep the file's order.
  EXPECT_EQ(r.mesh.position(VertexId(6)), Vec3(1, 1, 1));
  std::vector<uint32_t> f0;
  for (CornerId c : r.mesh.face_corners(FaceId(0))) f0.push_back(r.mesh.vertex(c).idx);
  EXPECT_EQ(f0, (std::vector<uint32_t>{3, 2, 1, 0}));
}

TEST(ObjRead, AllFourCornerFormsKeepDataPerCorner) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "vt 0.5 0.25\nvt 0.75 1\nvt 0.125 0\n"
      "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\n"
      "f 1 3 2\n"               // v
      "f 1/1 2/2 4/3\n"         // v/t
      "f 1//1 4//2 3//3\n"      // v//n
      "f 2/3/2 3/2/3 4/1/1\n";  // v/t/n
  ReadResult r = obj(text);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{4, 6, 4, 1, 0}));
  ASSERT_TRUE(r.mesh.has_texcoords());
  ASSERT_TRUE(r.mesh.has_normals());
  // Corners are stored in file order: face 1's second corner is "2/2", face 3's first "2/3/2".
  const Mesh& m = r.mesh;
  EXPECT_EQ(m.texcoord(m.corner_at(FaceId(1), 1)), Vec2(0.75, 1));
  EXPECT_EQ(m.texcoord(m.corner_at(FaceId(1), 2)), Vec2(0.125, 0));
  EXPECT_EQ(m.normal(m.corner_at(FaceId(2), 1)), Vec3(0, -1, 0));
  EXPECT_EQ(m.texcoord(m.corner_at(FaceId(3), 0)), Vec2(0.125, 0));
  EXPECT_EQ(m.normal(m.corner_at(FaceId(3), 0)), Vec3(0, -1, 0));
  EXPECT_EQ(m.normal(m.corner_at(FaceId(3), 2)), Vec3(0, 0, -1));
  // Corners that name none get zero.
  EXPECT_EQ(m.texcoord(m.corner_at(FaceId(0), 0)), Vec2(0, 0));
  EXPECT_EQ(m.normal(m.corner_at(FaceId(1), 0)), Vec3(0, 0, 0));
}

TEST(ObjRead, NegativeIndicesCountBackFromTheLastElement) {
  // Each face right after its own vertices, indexed relatively.
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -1 -2\n"
      "v 0 0 1\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -1\n";
  ReadResult rel = obj(text);
  ReadResult abs = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 3 2\nv 0 0 1\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  EXPECT_VALID(rel.mesh);
  EXPECT_TRUE(rel.mesh == abs.mesh);
  EXPECT_EQ(counts(rel.mesh), (Counts{4, 6, 4, 1, 0}));
}

TEST(ObjRead, NGonsAndCommentsAndToleratedStatements) {
  // Two hexagons over the same six vertices: a closed "pillow", V=6 E=6 F=2, genus 0.
  const std::string text =
      "# a comment\n"
      "mtllib pillow.mtl\n"
      "o pillow\n"
      "g top bottom\n"
      "s 1\n"
      "v 1 0 0\nv 0.5 0.8 0\nv -0.5 0.8 0\nv -1 0 0\nv -0.5 -0.8 0\nv 0.5 -0.8 0\n"
      "vp 0.5\n"
      "l 1 2 3\n"
      "p 4\n"
      "usemtl top\n"
      "f 1 2 3 4 5 6 # trailing comment\n"
      "usemtl bottom\n"
      "f 6 5 4 3 2 1\n"
      "frobnicate 3\n";
  ReadResult r = obj(text);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{6, 6, 2, 1, 0}));
  EXPECT_EQ(r.mtllib, "pillow.mtl");
  EXPECT_EQ(face_material_names(r.mesh), (std::vector<std::string>{"top", "bottom"}));
  // l/p, the free-form statement and the unknown one are each reported, with its line.
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_MESSAGE_HAS(r.warnings[0], "2 line and point elements");
  EXPECT_MESSAGE_HAS(r.warnings[1], "free-form");
  EXPECT_MESSAGE_HAS(r.warnings[2], "t.obj:19:", "'frobnicate'");
}

TEST(ObjRead, CommasBetweenCoordinates) {
  ReadResult r = obj("v 1.0, 2.5, -3\nv 0,0,0\nv 1,0,0\nf 1 2 3\n");
  EXPECT_EQ(r.mesh.position(VertexId(0)), Vec3(1, 2.5, -3));
  EXPECT_EQ(r.mesh.position(VertexId(2)), Vec3(1, 0, 0));
}

TEST(ObjRead, CrlfBomAndMissingLastNewlineGiveTheSameMesh) {
  const std::string lf = kCubeObj;
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  std::string cr;
  for (char c : lf) cr += c == '\n' ? '\r' : c;
  const Mesh ref = obj(lf).mesh;
  EXPECT_TRUE(obj(crlf).mesh == ref);
  EXPECT_TRUE(obj("\xef\xbb\xbf" + lf).mesh == ref);
  EXPECT_TRUE(obj(lf.substr(0, lf.size() - 1)).mesh == ref);
  EXPECT_TRUE(obj(crlf.substr(0, crlf.size() - 2)).mesh == ref);
  EXPECT_TRUE(obj(cr).mesh == ref);  // old Mac line ends
  // Tabs and runs of blanks separate as well.
  std::string tabs = lf;
  for (char& c : tabs)
    if (c == ' ') c = '\t';
  EXPECT_TRUE(obj(tabs).mesh == ref);
}

TEST(ObjRead, ErrorLinesCountCrlfLinesOnce) {
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\r\nv 1 0 0\r\n\r\nf 1 2 5\r\n"), "t.obj:4:");
}

TEST(ObjRead, UnusedVerticesAreDroppedWithAWarning) {
  ReadResult r = obj("v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 7 7 7\nf 2 4 3\nf 2 3 5\nf 2 5 4\nf 3 4 5\n");
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{4, 6, 4, 1, 0}));
  EXPECT_EQ(r.dropped_vertices, 2u);
  EXPECT_EQ(r.mesh.position(VertexId(0)), Vec3(0, 0, 0));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(r.warnings[0], "dropped 2 vertices");
}

TEST(ObjRead, OpenMeshIsClosedByBoundaryFaces) {
  // The cube without its top: one boundary loop of 4 edges.
  std::string text = kCubeObj;
  text = text.substr(0, text.find("f 5 6 7 8\n")) + text.substr(text.find("f 1 2 6 5\n"));
  ReadResult r = obj(text);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(r.boundary_faces, 1u);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));  // boundary faces count in F and genus
  EXPECT_EQ(compute_stats(r.mesh).boundary_faces, 1u);
  EXPECT_TRUE(r.mesh.is_boundary(FaceId(5)));
  EXPECT_EQ(r.mesh.degree(FaceId(5)), 4u);
  // Without closing, the open mesh is refused naming the edge's face line.
  ReadOptions strict;
  strict.close_boundaries = false;
  EXPECT_MESSAGE_HAS(obj_error(text, strict), "t.obj:", "open mesh");
}

TEST(ObjRead, InconsistentWindingIsTurnedToAgreeWithTheFirstFace) {
  std::string text = kCubeObj;
  const size_t at = text.find("f 2 3 7 6\n");
  text.replace(at, 10, "f 6 7 3 2\n");  // face 3 wound backwards
  ReadResult r = obj(text);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(r.reoriented_faces, 1u);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
  // It now reads as in the correctly wound cube (same cyclic order).
  EXPECT_EQ(corner_cycles(r.mesh), corner_cycles(obj(kCubeObj).mesh));
  std::vector<uint32_t> f3;
  for (CornerId c : r.mesh.face_corners(FaceId(3))) f3.push_back(r.mesh.vertex(c).idx);
  std::rotate(f3.begin(), std::min_element(f3.begin(), f3.end()), f3.end());
  EXPECT_EQ(f3, (std::vector<uint32_t>{1, 2, 6, 5}));
  // With reorientation off it is refused.
  ReadOptions strict;
  strict.reorient = false;
  EXPECT_MESSAGE_HAS(obj_error(text, strict), "t.obj:");
}

TEST(ObjRead, FaceWithARepeatedVertexThatPairsIsRead) {
  // One face running round a path 1-2-3 (a tree on the sphere): V=3 E=2 F=1, genus 0.
  ReadResult r = obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3 2\n");
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{3, 2, 1, 1, 0}));
  EXPECT_EQ(r.boundary_faces, 0u);
  EXPECT_EQ(r.mesh.valence(VertexId(1)), 2u);
}

TEST(ObjRead, PairingAPolygonListCannotExpressIsRefusedPointingToDlfl) {
  // A tetrahedron whose edge 1-2 is doubled with a 2-gon between the two copies:
  // a valid mesh, but as a polygon list edge 1-2 is used four times.
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "f 1 2 3\nf 1 4 2\nf 2 4 3\nf 1 3 4\nf 2 1\n";
  EXPECT_MESSAGE_HAS(obj_error(text), "t.obj:", ".dlfl");
  // A face that runs along one edge twice in the same direction.
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 1 2 4\n"), "t.obj:5:", ".dlfl");
  // A self-loop (a vertex twice in a row).
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2 3\n"), "t.obj:4:", "self-loop", ".dlfl");
}

TEST(ObjRead, WeldMergesAnUnweldedCube) {
  // Six quads, each with its own four vertices (as a patch-based exporter writes them).
  const Mesh cube = obj(kCubeObj).mesh;
  std::string text;
  int n = 0;
  for (FaceId f : cube.faces()) {
    std::string face = "f";
    for (CornerId c : cube.face_corners(f)) {
      const Vec3 p = cube.position(cube.vertex(c));
      // Copies differ by less than the weld distance.
      text += "v " + std::to_string(p.x + 1e-9 * n) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
      face += ' ';
      face += std::to_string(++n);
    }
    text += face + "\n";
  }
  ReadResult unwelded = obj(text);
  EXPECT_EQ(counts(unwelded.mesh), (Counts{24, 24, 12, 6, 0}));  // six quads, each closed by a boundary quad
  EXPECT_EQ(unwelded.boundary_faces, 6u);
  ReadOptions weld;
  weld.weld_epsilon = 1e-6;
  ReadResult welded = obj(text, weld);
  EXPECT_VALID(welded.mesh);
  EXPECT_EQ(welded.welded_vertices, 16u);
  EXPECT_EQ(welded.boundary_faces, 0u);
  EXPECT_EQ(counts(welded.mesh), (Counts{8, 12, 6, 1, 0}));
  // Face by face, corner by corner, the same points as the welded cube.
  for (FaceId f : cube.faces())
    for (uint32_t k = 0; k < 4; ++k)
      EXPECT_EQ(welded.mesh.position(welded.mesh.vertex(welded.mesh.corner_at(f, k))),
                cube.position(cube.vertex(cube.corner_at(f, k))));
  bool warned = false;
  for (const std::string& w : welded.warnings) warned |= contains(w, "welded 16 vertices");
  EXPECT_TRUE(warned);
}

TEST(ObjRead, WeldDropsFacesItDegenerates) {
  // A tetrahedron plus a sliver triangle whose two close corners weld together.
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1e-9 0\n"
      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 2 5 3\n";
  ReadOptions weld;
  weld.weld_epsilon = 1e-6;
  // Welded, the sliver is (2 2 3): left with two corners and dropped.
  ReadResult r = obj(text, weld);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(r.welded_vertices, 1u);
  EXPECT_EQ(r.dropped_faces, 1u);
  EXPECT_EQ(counts(r.mesh), (Counts{4, 6, 4, 1, 0}));
  ReadOptions bad;
  bad.weld_epsilon = -1;
  EXPECT_THROW(obj(text, bad), InvalidInput);
  bad.weld_epsilon = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(obj(text, bad), InvalidInput);
}

TEST(ObjRead, WeldMergesIntoTheFirstVertexWithinEpsilonOnly) {
  // 0 and 1 are 0.6 apart, 1 and 2 are 0.6 apart: with eps 1, 1 joins 0, and 2 (1.2
  // from 0) stays: a vertex merges into a kept vertex closer than eps, not by chains.
  io_detail::PolygonSource src;
  src.input.positions = {{0, 0, 0}, {0.6, 0, 0}, {1.2, 0, 0}, {1.2, 0, 0.5}};
  src.input.add_face({0, 1, 2, 3});
  src.face_line = {1};
  size_t dropped = 0;
  EXPECT_EQ(io_detail::weld_vertices(src, 1.0, &dropped), 2u);  // 1 -> 0, 3 -> 2
  EXPECT_EQ(src.input.positions.size(), 2u);
  EXPECT_EQ(src.input.positions[1], Vec3(1.2, 0, 0));
  // The face became (0 0 2 2): two corners are left, so it is dropped.
  EXPECT_EQ(dropped, 1u);
  EXPECT_EQ(src.input.num_faces(), 0u);
}

// ---- refusals ------------------------------------------------------------------------

TEST(ObjRefuse, IndexZeroOutOfRangeAndBadTokens) {
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "t.obj:4:", "index 0", "start at 1");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n"), "t.obj:5:", "vertex index 4", "out of range",
                     "3 vertices");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"), "t.obj:4:", "relative", "-4");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n"),
                     "t.obj:5:", "texture coordinate index 2");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n"), "t.obj:4:", "normal index 1");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/0 2/1 3/1\n"), "t.obj:5:", "index 0");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x3\n"), "t.obj:4:", "'x3'");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n"),
                     "t.obj:4:", "out of range");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "t.obj:1:", "needs 3 numbers", "found 2");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 zero\n"), "t.obj:1:", "'zero'", "not a number");
}

TEST(ObjRefuse, NanAndInfinity) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999"}) {
    const std::string text = std::string("v 0 0 0\nv 1 0 0\nv 0 ") + bad + " 0\nf 1 2 3\n";
    EXPECT_MESSAGE_HAS(obj_error(text), "t.obj:3:", "not a finite number");
  }
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn nan 0 1\nf 1//1 2//1 3//1\n"), "t.obj:4:", "finite");
  // A number too small to represent is zero, not an error.
  ReadResult r = obj("v 1e-999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(r.mesh.position(VertexId(0)).x, 0.0);
}

TEST(ObjRefuse, EmptyFaceAndTooFewCorners) {
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf\n"), "t.obj:5:", "empty face");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf   # nothing\n"), "t.obj:5:", "empty face");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 2\n"), "t.obj:5:", "at least 2");
}

TEST(ObjRefuse, NoFace) {
  EXPECT_MESSAGE_HAS(obj_error(""), "t.obj:", "no faces");
  EXPECT_MESSAGE_HAS(obj_error("# only a comment\n"), "no faces");
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 1 1\n"), "no faces", "2 vertices");
}

TEST(ObjRefuse, Utf16AndBinary) {
  // "v 0 0 0\n" as UTF-16 little and big endian, with and without a byte order mark.
  std::string le = "\xff\xfe", be = "\xfe\xff", le_plain;
  for (char c : std::string("v 0 0 0\nv 1 0 0\n")) {
    le += c;
    le += '\0';
    be += '\0';
    be += c;
    le_plain += c;
    le_plain += '\0';
  }
  EXPECT_MESSAGE_HAS(obj_error(le), "t.obj:", "UTF-16");
  EXPECT_MESSAGE_HAS(obj_error(be), "UTF-16");
  EXPECT_MESSAGE_HAS(obj_error(le_plain), "UTF-16");
  EXPECT_MESSAGE_HAS(obj_error(std::string("\x00\x00\xfe\xff\x00\x00\x00v", 8)), "UTF-32");
  // Binary garbage: with NUL bytes, and without any (high bytes only).
  std::string garbage;
  uint32_t x = 12345;
  for (int i = 0; i < 4096; ++i) {
    x = x * 1103515245u + 12345u;
    garbage += char(x >> 24);
  }
  EXPECT_MESSAGE_HAS(obj_error(kCubeObj + garbage), "t.obj:");
  std::string high;
  for (char c : garbage) high += char(c | 0x80);
  EXPECT_MESSAGE_HAS(obj_error(high), "t.obj:1:", "not OBJ text");
  EXPECT_MESSAGE_HAS(obj_error(std::string(kCubeObj) + "v 0 0 0\x01\n"), "t.obj:15:");
}

TEST(ObjRefuse, NonOrientableMoebiusStrip) {
  // Five quads round a strip with one half twist: vertices a_i = 2i+1 (top), b_i = 2i+2
  // (bottom), and the last quad glues a_4,b_4 to b_0,a_0.
  std::string text;
  for (int i = 0; i < 5; ++i) {
    const double t = 2 * M_PI * i / 5;
    text += "v " + std::to_string(std::cos(t)) + " " + std::to_string(std::sin(t)) + " 0.2\n";
    text += "v " + std::to_string(std::cos(t)) + " " + std::to_string(std::sin(t)) + " -0.2\n";
  }
  text += "f 1 2 4 3\nf 3 4 6 5\nf 5 6 8 7\nf 7 8 10 9\nf 9 10 1 2\n";
  const std::string msg = obj_error(text);
  EXPECT_MESSAGE_HAS(msg, "non-orientable");
  EXPECT_TRUE(contains(msg, "t.obj:11:") || contains(msg, "t.obj:15:")) << msg;
}

TEST(ObjRefuse, NonManifoldEdgeAndVertex) {
  // Three triangles on one edge.
  EXPECT_MESSAGE_HAS(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"),
                     "non-manifold edge", "3 faces", "t.obj:");
  // Two tetrahedra sharing only vertex 1.
  const std::string two =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
      "f 1 5 6\nf 1 6 7\nf 1 7 5\nf 5 7 6\n";
  EXPECT_MESSAGE_HAS(obj_error(two), "non-manifold vertex", "t.obj:");
}

TEST(ObjRefuse, LongLinesAreReadHoweverLong) {
  // A 1 MB comment line, then a cube.
  ReadResult r = obj("#" + std::string(1 << 20, 'x') + "\n" + kCubeObj);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
  // A 1 MB line of garbage without a newline is refused, naming line 1.
  EXPECT_MESSAGE_HAS(obj_error("v " + std::string(1 << 20, '7') + "x"), "t.obj:1:");
  // Two 100000-gons over the same vertices (a pillow): the face lines are ~700 kB each.
  std::string text;
  const int n = 100000;
  for (int i = 0; i < n; ++i) text += "v " + std::to_string(i) + " 0 0\n";
  std::string f1 = "f", f2 = "f";
  for (int i = 1; i <= n; ++i) {
    (f1 += ' ') += std::to_string(i);
    (f2 += ' ') += std::to_string(n + 1 - i);
  }
  ReadResult big = obj(text + f1 + "\n" + f2 + "\n");
  EXPECT_VALID(big.mesh);
  EXPECT_EQ(counts(big.mesh), (Counts{n, n, 2, 1, 0}));
}

// ---- writing -------------------------------------------------------------------------

// Positions and faces only: what the exact round trips of connectivity compare.
WriteOptions no_normals() {
  WriteOptions o;
  o.normals = NormalsMode::none;
  return o;
}

TEST(ObjWrite, OurOwnOutputRoundTripsTextExactly) {
  // Written in the writer's own form, the text comes back unchanged.
  EXPECT_EQ(write_obj_text(obj(kCubeObj).mesh, no_normals()), kCubeObj);
  // The normals written are computed (a tetrahedron's edges are all creases at 30
  // degrees: each corner has its face's normal), so this file gives them so.
  const std::string tex =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "vt 0.5 0.25\nvt 0.75 1\nvt 0.125 0\n"
      "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 0.5773502691896257 0.5773502691896257 0.5773502691896257\n"
      "usemtl red\n"
      "s off\n"
      "f 1/1/1 3/2/1 2/3/1\n"
      "f 1/1/2 2/3/2 4/2/2\n"
      "usemtl blue\n"
      "f 1/1/3 4/2/3 3/3/3\n"
      "usemtl red\n"
      "f 2/3/4 3/2/4 4/1/4\n";
  EXPECT_EQ(write_obj_text(obj(tex).mesh), tex);
}

TEST(ObjWrite, MeshFileMeshKeepsTheMeshExactly) {
  const std::string tex =
      "v 0.1 0.2 0.30000000000000004\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "vt 0.3333333333333333 1e-300\nvt -0 2\n"
      "vn 0 0 -1\n"
      "f 1/1/1 3/2/1 2/1/1\nf 1/2/1 2/2/1 4/1/1\nf 1/1/1 4/2/1 3/1/1\nf 2/2/1 3/1/1 4/1/1\n";
  // The file's normals are not the computed ones the writer writes, so the mesh that
  // is kept exactly is the one read from the writer's own file.
  const Mesh m = obj(write_obj_text(obj(tex).mesh)).mesh;
  const std::string once = write_obj_text(m);
  const Mesh back = obj(once).mesh;
  EXPECT_TRUE(back == m);
  EXPECT_EQ(write_obj_text(back), once);
  EXPECT_EQ(m.position(VertexId(0)).z, 0.1 + 0.2);
  EXPECT_EQ(m.texcoord(m.corner_at(FaceId(0), 0)), Vec2(1.0 / 3, 1e-300));
}

TEST(ObjWrite, ExtremeNumbersRoundTripExactly) {
  const std::vector<double> values = {0.1 + 0.2,      1.0 / 3, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                                      -123456789.125, 1e21,    1e-7,   123456789012345678.0,    -0.0};
  Mesh m = obj(kCubeObj).mesh;
  for (size_t i = 0; i < 8; ++i)
    m.set_position(VertexId(uint32_t(i)),
                   {values[i], values[(i + 1) % values.size()], values[(i + 2) % values.size()]});
  const Mesh back = obj(write_obj_text(m)).mesh;
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(m.position(VertexId(i)), back.position(VertexId(i))) << i;
  }
}

TEST(ObjWrite, OpenMeshRoundTripsUnchanged) {
  std::string text = kCubeObj;
  text = text.substr(0, text.find("f 5 6 7 8\n")) + text.substr(text.find("f 1 2 6 5\n"));
  ReadResult r = obj(text);
  ASSERT_EQ(r.boundary_faces, 1u);
  EXPECT_EQ(write_obj_text(r.mesh, no_normals()), text);  // the boundary face is left out again
  const std::string off = write_off_text(r.mesh);
  EXPECT_EQ(off.substr(0, off.find('\n', 4) + 1), "OFF\n8 5 12\n");  // five faces: not the boundary one
}

TEST(ObjWrite, MaterialsAndOptions) {
  Mesh m = obj(kCubeObj).mesh;
  const uint32_t red = m.add_material("red"), green = m.add_material("green");
  m.set_material(FaceId(1), red);
  m.set_material(FaceId(2), red);
  m.set_material(FaceId(4), green);
  const std::string text = write_obj_text(m, {}, nullptr, "cube.mtl");
  EXPECT_EQ(text.substr(0, 16), "mtllib cube.mtl\n");
  ReadResult back = obj(text);
  EXPECT_EQ(face_material_names(back.mesh), face_material_names(m));
  EXPECT_EQ(back.mtllib, "cube.mtl");
  EXPECT_EQ(face_material_names(m), (std::vector<std::string>{"default", "red", "red", "default", "green", "default"}));
  // Normals and texture coordinates can be left out.
  ReadResult tex = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n");
  WriteOptions none;
  none.normals = NormalsMode::none;
  none.texcoords = false;
  EXPECT_EQ(write_obj_text(tex.mesh, none), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  WriteOptions only_n;
  only_n.texcoords = false;
  EXPECT_EQ(write_obj_text(tex.mesh, only_n), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\ns off\nf 1//1 2//1 3//1\n");
}

// The face lines of an OBJ text, each as its vertex numbers rotated to start at the smallest.
std::vector<std::vector<int>> face_cycles(const std::string& text) {
  std::vector<std::vector<int>> out;
  size_t at = 0;
  while ((at = text.find("\nf ", at)) != std::string::npos) {
    const size_t end = text.find('\n', at + 1);
    std::vector<int> f;
    std::string line = text.substr(at + 3, end - at - 3);
    for (size_t p = 0; p < line.size();) {
      f.push_back(std::stoi(line.substr(p)));
      p = line.find(' ', p);
      if (p == std::string::npos) break;
      ++p;
    }
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    out.push_back(f);
    at = end;
  }
  return out;
}

TEST(ObjWrite, EditedMeshIsWrittenInRankOrderWithoutChangingIt) {
  // Deleting edge 4-3 (1-based) leaves dead slots and merges faces 0 and 4 into the
  // hexagon (3 2 1 4 8 7): face 0 runs 4->3->2->1, face 4 runs 3->4->8->7; without the
  // edge the walk goes 3->2->1->4 and on 4->8->7->3.
  Mesh m = obj(kCubeObj).mesh;
  const CornerId c = m.first_corner(FaceId(0));
  ASSERT_EQ(m.vertex(c).idx, 3u);
  ASSERT_EQ(m.vertex(m.next(c)).idx, 2u);
  m.delete_edge(m.edge(c));
  ASSERT_VALID(m);
  ASSERT_FALSE(m.is_compact());
  const Mesh before = m;
  const std::string text = write_obj_text(m);
  EXPECT_TRUE(m == before);
  const auto cycles = face_cycles("\n" + text);
  ASSERT_EQ(cycles.size(), 5u);
  bool found = false;
  for (const auto& f : cycles) found |= f == std::vector<int>{1, 4, 8, 7, 3, 2};
  EXPECT_TRUE(found) << text;
  ReadResult back = obj(text);
  EXPECT_VALID(back.mesh);
  EXPECT_EQ(counts(back.mesh), counts(m));
  EXPECT_EQ(write_obj_text(back.mesh), text);
}

TEST(ObjWrite, VerticesAreNumberedByRank) {
  // Two point-spheres, the first deleted: the live one in slot 9 has rank 8 and is the
  // ninth 'v' line; nothing is written for the dead slot.
  Mesh m = obj(kCubeObj).mesh;
  const auto a = m.create_vertex({5, 5, 5});
  m.create_vertex({6, 6, 6});
  m.delete_vertex(a.vertex);
  ASSERT_VALID(m);
  const std::string text = write_obj_text(m, no_normals());
  const std::string v_lines = text.substr(0, text.find("f "));
  EXPECT_EQ(v_lines, std::string(kCubeObj).substr(0, std::string(kCubeObj).find("f ")) + "v 6 6 6\n");
  EXPECT_EQ(text.substr(text.find("f ")), std::string(kCubeObj).substr(std::string(kCubeObj).find("f ")));
}

TEST(ObjWrite, WarnsWhatOBJCannotHold) {
  std::vector<std::string> warnings;
  write_obj_text(obj(kCubeObj).mesh, {}, &warnings);
  EXPECT_TRUE(warnings.empty());
  // A point-sphere beside the cube.
  Mesh m = obj(kCubeObj).mesh;
  m.create_vertex({3, 3, 3});
  write_obj_text(m, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(warnings[0], "1 point-sphere", ".dlfl");
  // A 2-gon and a multi-edge: split a face along one of its own edges.
  Mesh two = obj(kCubeObj).mesh;
  const CornerId c = two.first_corner(FaceId(0));
  two.insert_edge(c, two.next(c));
  ASSERT_VALID(two);
  warnings.clear();
  write_obj_text(two, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(warnings[0], "1 2-gon", "1 multi-edge", ".dlfl");
  // What OBJ made of it is refused on reading, pointing to .dlfl.
  EXPECT_MESSAGE_HAS(obj_error(write_obj_text(two)), ".dlfl");
  // A self-loop: join two corners of one vertex in different faces.
  Mesh loop = obj(kCubeObj).mesh;
  std::vector<CornerId> at0;
  for (CornerId k : loop.vertex_corners(VertexId(0))) at0.push_back(k);
  loop.insert_edge(at0[0], at0[1]);
  ASSERT_VALID(loop);
  warnings.clear();
  write_obj_text(loop, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(warnings[0], "1 self-loop", ".dlfl");
}

}  // namespace
}  // namespace topmod::testing
