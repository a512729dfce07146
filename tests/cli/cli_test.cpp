// topmod-cli, run as a program: stdout JSON field by field, exit codes, error lines,
// every core operator through --op, every primitive, file round trips, --list-ops, and
// each statement of docs/cli.md about how element numbers move.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/operator_table.h"
#include "cli/json_value.h"
#include "image/image.h"    // reading --render's PNG back
#include "render/labels.h"  // the default label colours (header only)

namespace topmod::testing {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
  Json json() const { return Json::parse(out); }
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The original's sample cube (the project keeps it under assets/).
std::string cube_obj() {
  for (const char* p : {"/cube.obj", "/topmod/cube.obj"})
    if (fs::exists(std::string(TOPMOD_ASSETS_DIR) + p)) return std::string(TOPMOD_ASSETS_DIR) + p;
  return std::string(TOPMOD_ASSETS_DIR) + "/cube.obj";
}

// A mesh as a .dlfl file holds it: positions, and each face as its vertices walked from
// its first corner, in file order (the order of ranks).
struct DlflMesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::vector<long>> faces;
  size_t edges = 0;
};

DlflMesh parse_dlfl(const std::string& text) {
  DlflMesh m;
  std::vector<long> corner_vertex;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      m.positions.push_back(p);
    } else if (tag == "fv") {
      long v;
      ls >> v;
      corner_vertex.push_back(v);
    } else if (tag == "e") {
      ++m.edges;
    } else if (tag == "f") {
      std::vector<long> f;
      for (long c; ls >> c;) f.push_back(corner_vertex.at(size_t(c)));
      m.faces.push_back(f);
    }
  }
  return m;
}

using Faces = std::vector<std::vector<long>>;
const Faces kCubeFaces{{0, 1, 2, 3}, {4, 5, 1, 0}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}, {7, 6, 5, 4}};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/topmod-cli-test-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  // Runs topmod-cli with `args` (shell words; quote what the shell would split).
  Result run(const std::string& args) const {
    const std::string out = path(".stdout"), err = path(".stderr");
    const std::string cmd = "'" TOPMOD_BINARY_DIR "/topmod-cli' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
    Result r;
    const int status = std::system(cmd.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  // Runs and returns the --stats object, expecting success.
  Json stats(const std::string& args) const {
    Result r = run(args + " --stats");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return r.json();
  }

  // Runs the operators on the cube, writes .dlfl and parses it.
  DlflMesh dlfl_after(const std::string& args) const {
    const std::string file = path("after.dlfl");
    fs::remove(file);
    Result r = run(args + " -o '" + file + "'");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return parse_dlfl(read_text(file));
  }

  std::string cube() const {
    std::string quoted = cube_obj();  // (appended, not "'" + ...: GCC 12 warns wrongly about that)
    quoted.insert(quoted.begin(), '\'');
    return quoted += '\'';
  }

  std::string dir_;
};

void expect_counts(const Json& j, long V, long E, long F, long genus) {
  EXPECT_EQ(j["vertices"].integer(), V);
  EXPECT_EQ(j["edges"].integer(), E);
  EXPECT_EQ(j["faces"].integer(), F);
  EXPECT_EQ(j["genus"].integer(), genus);
  EXPECT_TRUE(j["valid"].b);
}

// One error line on stderr, with the prefix, containing every given fragment.
void expect_error(const Result& r, int code, std::initializer_list<const char*> fragments) {
  EXPECT_EQ(r.code, code) << r.err;
  auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("topmod-cli: error: ", 0), 0u) << lines[0];
  for (const char* f : fragments)
    EXPECT_NE(lines[0].find(f), std::string::npos) << "'" << f << "' not in: " << lines[0];
}

// ---- statistics -------------------------------------------------------------------------

TEST_F(Cli, CubeStatsAreExact) {
  Result r = run(cube() + " --stats");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  Json j = r.json();
  EXPECT_EQ(j.keys, (std::vector<std::string>{"vertices", "edges", "faces", "corners", "components", "genus",
                                              "component_genus", "euler", "point_spheres", "boundary_faces",
                                              "face_degrees", "valences", "valid"}));
  expect_counts(j, 8, 12, 6, 0);
  EXPECT_EQ(j["corners"].integer(), 24);
  EXPECT_EQ(j["components"].integer(), 1);
  EXPECT_EQ(j["component_genus"].int_list(), (std::vector<long>{0}));
  EXPECT_EQ(j["euler"].integer(), 2);
  EXPECT_EQ(j["point_spheres"].integer(), 0);
  EXPECT_EQ(j["boundary_faces"].integer(), 0);
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
  EXPECT_EQ(j["valences"].int_map(), (std::map<std::string, long>{{"3", 8}}));
  EXPECT_EQ(j["valid"].kind, Json::Kind::Bool);
}

TEST_F(Cli, TimeAddsTimings) {
  Json j = stats(cube() + " --op create-vertex --op delete-vertex:v=8 -o '" + path("t.obj") + "' --time");
  expect_counts(j, 8, 12, 6, 0);
  ASSERT_TRUE(j.has("timings_ms"));
  const Json& t = j["timings_ms"];
  EXPECT_GE(t["read"].number, 0.0);
  EXPECT_GE(t["write"].number, 0.0);
  ASSERT_EQ(t["ops"].items.size(), 2u);
  for (const Json& op : t["ops"].items) EXPECT_GE(op.number, 0.0);
  // Without --stats, --time prints the timings alone.
  Result r = run(cube() + " --time");
  ASSERT_EQ(r.code, 0);
  Json only = r.json();
  EXPECT_FALSE(only.has("vertices"));
  EXPECT_EQ(only["timings_ms"]["ops"].items.size(), 0u);
  EXPECT_EQ(only["timings_ms"]["write"].number, 0.0);
}

