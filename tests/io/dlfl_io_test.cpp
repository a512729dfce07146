// The native .dlfl format: the original's sample files, exact round trips of what
// OBJ cannot hold, and refusals.
#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>

#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

ReadResult dlfl(const std::string& text) { return read_dlfl_text(text, "t.dlfl"); }
std::string dlfl_error(const std::string& text) {
  return io_error([&] { dlfl(text); });
}
Mesh cube() { return read_obj_text(kCubeObj, "cube.obj").mesh; }

// Mesh -> .dlfl -> mesh keeps the storage exactly (for a mesh without dead slots,
// whose faces own consecutive corners), and our text comes back unchanged.
void expect_exact_round_trip(const Mesh& m) {
  const std::string text = write_dlfl_text(m);
  ReadResult back = dlfl(text);
  EXPECT_VALID(back.mesh);
  EXPECT_TRUE(back.mesh == m) << text;
  EXPECT_EQ(write_dlfl_text(back.mesh), text);
}

// ---- the original's files ------------------------------------------------------------

struct Sample {
  const char* file;
  Counts counts;  // from assets/README.md (the original's own counts)
};
const Sample kSamples[] = {
    {"cube-identity.dlfl", {8, 12, 6, 1, 0}},
    {"dodecahedron-identity.dlfl", {20, 30, 12, 1, 0}},
    {"genus3hexa1-identity.dlfl", {161, 247, 82, 1, 3}},
    {"cube-connect_faces.dlfl", {44, 88, 44, 1, 1}},
    {"tetrahedron-sierpinski.dlfl", {10, 30, 16, 1, 3}},
    {"cube-menger.dlfl", {64, 156, 84, 1, 5}},
};

TEST(DlflSamples, LoadWithTheOriginalsCounts) {
  for (const Sample& s : kSamples) {
    SCOPED_TRACE(s.file);
    ReadResult r = read_mesh(asset(std::string("topmod/dlfl/") + s.file));
    EXPECT_VALID(r.mesh);
    EXPECT_EQ(counts(r.mesh), s.counts);
    EXPECT_EQ(r.mtllib, "none.mtl");
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_TRUE(r.mesh.has_normals());  // the original writes its corner normals
    EXPECT_FALSE(r.mesh.has_materials());
    // Its texture coordinates are all zero except after the Sierpinski remeshing.
    EXPECT_EQ(r.mesh.has_texcoords(), std::string(s.file) == "tetrahedron-sierpinski.dlfl");
  }
}

// Counts taken from the file text itself, independently of the reader.
struct TextCounts {
  size_t two_gons = 0, self_loops = 0;
};
TextCounts count_in_text(const std::string& text) {
  std::vector<int> fv_vertex;
  std::vector<std::pair<int, int>> edges;
  std::istringstream in(text);
  std::string line;
  TextCounts c;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string kw;
    l >> kw;
    if (kw == "fv") {
      int v;
      l >> v;
      fv_vertex.push_back(v);
    } else if (kw == "e") {
      int a, b;
      l >> a >> b;
      edges.push_back({a, b});
    } else if (kw == "f") {
      int n = 0, x;
      while (l >> x) ++n;
      c.two_gons += n == 2;
    }
  }
  // A self-loop's two sides both start at its one vertex.
  for (auto [a, b] : edges) c.self_loops += fv_vertex[size_t(a)] == fv_vertex[size_t(b)];
  return c;
}

