// The readers' weld by position (io_detail::weld_vertices): it joins the triangles of
// STL and glTF files, and OBJ/OFF/PLY files on request, but never pinches two sheets of
// surface into one non-manifold vertex. Meshes with coincident but distinct vertices
// read from OBJ (distinct indices) and from STL, glTF and PLY (which lose or, under a
// weld, blur the distinction) come out with the same counts.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <iterator>
#include <string>

#include "dlfl/stats.h"
#include "dlfl/validate.h"
#include "io/export.h"
#include "io/polygon_source.h"
#include "io_test_util.h"

namespace topmod {
namespace {

using namespace testing;

// OBJ text of triangles: positions, then faces numbered from 0 within their list.
std::string obj_text(const std::vector<Vec3>& ps, const std::vector<std::array<int, 3>>& tris) {
  std::string s;
  for (const Vec3& p : ps)
    s += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  for (const auto& t : tris)
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return s;
}

// Two tetrahedra whose apexes are distinct vertices at the origin (a double cone:
// a closed surface touching itself at one point).
std::string two_tetrahedra_obj() {
  std::vector<Vec3> ps;
  std::vector<std::array<int, 3>> tris;
  for (double s : {1.0, -1.0}) {
    const int b = int(ps.size());
    ps.insert(ps.end(), {Vec3(0, 0, 0), Vec3(s, 0, 0), Vec3(0, s, 0), Vec3(0, 0, s)});
    for (const auto& t : std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
      tris.push_back({b + t[0], b + t[1], b + t[2]});
  }
  return obj_text(ps, tris);
}

// Two triangulated unit cubes touching along an edge: two pairs of coincident vertices,
// each pair joined by an edge, so a weld by position also lays two edges onto one.
std::string two_cubes_sharing_an_edge_obj() {
  std::vector<Vec3> ps;
  std::vector<std::array<int, 3>> tris;
  static constexpr int kQuads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const Vec3& lo : {Vec3(0, 0, 0), Vec3(1, 1, 0)}) {
    const int b = int(ps.size());
    for (int i = 0; i < 8; ++i) ps.push_back(Vec3(lo.x + (i & 1), lo.y + (i >> 1 & 1), lo.z + (i >> 2 & 1)));
    for (const auto& q : kQuads) {
      tris.push_back({b + q[0], b + q[1], b + q[2]});
      tris.push_back({b + q[0], b + q[2], b + q[3]});
    }
  }
  return obj_text(ps, tris);
}

struct Counts {
  size_t v, e, f, components;
  long genus;
  bool operator==(const Counts&) const = default;
};
std::ostream& operator<<(std::ostream& os, const Counts& c) {
  return os << c.v << "/" << c.e << "/" << c.f << " in " << c.components << " components, genus " << c.genus;
}

Counts counts_of(const Mesh& m) {
  const MeshStats s = compute_stats(m);
  return {s.vertices, s.edges, s.faces, s.components, s.genus};
}

// Reads `obj`, writes it as STL (both encodings), glb and PLY, and reads each back:
// every copy has the OBJ's counts and validates.
void expect_every_format_agrees(const std::string& obj, const Counts& want) {
  const ReadResult from_obj = read_obj_text(obj, "t.obj");
  ASSERT_TRUE(validate(from_obj.mesh).ok());
  ASSERT_EQ(counts_of(from_obj.mesh), want);
  const Mesh& m = from_obj.mesh;
  struct Copy {
    std::string what;
    ReadResult r;
  };
  std::vector<Copy> copies;
  copies.push_back({"binary STL", read_stl_bytes(write_stl_bytes(m, false), "t.stl")});
  copies.push_back({"ASCII STL", read_stl_bytes(write_stl_bytes(m, true), "t.stl")});
  copies.push_back({"glb", read_gltf_bytes(write_gltf_bytes(m, WriteOptions{}, true, "."), "t.glb", ".")});
  copies.push_back({"glTF", read_gltf_bytes(write_gltf_bytes(m, WriteOptions{}, false, "."), "t.gltf", ".")});
  copies.push_back({"PLY", read_ply_bytes(write_ply_bytes(m, false), "t.ply")});
  ReadOptions weld;
  weld.weld_epsilon = 1e-6;
  copies.push_back({"PLY welded", read_ply_bytes(write_ply_bytes(m, false), "t.ply", weld)});
  copies.push_back({"OBJ welded", read_obj_text(obj, "t.obj", weld)});
  for (const Copy& c : copies) {
    SCOPED_TRACE(c.what);
    EXPECT_TRUE(validate(c.r.mesh).ok());
    EXPECT_EQ(counts_of(c.r.mesh), want);
    EXPECT_EQ(c.r.boundary_faces, 0u);
    EXPECT_EQ(c.r.welded_vertices, 0u);  // net of the splits: nothing is merged for good
  }
}

TEST(Weld, CoincidentApexesOfTwoTetrahedraStayTwoVerticesInEveryFormat) {
  expect_every_format_agrees(two_tetrahedra_obj(), Counts{8, 12, 8, 2, 0});
}

TEST(Weld, TwoCubesTouchingAlongAnEdgeStaySeparateInEveryFormat) {
  expect_every_format_agrees(two_cubes_sharing_an_edge_obj(), Counts{16, 36, 24, 2, 0});
}

TEST(Weld, TheHandMadeAssetsAgreeInEveryFormat) {
  // The same two meshes as files in assets/ (their README lists them).
  for (const auto& [file, want] :
       std::vector<std::pair<std::string, Counts>>{{"two_tetrahedra_touching.obj", Counts{8, 12, 8, 2, 0}},
                                                   {"two_cubes_touching_edge.obj", Counts{16, 36, 24, 2, 0}}}) {
    SCOPED_TRACE(file);
    std::ifstream in(std::string(TOPMOD_ASSETS_DIR) + "/external/handmade/" + file, std::ios::binary);
    ASSERT_TRUE(in.good());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expect_every_format_agrees(text, want);
  }
}

TEST(Weld, TheSplitKeepsTheFirstFanAndNumbersTheOthersLast) {
  // The double cone as a triangle soup, as STL reads it: 24 corners at 7 positions.
  const ReadResult obj = read_obj_text(two_tetrahedra_obj(), "t.obj");
  io_detail::PolygonSource src;
  for (FaceId f : obj.mesh.faces()) {
    const uint32_t b = uint32_t(src.input.positions.size());
    for (CornerId c : obj.mesh.face_corners(f)) src.input.positions.push_back(obj.mesh.position(obj.mesh.vertex(c)));
    src.input.add_face({b, b + 1, b + 2});
    src.face_line.push_back(0);
  }
  size_t dropped = 9;
  EXPECT_EQ(io_detail::weld_vertices(src, 0, &dropped), 24u - 8u);
  EXPECT_EQ(dropped, 0u);
  ASSERT_EQ(src.input.positions.size(), 8u);
  // The apex is the first position; its copy, for the second tetrahedron's fan, the last.
  EXPECT_EQ(src.input.positions[0], Vec3(0, 0, 0));
  EXPECT_EQ(src.input.positions[7], Vec3(0, 0, 0));
  for (size_t f = 0; f < src.input.num_faces(); ++f) {
    const bool second = f >= 4;
    for (uint32_t c = src.input.face_offsets[f]; c < src.input.face_offsets[f + 1]; ++c) {
      if (src.input.positions[src.input.face_vertices[c]] == Vec3(0, 0, 0)) {
        EXPECT_EQ(src.input.face_vertices[c], second ? 7u : 0u) << "face " << f;
      }
    }
  }
}

TEST(Weld, AVertexPinchedInTheFileItselfIsStillRefusedWithItsPosition) {
  // One vertex (index 1) is the apex of both tetrahedra: not a weld's doing, so the
  // reader does not split it, and the message says where the vertex is.
  const std::string text =
      "v 0.5 0.25 -2\nv 1.5 0.25 -2\nv 0.5 1.25 -2\nv 0.5 0.25 -1\nv -0.5 0.25 -2\nv 0.5 -0.75 -2\nv 0.5 0.25 -3\n"
      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
      "f 1 6 5\nf 1 5 7\nf 1 7 6\nf 5 6 7\n";
  EXPECT_EQ(io_error([&] { read_obj_text(text, "t.obj"); }),
            "t.obj:12: non-manifold vertex 1 at (0.5, 0.25, -2): its faces form more than one fan (the surface "
            "touches itself there)");
}

TEST(Weld, AnOpenEdgeIsNamedWithTheFilePositionsOfItsEnds) {
  // One triangle, boundaries not closed: the message gives both ends of the open edge,
  // in the file's axes (STL and PLY are Z-up: the mesh's (x, y, z) is the file's (x, -z, y)).
  const std::string obj = "v 0 0 1\nv 1 0 1\nv 0 1 1\nf 1 2 3\n";
  const Mesh tri = read_obj_text(obj, "t.obj").mesh;
  ReadOptions open;
  open.close_boundaries = false;
  EXPECT_EQ(io_error([&] { read_obj_text(obj, "t.obj", open); }),
            "t.obj:4: open mesh: edge 1-2 (from (0, 0, 1) to (1, 0, 1)) of face 0 has no face on its other side");
  EXPECT_EQ(io_error([&] { read_stl_bytes(write_stl_bytes(tri, true), "t.stl", open); }),
            "t.stl:2: open mesh: edge 0-1 (from (0, -1, 0) to (1, -1, 0)) of face 0 has no face on its other side");
  EXPECT_EQ(io_error([&] { read_ply_bytes(write_ply_bytes(tri, true), "t.ply", open); }),
            "t.ply:14: open mesh: edge 0-1 (from (0, -1, 0) to (1, -1, 0)) of face 0 has no face on its other side");
  open.up = UpAxis::y;  // a Y-up file: its axes are the mesh's
  EXPECT_EQ(io_error([&] { read_stl_bytes(write_stl_bytes(tri, true, nullptr, UpAxis::y), "t.stl", open); }),
            "t.stl:2: open mesh: edge 0-1 (from (0, 0, 1) to (1, 0, 1)) of face 0 has no face on its other side");
}

TEST(Weld, AnUnusedVertexIsNamedWithItsPosition) {
  // Only a builder asked to keep every vertex refuses one no face uses.
  PolygonMeshInput in;
  in.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {7, 8, 9}};
  for (const auto& t : std::vector<std::array<uint32_t, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
    in.add_face({t[0], t[1], t[2]});
  BuildOptions keep;
  keep.drop_unused_vertices = false;
  try {
    build_polygon_mesh(in, keep);
    ADD_FAILURE() << "expected a BuildError";
  } catch (const BuildError& e) {
    EXPECT_STREQ(e.what(), "vertex 4 at (7, 8, 9) is used by no face");
  }
}

}  // namespace
}  // namespace topmod