TEST_F(Cli, ReadWarningsAndOperatorMessages) {
  // An open quad: the reader closes the hole with a boundary face and says so.
  std::ofstream(path("quad.obj")) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  Result r = run("'" + path("quad.obj") + "' --stats");
  ASSERT_EQ(r.code, 0);
  auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("topmod-cli: warning: ", 0), 0u) << lines[0];
  EXPECT_EQ(r.json()["boundary_faces"].integer(), 1);
  // An operator's own message: insert-edge between a corner and itself does nothing.
  Result same = run(cube() + " --op insert-edge:f1=0,c1=1,f2=0,c2=1 --stats");
  ASSERT_EQ(same.code, 0);
  EXPECT_EQ(same.err, "topmod-cli: insert-edge: the two corners are the same: nothing to do\n");
  expect_counts(same.json(), 8, 12, 6, 0);
}

// PLY in and out; STL and PLY Z-up unless --up y.
TEST_F(Cli, PlyAndTheUpAxis) {
  ASSERT_EQ(run(cube() + " --ascii -o '" + path("z.ply") + "'").code, 0);
  ASSERT_EQ(run(cube() + " --ascii --up y -o '" + path("y.ply") + "'").code, 0);
  // The cube's first vertex, (1, 1, 1), and its second, (1, 1, -1): Z-up (x, -z, y),
  // the normals (a vertex's smooth normal, along the diagonal here) turned with them.
  const std::string z = read_text(path("z.ply")), y = read_text(path("y.ply"));
  const std::string d = "0.5773502588272095";  // 1/sqrt(3) as a float
  EXPECT_NE(z.find("end_header\n1 -1 1 " + d + " -" + d + " " + d + "\n1 1 1 "), std::string::npos) << z;
  EXPECT_NE(y.find("end_header\n1 1 1 " + d + " " + d + " " + d + "\n1 1 -1 "), std::string::npos) << y;
  // --normals none leaves them out.
  ASSERT_EQ(run(cube() + " --ascii --normals none -o '" + path("n.ply") + "'").code, 0);
  const std::string n = read_text(path("n.ply"));
  EXPECT_EQ(n.find("property float nx"), std::string::npos) << n;
  EXPECT_NE(n.find("end_header\n1 -1 1\n1 1 1\n"), std::string::npos) << n;
  // Read back with the same axis: the same cube.
  for (const char* f : {"z.ply", "y.ply"}) {
    Result r =
        run("'" + path(f) + "'" + (std::string(f) == "y.ply" ? " --up y" : "") + " -o '" + path("back.obj") + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(read_text(path("back.obj")).find("v 1 1 1\nv 1 1 -1\nv -1 1 -1\n"), std::string::npos) << f;
  }
  Result bad = run(cube() + " --up x -o '" + path("x.stl") + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "topmod-cli: error: --up x is invalid: expected y or z\n");
  Result help = run("--help");
  for (const char* word : {".obj", ".off", ".dlfl", ".gltf", ".glb", ".stl", ".ply", "--up y|z"})
    EXPECT_NE(help.out.find(word), std::string::npos) << word;
}

TEST_F(Cli, NoInputStartsFromAnEmptyMesh) {
  Json j = stats("--op create-vertex:x=1 --op create-vertex:x=2");
  expect_counts(j, 2, 0, 2, 0);
  EXPECT_EQ(j["point_spheres"].integer(), 2);
  EXPECT_EQ(j["components"].integer(), 2);
}

// ---- primitives ---------------------------------------------------------------------------

TEST_F(Cli, EveryPrimitive) {
  struct P {
    const char* arg;
    long V, E, F, genus;
    std::map<std::string, long> degrees, valences;
  };
  const std::vector<P> all{
      {"point-sphere", 1, 0, 1, 0, {}, {}},
      {"tetrahedron", 4, 6, 4, 0, {{"3", 4}}, {{"3", 4}}},
      {"cube", 8, 12, 6, 0, {{"4", 6}}, {{"3", 8}}},
      {"octahedron", 6, 12, 8, 0, {{"3", 8}}, {{"4", 6}}},
      {"dodecahedron", 20, 30, 12, 0, {{"5", 12}}, {{"3", 20}}},
      {"icosahedron", 12, 30, 20, 0, {{"3", 20}}, {{"5", 12}}},
      {"soccer-ball", 60, 90, 32, 0, {{"5", 12}, {"6", 20}}, {{"3", 60}}},
      {"spherical-cube", 98, 192, 96, 0, {{"4", 96}}, {{"3", 8}, {"4", 90}}},
      {"spherical-cube:n=2", 26, 48, 24, 0, {{"4", 24}}, {{"3", 8}, {"4", 18}}},
      {"geodesic-dome", 272, 810, 540, 0, {{"3", 540}}, {{"5", 12}, {"6", 260}}},
      {"geodesic-dome:h=2,k=0", 42, 120, 80, 0, {{"3", 80}}, {{"5", 12}, {"6", 30}}},
      {"geodesic-dome:h=2,k=1", 72, 210, 140, 0, {{"3", 140}}, {{"5", 12}, {"6", 60}}},
      {"buckminsterfullerene", 540, 810, 272, 0, {{"5", 12}, {"6", 260}}, {{"3", 540}}},
      {"torus", 64, 128, 64, 1, {{"4", 64}}, {{"4", 64}}},
      {"torus:segments=5,cross-section-vertices=3,triangulate=true", 15, 45, 30, 1, {{"3", 30}}, {{"6", 15}}},
  };
  for (const auto& p : all) {
    SCOPED_TRACE(p.arg);
    Json j = stats(std::string("--primitive ") + p.arg);
    expect_counts(j, p.V, p.E, p.F, p.genus);
    EXPECT_EQ(j["components"].integer(), 1);
    EXPECT_EQ(j["face_degrees"].int_map(), p.degrees);
    EXPECT_EQ(j["valences"].int_map(), p.valences);
  }
  Json ps = stats("--primitive point-sphere:x=1");
  EXPECT_EQ(ps["point_spheres"].integer(), 1);
}

TEST_F(Cli, PrimitiveAsAnOperatorReplacesTheMesh) {
  Json j = stats(cube() + " --op tetrahedron");
  expect_counts(j, 4, 6, 4, 0);
}

// ---- the core operators, and how numbers move --------------------------------------------

TEST_F(Cli, CreateVertexTakesTheNextNumbers) {
  Json j = stats(cube() + " --op create-vertex:x=1,y=2,z=3");
  expect_counts(j, 9, 12, 7, 0);
  EXPECT_EQ(j["point_spheres"].integer(), 1);
  EXPECT_EQ(j["components"].integer(), 2);
  EXPECT_EQ(j["component_genus"].int_list(), (std::vector<long>{0, 0}));
  // Point-spheres are in neither histogram.
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
  EXPECT_EQ(j["valences"].int_map(), (std::map<std::string, long>{{"3", 8}}));
  // The point-sphere is vertex 8 and face 6: the end, as the cube has no free slots.
  DlflMesh m = dlfl_after(cube() + " --op create-vertex:x=1,y=2,z=3");
  ASSERT_EQ(m.positions.size(), 9u);
  EXPECT_EQ(m.positions[8], (std::array<double, 3>{1, 2, 3}));
  ASSERT_EQ(m.faces.size(), 7u);
  EXPECT_EQ(m.faces[6], (std::vector<long>{8}));
}

TEST_F(Cli, DeleteVertexRefusesAVertexWithEdges) {
  const std::string out = path("never.obj");
  Result r = run(cube() + " --op delete-vertex:v=3 -o '" + out + "' --stats");
  expect_error(r, 1, {"delete-vertex", "v=3", "3 edge(s)"});
  // Nothing is written, and the statistics describe the mesh as it was.
  EXPECT_FALSE(fs::exists(out));
  Json j = r.json();
  expect_counts(j, 8, 12, 6, 0);
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
  EXPECT_EQ(j["refused_op"]["index"].integer(), 0);
  EXPECT_EQ(j["refused_op"]["name"].text, "delete-vertex");
  // An operator after a good one: the good one's result is what is reported.
  Result r2 = run(cube() + " --op create-vertex --op delete-vertex:v=0 --stats");
  EXPECT_EQ(r2.code, 1);
  Json j2 = r2.json();
  expect_counts(j2, 9, 12, 7, 0);
  EXPECT_EQ(j2["refused_op"]["index"].integer(), 1);
}

TEST_F(Cli, DeleteVertexShiftsLaterVerticesAndFacesDown) {
  Json j = stats(cube() + " --op create-vertex --op delete-vertex:v=8");
  expect_counts(j, 8, 12, 6, 0);
  EXPECT_EQ(j["point_spheres"].integer(), 0);
  // Two point-spheres, the first deleted: the second becomes vertex 8 and face 6.
  DlflMesh m = dlfl_after(cube() + " --op create-vertex:x=5 --op create-vertex:x=7 --op delete-vertex:v=8");
  ASSERT_EQ(m.positions.size(), 9u);
  EXPECT_EQ(m.positions[8], (std::array<double, 3>{7, 0, 0}));
  ASSERT_EQ(m.faces.size(), 7u);
  EXPECT_EQ(m.faces[6], (std::vector<long>{8}));
  // A new vertex reuses the slot just freed, so it is numbered where the deleted one was.
  DlflMesh m2 = dlfl_after(cube() + " --op create-vertex:x=5 --op create-vertex:x=7 --op delete-vertex:v=8" +
                           " --op create-vertex:x=9");
  ASSERT_EQ(m2.positions.size(), 10u);
  EXPECT_EQ(m2.positions[8], (std::array<double, 3>{9, 0, 0}));
  EXPECT_EQ(m2.positions[9], (std::array<double, 3>{7, 0, 0}));
}

TEST_F(Cli, InsertEdgeSplit) {
  const std::string split = " --op insert-edge:f1=0,c1=0,f2=0,c2=2";
  Json j = stats(cube() + split);
  expect_counts(j, 8, 13, 7, 0);
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"3", 2}, {"4", 5}}));
  EXPECT_EQ(j["valences"].int_map(), (std::map<std::string, long>{{"3", 6}, {"4", 2}}));
  // Face 0 (0 1 2 3) walked from c1 is (c1 x c2 y) = (0 1 2 3): it keeps (c2 y c1*) and,
  // as its first corner went to the new face, now starts at c2; the new face
  // (c1 x c2*) = (0 1 2) is numbered 6, the end.
  DlflMesh m = dlfl_after(cube() + split);
  Faces expected = kCubeFaces;
  expected[0] = {2, 3, 0};
  expected.push_back({0, 1, 2});
  EXPECT_EQ(m.faces, expected);
  // The new edge is number 12, the end: deleting it gives the cube back (face 0 still
  // starting at corner 2), deleting edge 11 does not.
  Json back = stats(cube() + split + " --op delete-edge:e=12");
  expect_counts(back, 8, 12, 6, 0);
  EXPECT_EQ(back["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
  DlflMesh mb = dlfl_after(cube() + split + " --op delete-edge:e=12");
  expected = kCubeFaces;
  expected[0] = {2, 3, 0, 1};
  EXPECT_EQ(mb.faces, expected);
  Json other = stats(cube() + split + " --op delete-edge:e=11");
  EXPECT_NE(other["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
}

TEST_F(Cli, InsertEdgeMergeFreesTheSecondFace) {
  const std::string merge = " --op insert-edge:f1=0,c1=0,f2=1,c2=0";
  Json j = stats(cube() + merge);
  expect_counts(j, 8, 13, 5, 1);
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 4}, {"10", 1}}));
  // f1 = (c1* c2 .. c2* c1 ..) walked from face 0's first corner (c1 itself):
  // (0 1 2 3 0* 4 5 1 0 4*). Face 1 is freed: faces 2..5 move down to 1..4.
  DlflMesh m = dlfl_after(cube() + merge);
  Faces expected{{0, 1, 2, 3, 0, 4, 5, 1, 0, 4}, kCubeFaces[2], kCubeFaces[3], kCubeFaces[4], kCubeFaces[5]};
  EXPECT_EQ(m.faces, expected);
  // A split now takes the freed face slot: the new face is number 1, not the end, and
  // the split face (old face 2, now 1) moves up to 2 again.
  DlflMesh m2 = dlfl_after(cube() + merge + " --op insert-edge:f1=1,c1=0,f2=1,c2=2");
  Faces expected2{{0, 1, 2, 3, 0, 4, 5, 1, 0, 4}, {5, 6, 2}, {2, 1, 5}, kCubeFaces[3], kCubeFaces[4], kCubeFaces[5]};
  EXPECT_EQ(m2.faces, expected2);
}