TEST(DlflSamples, MengerHasTwoGonsAndSierpinskiSelfLoops) {
  const std::string menger = read_file(asset("topmod/dlfl/cube-menger.dlfl"));
  const std::string sierpinski = read_file(asset("topmod/dlfl/tetrahedron-sierpinski.dlfl"));
  const TextCounts mt = count_in_text(menger), st = count_in_text(sierpinski);
  EXPECT_EQ(mt.two_gons, 12u);  // as the README says
  EXPECT_GT(st.self_loops, 0u);
  const Mesh m = dlfl(menger).mesh, s = dlfl(sierpinski).mesh;
  EXPECT_EQ(compute_stats(m).face_degrees.at(2), mt.two_gons);
  size_t loops = 0;
  for (EdgeId e : s.edges()) {
    if (!s.is_self_loop(e)) continue;
    ++loops;
    // Zero length: the loop does not leave its vertex.
    EXPECT_EQ(distance(s.position(s.edge_vertex(e, 0)), s.position(s.edge_vertex(e, 1))), 0.0);
  }
  EXPECT_EQ(loops, st.self_loops);
  // Saved as OBJ, both are reported as what OBJ cannot hold.
  std::vector<std::string> warnings;
  write_obj_text(m, {}, &warnings);
  write_obj_text(s, {}, &warnings);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_MESSAGE_HAS(warnings[0], "12 2-gons", ".dlfl");
  EXPECT_MESSAGE_HAS(warnings[1], "self-loop", ".dlfl");
}

// The file as tokens, numbers compared by value ("-0.000000" and "0" are one number).
struct Token {
  std::string text;
  bool number = false;
  double value = 0;
  bool operator==(const Token& o) const { return number == o.number && (number ? value == o.value : text == o.text); }
};
std::vector<std::vector<Token>> tokenize(const std::string& text, bool edges_as_set) {
  std::vector<std::vector<Token>> lines;
  std::set<std::pair<int, int>> edges;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == '[' || c == ']') c = ' ';
    std::istringstream l(line);
    std::vector<Token> toks;
    std::string t;
    while (l >> t) {
      Token k{t};
      auto r = std::from_chars(t.data(), t.data() + t.size(), k.value);
      k.number = r.ec == std::errc() && r.ptr == t.data() + t.size();
      toks.push_back(k);
    }
    if (toks.empty()) continue;
    if (edges_as_set && toks[0].text == "e") {
      const int a = int(toks[1].value), b = int(toks[2].value);
      edges.insert({std::min(a, b), std::max(a, b)});
      continue;
    }
    lines.push_back(toks);
  }
  for (auto [a, b] : edges) lines.push_back({Token{"e"}, Token{"", true, double(a)}, Token{"", true, double(b)}});
  return lines;
}

TEST(DlflSamples, WriteBackIdenticallyUpToNumberFormatting) {
  for (const Sample& s : kSamples) {
    SCOPED_TRACE(s.file);
    const std::string original = read_file(asset(std::string("topmod/dlfl/") + s.file));
    ReadResult r = dlfl(original);
    const std::string ours = write_dlfl_text(r.mesh, r.mtllib);
    // Every line the same, numbers equal by value. The identity files list the edges
    // in our order; after operations the original lists them in its own order, so
    // there the edges are compared as a set of corner pairs.
    const bool identity = std::string(s.file).find("identity") != std::string::npos;
    if (identity) {
      EXPECT_TRUE(tokenize(ours, false) == tokenize(original, false)) << ours;
    }
    EXPECT_TRUE(tokenize(ours, true) == tokenize(original, true));
    // And what we write reads back to the same mesh, and the same text.
    ReadResult back = dlfl(ours);
    EXPECT_TRUE(back.mesh == r.mesh);
    EXPECT_EQ(write_dlfl_text(back.mesh, back.mtllib), ours);
  }
}