TEST_F(Cli, InsertEdgeToAPointSphereAndDeleteEdgeCleanup) {
  // Vertex 8 / face 6 is the point-sphere; joining it to corner 0 of face 0 adds a
  // dangling edge, number 12. Face 0 becomes (0* 8 0 1 2 3).
  const std::string dangle = " --op create-vertex:x=3 --op insert-edge:f1=0,c1=0,f2=6,c2=0";
  Json j = stats(cube() + dangle);
  expect_counts(j, 9, 13, 6, 0);
  EXPECT_EQ(j["point_spheres"].integer(), 0);
  EXPECT_EQ(j["components"].integer(), 1);
  DlflMesh m = dlfl_after(cube() + dangle);
  EXPECT_EQ(m.faces[0], (std::vector<long>{0, 1, 2, 3, 0, 8}));
  // delete-edge splits face 0 and leaves the point-sphere, which cleanup removes.
  Json clean = stats(cube() + dangle + " --op delete-edge:e=12");
  expect_counts(clean, 8, 12, 6, 0);
  EXPECT_EQ(clean["point_spheres"].integer(), 0);
  Json kept = stats(cube() + dangle + " --op delete-edge:e=12,cleanup=false");
  expect_counts(kept, 9, 12, 7, 0);
  EXPECT_EQ(kept["point_spheres"].integer(), 1);
}