// The original's reader, reduced to what decides whether it can open a file: it
// reads "DLFL", then sections ended by lines starting with '#', each line keyed by
// its first two characters, and stops at the fifth '#'.
struct OriginalView {
  size_t v = 0, fv = 0, e = 0, f = 0, usemtl = 0, other = 0, sections = 0;
  bool brackets_on_every_fv = true;
};
OriginalView as_the_original_reads(const std::string& text) {
  OriginalView o;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.substr(0, 4), "DLFL");
  while (o.sections < 5 && std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') {
      ++o.sections;
      continue;
    }
    const std::string key = line.substr(0, 2);
    if (o.sections == 0 && key == "mt") continue;
    if (o.sections == 1 && key == "v ")
      ++o.v;
    else if (o.sections == 2 && key == "fv") {
      ++o.fv;
      // "fv V [nx ny nz] [u v]": the original reads all of it.
      o.brackets_on_every_fv &=
          std::count(line.begin(), line.end(), '[') == 2 && std::count(line.begin(), line.end(), ']') == 2;
    } else if (o.sections == 3 && key == "e ")
      ++o.e;
    else if (o.sections == 4 && key == "f ")
      ++o.f;
    else if (o.sections == 4 && key == "us")
      ++o.usemtl;
    else
      ++o.other;
  }
  return o;
}

TEST(DlflWrite, TheOriginalCanOpenOurFiles) {
  // A mesh with everything we add after the last '#'.
  Mesh m = read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj").mesh;  // one boundary face
  m.enable_texcoords();
  m.add_material("z");
  const std::string text = write_dlfl_text(m, "t.mtl");
  EXPECT_TRUE(contains(text, "\nboundary 1\n")) << text;
  EXPECT_TRUE(contains(text, "\nattributes texcoords\n")) << text;
  EXPECT_TRUE(contains(text, "\nmaterial z\n")) << text;
  const OriginalView o = as_the_original_reads(text);
  EXPECT_EQ(o.sections, 5u);
  EXPECT_EQ(o.v, 3u);
  EXPECT_EQ(o.fv, 6u);
  EXPECT_EQ(o.e, 3u);
  EXPECT_EQ(o.f, 2u);
  EXPECT_EQ(o.usemtl, 1u);
  EXPECT_EQ(o.other, 0u);
  EXPECT_TRUE(o.brackets_on_every_fv);
}

// ---- exact round trips of what OBJ cannot hold -------------------------------------------

TEST(DlflRoundTrip, CubeAndPointSpheres) {
  Mesh m = cube();
  expect_exact_round_trip(m);
  m.create_vertex({2, 3, 4});
  m.create_vertex({-1, 0.5, 1e-300});
  ASSERT_VALID(m);
  expect_exact_round_trip(m);
  EXPECT_EQ(counts(dlfl(write_dlfl_text(m)).mesh), (Counts{10, 12, 8, 3, 0}));
}

TEST(DlflRoundTrip, TwoGonsMultiEdgesAndSelfLoops) {
  // A 2-gon (and so a multi-edge): split a face along one of its own edges.
  Mesh m = cube();
  const CornerId c = m.first_corner(FaceId(0));
  m.insert_edge(c, m.next(c));
  // A self-loop: join two corners of one vertex in different faces (genus + 1).
  std::vector<CornerId> at5;
  for (CornerId k : m.vertex_corners(VertexId(5))) at5.push_back(k);
  m.insert_edge(at5[0], at5[1]);
  ASSERT_VALID(m);
  const std::string text = write_dlfl_text(m);
  ReadResult back = dlfl(text);
  EXPECT_VALID(back.mesh);
  EXPECT_EQ(counts(back.mesh), counts(m));
  EXPECT_EQ(compute_stats(back.mesh).face_degrees, compute_stats(m).face_degrees);
  EXPECT_EQ(compute_stats(back.mesh).valences, compute_stats(m).valences);
  EXPECT_EQ(write_dlfl_text(back.mesh), text);
  // Edited, the mesh has corners out of face order: the face cycles survive with
  // their vertices, though the corner numbers change.
  auto vertex_cycles = [](const Mesh& x) {
    std::vector<std::vector<uint32_t>> out;
    for (FaceId f : x.faces()) {
      std::vector<uint32_t> cyc;
      for (CornerId k : x.face_corners(f)) cyc.push_back(x.vertex(k).idx);
      out.push_back(cyc);
    }
    return out;
  };
  EXPECT_EQ(vertex_cycles(back.mesh), vertex_cycles(m));
  size_t loops = 0;
  for (EdgeId e : back.mesh.edges()) loops += back.mesh.is_self_loop(e);
  EXPECT_EQ(loops, 1u);
  // Once read, the mesh is compact and round-trips exactly.
  expect_exact_round_trip(back.mesh);
}