// Edges of a file are numbered by first appearance: edges 0..3 are the sides of face 0
// from its corner 0, so deleting edge k merges into face 0 the face across its k-th side
// (faces 1, 2, 3, 4 of cube.obj), and the later faces move down by one.
TEST_F(Cli, EdgesOfAFileFollowTheFirstFace) {
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    DlflMesh m = dlfl_after(cube() + " --op delete-edge:e=" + std::to_string(k));
    Faces rest;
    for (int f = 1; f < 6; ++f)
      if (f != k + 1) rest.push_back(kCubeFaces[size_t(f)]);
    ASSERT_EQ(m.faces.size(), 5u);
    EXPECT_EQ(m.faces[0].size(), 6u);
    EXPECT_EQ(Faces(m.faces.begin() + 1, m.faces.end()), rest);
  }
}

TEST_F(Cli, DeleteEdgeMergeAndItsInverse) {
  // Edge 0 is the side 0 -> 1 of face 0; face 1 is on its other side. Deleting it
  // merges face 1 into face 0, which starts after the freed corner: (1 2 3 0 4 5).
  Json j = stats(cube() + " --op delete-edge:e=0");
  expect_counts(j, 8, 11, 5, 0);
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 4}, {"6", 1}}));
  DlflMesh m = dlfl_after(cube() + " --op delete-edge:e=0");
  Faces expected{{1, 2, 3, 0, 4, 5}, kCubeFaces[2], kCubeFaces[3], kCubeFaces[4], kCubeFaces[5]};
  EXPECT_EQ(m.faces, expected);
  // Putting it back (corner 3 = vertex 0, corner 0 = vertex 1 of face 0) reuses the freed
  // slots: the edge is number 0 again and the new face number 1, with face 1's cycle.
  const std::string again = " --op delete-edge:e=0 --op insert-edge:f1=0,c1=3,f2=0,c2=0";
  DlflMesh m2 = dlfl_after(cube() + again);
  Faces expected2{{1, 2, 3, 0}, {0, 4, 5, 1}, kCubeFaces[2], kCubeFaces[3], kCubeFaces[4], kCubeFaces[5]};
  EXPECT_EQ(m2.faces, expected2);
  Json j2 = stats(cube() + again + " --op delete-edge:e=0");
  EXPECT_EQ(j2["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 4}, {"6", 1}}));
  DlflMesh m3 = dlfl_after(cube() + again + " --op delete-edge:e=0");
  EXPECT_EQ(m3.faces, expected);
}

TEST_F(Cli, HandleAndBackIsExact) {
  // A handle between faces 0 and 5 (genus 1), then its edge (number 12) deleted: the
  // face splits back and the new face takes face 5's freed slot; the file is the cube's.
  const std::string handle = " --op insert-edge:f1=0,c1=0,f2=5,c2=0";
  Json j = stats(cube() + handle);
  expect_counts(j, 8, 13, 5, 1);
  EXPECT_EQ(j["component_genus"].int_list(), (std::vector<long>{1}));
  EXPECT_EQ(j["euler"].integer(), 0);
  const std::string plain = path("plain.dlfl"), back = path("back.dlfl");
  ASSERT_EQ(run(cube() + " -o '" + plain + "'").code, 0);
  Result r = run(cube() + handle + " --op delete-edge:e=12 -o '" + back + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_text(back), read_text(plain));
  EXPECT_EQ(parse_dlfl(read_text(back)).faces, kCubeFaces);
}

TEST_F(Cli, SavingRenumbersEdgesOnly) {
  // After the split the chord is edge 12 (the end); saved and read back, edges are
  // numbered by first appearance walking the faces, and face 0 is (2 3 0), whose third
  // side is the chord: it becomes edge 2. Vertices and faces keep their numbers.
  const std::string saved = path("split.dlfl");
  ASSERT_EQ(run(cube() + " --op insert-edge:f1=0,c1=0,f2=0,c2=2 -o '" + saved + "'").code, 0);
  Json j = stats("'" + saved + "' --op delete-edge:e=2");
  EXPECT_EQ(j["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
  Json k = stats("'" + saved + "' --op delete-edge:e=12");
  EXPECT_NE(k["face_degrees"].int_map(), (std::map<std::string, long>{{"4", 6}}));
  // A file written after renumbering reads back to the same file.
  const std::string once = path("once.dlfl"), twice = path("twice.dlfl");
  ASSERT_EQ(
      run(cube() + " --op create-vertex:x=5 --op create-vertex:x=7 --op delete-vertex:v=8 -o '" + once + "'").code, 0);
  ASSERT_EQ(run("'" + once + "' -o '" + twice + "'").code, 0);
  EXPECT_EQ(read_text(once), read_text(twice));
  // And vertex 8 of the saved file is the remaining point-sphere.
  Json v = stats("'" + once + "' --op delete-vertex:v=8");
  expect_counts(v, 8, 12, 6, 0);
}

// ---- files -----------------------------------------------------------------------------------

TEST_F(Cli, RoundTripThroughEachFormat) {
  for (const char* ext : {".obj", ".off", ".dlfl"}) {
    SCOPED_TRACE(ext);
    const std::string file = path(std::string("ball") + ext);
    Result w = run("--primitive soccer-ball -o '" + file + "' --stats");
    ASSERT_EQ(w.code, 0) << w.err;
    EXPECT_EQ(w.err, "");
    Json a = w.json();
    Json b = stats("'" + file + "'");
    for (const char* key : {"vertices", "edges", "faces", "corners", "genus", "euler"})
      EXPECT_EQ(a[key].integer(), b[key].integer()) << key;
    EXPECT_EQ(a["face_degrees"].int_map(), b["face_degrees"].int_map());
    EXPECT_EQ(a["valences"].int_map(), b["valences"].int_map());
  }
}

TEST_F(Cli, PointSpheresSurviveDlflButNotObj) {
  const std::string dlfl = path("p.dlfl"), obj = path("p.obj");
  Result d = run(cube() + " --op create-vertex:x=4 -o '" + dlfl + "'");
  ASSERT_EQ(d.code, 0);
  EXPECT_EQ(d.err, "");
  Json j = stats("'" + dlfl + "'");
  expect_counts(j, 9, 12, 7, 0);
  EXPECT_EQ(j["point_spheres"].integer(), 1);
  // OBJ cannot hold a point-sphere: a warning, one line with the prefix.
  Result o = run(cube() + " --op create-vertex:x=4 -o '" + obj + "'");
  ASSERT_EQ(o.code, 0);
  auto lines = o.err_lines();
  ASSERT_EQ(lines.size(), 1u) << o.err;
  EXPECT_EQ(lines[0].rfind("topmod-cli: warning: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("point-sphere"), std::string::npos) << lines[0];
}

TEST_F(Cli, WeldMergesCloseVertices) {
  // The cube as a polygon soup: every face with its own four vertices.
  const std::vector<std::array<int, 3>> corners{{1, 1, 1},  {1, 1, -1},  {-1, 1, -1},  {-1, 1, 1},
                                                {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}};
  std::ofstream soup(path("soup.obj"));
  int n = 0;
  for (const auto& f : kCubeFaces) {
    for (long v : f)
      soup << "v " << corners[size_t(v)][0] << " " << corners[size_t(v)][1] << " " << corners[size_t(v)][2] << "\n";
    soup << "f " << n + 1 << " " << n + 2 << " " << n + 3 << " " << n + 4 << "\n";
    n += 4;
  }
  soup.close();
  Json welded = stats("'" + path("soup.obj") + "' --weld 1e-6");
  expect_counts(welded, 8, 12, 6, 0);
  EXPECT_EQ(welded["components"].integer(), 1);
  Result loose = run("'" + path("soup.obj") + "' --stats");
  ASSERT_EQ(loose.code, 0) << loose.err;
  EXPECT_EQ(loose.json()["vertices"].integer(), 24);
}

TEST_F(Cli, BadFilesExitTwo) {
  expect_error(run("'" + path("missing.obj") + "'"), 2, {"missing.obj"});
  std::ofstream(path("bad.obj")) << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  expect_error(run("'" + path("bad.obj") + "' --stats"), 2, {"bad.obj:3"});
  expect_error(run(cube() + " -o '" + path("x.xyz") + "'"), 2, {"x.xyz"});
  expect_error(run(cube() + " -o '" + path("no/such/dir/x.obj") + "'"), 2, {"x.obj"});
}

// ---- refusals and usage ------------------------------------------------------------------------

TEST_F(Cli, RefusedParametersExitOne) {
  expect_error(run(cube() + " --op delete-edge:e=12"), 1, {"delete-edge", "e=12", "there is no edge 12", "12 edges"});
  expect_error(run(cube() + " --op insert-edge:f1=0,c1=4,f2=0,c2=1"), 1,
               {"insert-edge", "face 0 has 4 corner", "0..3"});
  expect_error(run(cube() + " --op insert-edge:f1=6,c1=0,f2=0,c2=1"), 1, {"f1", "there is no face 6"});
  expect_error(run(cube() + " --op insert-edge:f1=0,c1=0"), 1, {"insert-edge", "f2", "c2"});
  expect_error(run(cube() + " --op create-vertex:x=abc"), 1, {"create-vertex", "x=abc", "expected a number"});
  expect_error(run(cube() + " --op delete-edge:e=0,cleanup=maybe"), 1, {"cleanup=maybe", "true or false"});
  expect_error(run(cube() + " --op delete-edge:e=0,q=1"), 1, {"unknown parameter 'q'", "cleanup"});
  expect_error(run("--primitive spherical-cube:n=0"), 1, {"spherical-cube", "n=0", "1..64"});
  expect_error(run("--primitive geodesic-dome:h=40"), 1, {"h=40", "0..32"});
  expect_error(run("--primitive torus:radius=11"), 1, {"radius=11", "[0.01, 10]"});
  expect_error(run("--primitive torus:partial-twists=8"), 1, {"partial-twists", "0..7"});
}

TEST_F(Cli, BadUsageExitsTwo) {
  expect_error(run(cube() + " --op frobnicate"), 2, {"unknown operator 'frobnicate'", "--list-ops"});
  expect_error(run("--primitive frobnicate"), 2, {"unknown primitive 'frobnicate'"});
  expect_error(run("--primitive delete-edge"), 2, {"not a primitive"});
  expect_error(run(cube() + " --op 'insert-edge:f1'"), 2, {"key=value"});
  expect_error(run(cube() + " --frobnicate"), 2, {"unknown option '--frobnicate'"});
  expect_error(run(cube() + " --op"), 2, {"--op needs a value"});
  expect_error(run(cube() + " " + cube()), 2, {"more than one input"});
  expect_error(run(cube() + " --primitive cube"), 2, {"not both"});
  expect_error(run("--primitive cube --weld 0.1"), 2, {"--weld"});
  expect_error(run(cube() + " --weld -1"), 2, {"--weld -1"});
  expect_error(run(cube() + " --json"), 2, {"--json", "--list-ops"});
  // A misspelt operator late in the list is reported before anything is written.
  const std::string out = path("o.obj");
  expect_error(run(cube() + " --op create-vertex --op frobnicate -o '" + out + "'"), 2, {"frobnicate"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, HelpAndFlagEqualsValue) {
  Result h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("usage: topmod-cli"), std::string::npos);
  Json j = stats("--primitive=geodesic-dome:h=1,k=1 --op=create-vertex");
  expect_counts(j, 33, 90, 61, 0);
}

// ---- --list-ops ---------------------------------------------------------------------------------

TEST_F(Cli, ListOpsNamesEveryOperator) {
  Result text = run("--list-ops");
  ASSERT_EQ(text.code, 0);
  const Registry& reg = operator_registry();
  ASSERT_GE(reg.all().size(), 15u);
  for (const auto& spec : reg.all()) EXPECT_NE(text.out.find("  " + spec.name), std::string::npos) << spec.name;
  EXPECT_NE(text.out.find("n= int, default 4, range 1..64"), std::string::npos);
  EXPECT_NE(text.out.find("f1=,c1= corner, required"), std::string::npos);

  Result json = run("--list-ops --json");
  ASSERT_EQ(json.code, 0);
  Json all = json.json();
  ASSERT_EQ(all.items.size(), reg.all().size());
  for (size_t i = 0; i < all.items.size(); ++i) {
    const Json& op = all[i];
    const OperatorSpec& spec = reg.all()[i];
    EXPECT_EQ(op["name"].text, spec.name);
    EXPECT_EQ(op["category"].text, spec.category);
    EXPECT_EQ(op["creates_mesh"].b, spec.creates_mesh);
    ASSERT_EQ(op["params"].items.size(), spec.params.size()) << spec.name;
    for (size_t k = 0; k < spec.params.size(); ++k) {
      const Json& p = op["params"][k];
      EXPECT_EQ(p["name"].text, spec.params[k].name);
      EXPECT_EQ(p["type"].text, param_type_name(spec.params[k].type));
      EXPECT_EQ(p["default"].text, spec.params[k].default_value);
    }
  }
  // One in detail.
  for (const Json& op : all.items) {
    if (op["name"].text != "spherical-cube") continue;
    const Json& n = op["params"][0];
    EXPECT_EQ(n["name"].text, "n");
    EXPECT_EQ(n["type"].text, "int");
    EXPECT_EQ(n["default"].text, "4");
    EXPECT_EQ(n["min"].integer(), 1);
    EXPECT_EQ(n["max"].integer(), 64);
  }
}

// ---- --render --mode textured and --ids ----

// The cube with per-corner texture coordinates and a material whose map_Kd is a solid
// PNG of `rgb`, written beside it.
void write_textured_cube(const std::string& dir, const std::string& mtl_line, const uint8_t rgb[3]) {
  RgbaImage img(8, 8);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = rgb[0];
    img.rgba[i + 1] = rgb[1];
    img.rgba[i + 2] = rgb[2];
    img.rgba[i + 3] = 255;
  }
  write_image(dir + "/skin.png", img);
  std::ofstream(dir + "/skin.mtl") << "newmtl skin\nKd 1 1 1\nmap_Kd skin.png\n";
  std::ofstream obj(dir + "/cube.obj");
  obj << mtl_line << "v 1 1 1\nv 1 1 -1\nv -1 1 -1\nv -1 1 1\nv 1 -1 1\nv 1 -1 -1\nv -1 -1 -1\nv -1 -1 1\n"
      << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl skin\n";
  for (const auto& f : kCubeFaces) {
    obj << "f";
    for (int k = 0; k < 4; ++k) obj << " " << f[size_t(k)] + 1 << "/" << k + 1;
    obj << "\n";
  }
}

TEST_F(Cli, RenderTexturedSamplesTheInputsMaterialImage) {
  const uint8_t rgb[3] = {200, 60, 30};
  write_textured_cube(dir_, "mtllib skin.mtl\n", rgb);
  const std::string png = path("shot.png");
  Result r = run("'" + path("cube.obj") + "' --render '" + png + "' --view front --size 200x160 --mode textured");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const RgbaImage shot = read_image(png);
  ASSERT_EQ(shot.width, 200);
  // The middle of the front face: the image's colour times the face's lighting, one
  // factor on all channels (plus a small grey specular): red far above green above blue.
  const uint8_t* p = shot.pixel(100, 80);
  EXPECT_GT(p[0], 150);
  EXPECT_NEAR(double(p[1] - p[2]), (60 - 30) * p[0] / 200.0, 12) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
  EXPECT_NEAR(double(p[0] - p[1]), (200 - 60) * p[0] / 200.0, 25);

  // Without a material library: a checker pattern, and a note that says why.
  write_textured_cube(dir_, "", rgb);
  r = run("'" + path("cube.obj") + "' --render '" + png + "' --view front --size 200x160 --mode textured");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no material library"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("checker"), std::string::npos) << r.err;
  const RgbaImage plain = read_image(png);
  const uint8_t* q = plain.pixel(100, 80);
  EXPECT_LT(std::abs(int(q[0]) - int(q[2])), 30);  // greyish: the face colour, not the image's

  // --texture names the image outright; an unreadable one is a usage error naming it.
  r = run("'" + path("cube.obj") + "' --render '" + png + "' --mode textured --texture '" + path("none.png") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path("none.png")), std::string::npos) << r.err;
}

TEST_F(Cli, RenderIdsDrawsElementNumbers) {
  const std::string on = path("ids.png"), off = path("plain.png");
  ASSERT_EQ(run(cube() + " --render '" + on + "' --view front --size 200x160 --ids").code, 0);
  ASSERT_EQ(run(cube() + " --render '" + off + "' --view front --size 200x160").code, 0);
  const glm::vec3 face = LabelColors{}.face * 255.0f;
  auto label_pixels = [&](const RgbaImage& img) {
    int n = 0;
    for (int y = 68; y < 92; ++y)
      for (int x = 88; x < 112; ++x) {
        const uint8_t* p = img.pixel(x, y);
        n += std::abs(p[0] - face.r) <= 4 && std::abs(p[1] - face.g) <= 4 && std::abs(p[2] - face.b) <= 4;
      }
    return n;
  };
  // The front face's number at the image centre: at least 7 font pixels of 2 x 2.
  EXPECT_GE(label_pixels(read_image(on)), 28);
  EXPECT_EQ(label_pixels(read_image(off)), 0);
  // --ids belongs to --render.
  Result r = run(cube() + " --ids");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--ids"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace topmod::testing

namespace topmod::testing {
namespace {

// Two objects (a cube "Box" and a tetrahedron "Tip"), each in its own material, one with an
// image: `topmod-cli in.obj -o out.obj` keeps the names, the library and the image.
TEST_F(Cli, ObjToObjKeepsObjectNamesMaterialsAndTheImage) {
  fs::create_directories(path("in/maps"));
  fs::create_directories(path("out"));
  std::ofstream(path("in/two.obj")) << "mtllib two.mtl\n"
                                       "o Box\n"
                                       "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                                       "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                                       "usemtl boxpaint\n"
                                       "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
                                       "o Tip\n"
                                       "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\n"
                                       "usemtl tippaint\n"
                                       "f 9 11 10\nf 9 10 12\nf 9 12 11\nf 10 11 12\n";
  std::ofstream(path("in/two.mtl")) << "newmtl boxpaint\nKd 0.5 0.25 1\nmap_Kd maps/grid.png\n"
                                       "newmtl tippaint\nKd 0 0.75 0\n";
  std::ofstream(path("in/maps/grid.png")) << "grid image bytes";
  // Straight through: both objects keep their names and faces.
  const Result plain = run("'" + path("in/two.obj") + "' -o '" + path("out/copy.obj") + "'");
  ASSERT_EQ(plain.code, 0) << plain.err;
  const std::string copy = read_text(path("out/copy.obj"));
  // `g` repeats the object name for Maya, which makes its objects from `g`.
  EXPECT_NE(copy.find("o Box\ng Box\nusemtl boxpaint\n"), std::string::npos) << copy;
  EXPECT_NE(copy.find("o Tip\ng Tip\nusemtl tippaint\n"), std::string::npos) << copy;
  // Catmull-Clark: every n-gon becomes n quads: 6*4 + 4*3 = 36 faces, each in its
  // parent's object and material.
  const Result r = run("'" + path("in/two.obj") + "' --op catmull-clark -o '" + path("out/smooth.obj") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // V = 8+12+6 (cube) + 4+6+4 (tetrahedron), E = 2*24 + 2*12 (each edge split, one per corner).
  EXPECT_EQ(r.err, "topmod-cli: catmull-clark: 40 vertices, 72 edges, 36 faces\n");
  const std::string obj = read_text(path("out/smooth.obj"));
  EXPECT_EQ(obj.rfind("mtllib smooth.mtl\n", 0), 0u) << obj.substr(0, 200);
  EXPECT_EQ(read_text(path("out/grid.png")), "grid image bytes");
  const std::string mtl = read_text(path("out/smooth.mtl"));
  EXPECT_NE(mtl.find("newmtl boxpaint\nKa 0 0 0\nKd 0.5 0.25 1\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("map_Kd grid.png\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("newmtl tippaint\nKa 0 0 0\nKd 0 0.75 0\n"), std::string::npos) << mtl;
  // Faces per object and material, counted from the written files.
  auto faces_by_name = [](const std::string& text) {
    std::istringstream in(text);
    std::map<std::string, int> faces;  // "object material" -> faces
    std::string object, material;
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string keyword, name;
      words >> keyword >> name;
      if (keyword == "o") object = name;
      if (keyword == "usemtl") material = name;
      if (keyword == "f") ++faces[object + "|" + material];
    }
    return faces;
  };
  EXPECT_EQ(faces_by_name(copy), (std::map<std::string, int>{{"Box|boxpaint", 6}, {"Tip|tippaint", 4}}));
  EXPECT_EQ(faces_by_name(obj), (std::map<std::string, int>{{"Box|boxpaint", 24}, {"Tip|tippaint", 12}}));
}

// Smoothing groups travel through an operator to the written OBJ: a cube whose top is in
// group 2 and whose other faces are in group 1, through catmull-clark (a quad per corner:
// the top's 4 children in group 2, the sides' and bottom's 20 in group 1).
TEST_F(Cli, SmoothingGroupsPassThroughAnOperator) {
  std::ofstream(path("s.obj")) << "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                                  "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                                  "s 1\nf 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
                                  "s 2\nf 5 6 7 8\n";
  const Result r = run("'" + path("s.obj") + "' --op catmull-clark -o '" + path("s_cc.obj") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(read_text(path("s_cc.obj")));
  std::map<std::string, int> faces;  // smoothing group -> faces
  std::string group = "none";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("s ", 0) == 0) group = line.substr(2);
    if (line.rfind("f ", 0) == 0) ++faces[group];
  }
  EXPECT_EQ(faces, (std::map<std::string, int>{{"1", 20}, {"2", 4}}));
}

}  // namespace
}  // namespace topmod::testing