TEST(DlflRoundTrip, FaceUsingBothSidesOfAnEdge) {
  ReadResult tree = read_obj_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3 2\n", "t.obj");
  ASSERT_EQ(counts(tree.mesh), (Counts{3, 2, 1, 1, 0}));
  expect_exact_round_trip(tree.mesh);
  EXPECT_EQ(write_dlfl_text(tree.mesh),
            "DLFL\n#\nv 0 0 0\nv 1 0 0\nv 2 0 0\n#\n"
            "fv 0 [0 0 0] [0 0]\nfv 1 [0 0 0] [0 0]\nfv 2 [0 0 0] [0 0]\nfv 1 [0 0 0] [0 0]\n#\n"
            "e 0 3\ne 1 2\n#\nusemtl default\nf 0 1 2 3\n#\n");
}

TEST(DlflRoundTrip, BoundaryMarksAndPerCornerData) {
  // An open cube (closed by one boundary face) with texture coordinates and normals.
  std::string text = kCubeObj;
  text = text.substr(0, text.find("f 5 6 7 8\n")) + text.substr(text.find("f 1 2 6 5\n"));
  Mesh m = read_obj_text(text, "t.obj").mesh;
  ASSERT_TRUE(m.is_boundary(FaceId(5)));
  m.enable_texcoords();
  m.enable_normals();
  uint32_t i = 0;
  for (CornerId c : m.corners()) {
    m.set_texcoord(c, {i * 0.1, 1.0 / (i + 3)});
    m.set_normal(c, {std::sin(i), std::cos(i), -0.0});
    ++i;
  }
  expect_exact_round_trip(m);
  ReadResult back = dlfl(write_dlfl_text(m));
  EXPECT_EQ(back.boundary_faces, 1u);
  EXPECT_TRUE(back.mesh.is_boundary(FaceId(5)));
  // Only normals, all of them zero: the 'attributes' line keeps them.
  Mesh z = cube();
  z.enable_normals();
  expect_exact_round_trip(z);
  EXPECT_TRUE(contains(write_dlfl_text(z), "\nattributes normals\n"));
  // Written by the original, texture coordinates of zero are no data.
  EXPECT_FALSE(dlfl(write_dlfl_text(cube())).mesh.has_texcoords());
}

TEST(DlflRoundTrip, MaterialsKeepTheirTable) {
  Mesh m = cube();
  const uint32_t blue = m.add_material("blue");
  m.add_material("unused");
  const uint32_t red = m.add_material("red");
  m.set_material(FaceId(0), red);
  m.set_material(FaceId(3), blue);
  m.set_material(FaceId(4), red);
  expect_exact_round_trip(m);
  EXPECT_EQ(dlfl(write_dlfl_text(m)).mesh.material_names(), m.material_names());
  // When the table is the order of first use, no 'material' lines are needed.
  Mesh n = cube();
  n.set_material(FaceId(2), n.add_material("a"));
  n.set_material(FaceId(4), n.add_material("b"));
  EXPECT_FALSE(contains(write_dlfl_text(n), "\nmaterial "));
  expect_exact_round_trip(n);
}

// ---- refusals --------------------------------------------------------------------------

// A small valid file (a 2-gon sphere: two faces over one pair of edges) to break.
const std::string kPillow =
    "DLFL\n#\nv 0 0 0\nv 1 0 0\n#\nfv 0\nfv 1\nfv 1\nfv 0\n#\ne 0 2\ne 1 3\n#\nf 0 1\nf 2 3\n#\n";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(DlflRefuse, BrokenFilesNameTheLine) {
  ReadResult ok = dlfl(kPillow);
  EXPECT_VALID(ok.mesh);
  EXPECT_EQ(counts(ok.mesh), (Counts{2, 2, 2, 1, 0}));
  EXPECT_MESSAGE_HAS(dlfl_error("OBJ\n"), "t.dlfl:1:", "'DLFL'");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "v 1 0 0", "v 1 nan 0")), "t.dlfl:4:", "finite");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "v 1 0 0", "v 1 0")), "t.dlfl:4:", "3 numbers");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "fv 1\nfv 1", "fv 1\nfv 2")), "t.dlfl:8:", "vertex 2", "out of range");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "e 0 2", "e 0 4")), "t.dlfl:11:", "corner 4", "out of range");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "e 0 2", "e 0 0")), "t.dlfl:11:", "two different corners");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "e 0 2\ne 1 3", "e 0 2\ne 0 3")), "t.dlfl:12:", "corner 0", "line 11");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "e 0 2\ne 1 3", "e 0 3\ne 1 2")), "t.dlfl:11:", "opposite ways");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "f 2 3", "f 2 1")), "t.dlfl:15:", "corner 1", "line 14");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "f 2 3", "f 2")), "t.dlfl:9:", "corner 3", "in no face");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "e 1 3\n", "")), "t.dlfl:", "starts no edge");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "v 1 0 0\n", "v 1 0 0\nv 5 5 5\n")), "t.dlfl:5:", "vertex 2",
                     "used by no corner");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "f 0 1\n", "f\n")), "t.dlfl:14:", "empty face");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "fv 0\nfv 1", "fv 0 [1 2]\nfv 1")), "t.dlfl:6:", "corner normal",
                     "found 2");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "fv 0\nfv 1", "fv 0 [1 2 3\nfv 1")), "t.dlfl:6:", "']'");
  EXPECT_MESSAGE_HAS(dlfl_error(with(kPillow, "e 0 2", "x 0 2")), "t.dlfl:11:", "edge section");
  EXPECT_MESSAGE_HAS(dlfl_error("DLFL\n#\nv 0 0 0\n"), "t.dlfl:", "ends in the vertex section");
  EXPECT_MESSAGE_HAS(dlfl_error(kPillow + "boundary 7\n"), "t.dlfl:17:", "boundary face 7");
  EXPECT_MESSAGE_HAS(dlfl_error(kPillow + "attributes colours\n"), "t.dlfl:17:", "'colours'");
  EXPECT_MESSAGE_HAS(dlfl_error(std::string("DLFL\n#\nv 0 0 0\x00", 15)), "binary");
  // Unknown statements after the last '#' are ours to ignore, with a warning.
  ReadResult extra = dlfl(kPillow + "future-thing 1 2 3\n");
  ASSERT_EQ(extra.warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(extra.warnings[0], "ignored 1 unknown");
  // A missing final '#' is fine (the original stops at the end of the file too).
  EXPECT_EQ(counts(dlfl(kPillow.substr(0, kPillow.size() - 2)).mesh), (Counts{2, 2, 2, 1, 0}));
}

TEST(DlflRefuse, NonManifoldVertexNamesAFaceLine) {
  // Two pillows sharing vertex 0: its corners form two cycles.
  const std::string text =
      "DLFL\n#\nv 0 0 0\nv 1 0 0\nv 2 0 0\n#\n"
      "fv 0\nfv 1\nfv 1\nfv 0\nfv 0\nfv 2\nfv 2\nfv 0\n#\n"
      "e 0 2\ne 1 3\ne 4 6\ne 5 7\n#\nf 0 1\nf 2 3\nf 4 5\nf 6 7\n#\n";
  EXPECT_MESSAGE_HAS(dlfl_error(text), "t.dlfl:2", "non-manifold vertex 0");
}

}  // namespace
}  // namespace topmod::testing
