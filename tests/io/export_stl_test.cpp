// STL export (binary and ASCII) read back, and checked by assimp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "dlfl/geometry.h"
#include "export_test_tools.h"
#include "io/export.h"

namespace topmod {
namespace {

using namespace testing;

std::vector<std::pair<std::string, Mesh>> stl_meshes() {
  return {{"cube", cube_mesh()},
          {"tetrahedron", tetrahedron_mesh()},
          {"prism", prism_mesh(6)},
          {"torus", torus_mesh(6, 5)},
          {"genus3", genus3_mesh()}};
}

TEST(ExportStl, BinaryLayoutAndTriangleCount) {
  for (auto& [name, m] : stl_meshes()) {
    SCOPED_TRACE(name);
    const std::string bytes = write_stl_bytes(m, false);
    const long t = fan_triangles(m);
    ASSERT_EQ(bytes.size(), size_t(84 + 50 * t));  // 80-byte header, count, 50 bytes a triangle
    EXPECT_NE(bytes.substr(0, 5), "solid");        // would mark an ASCII file
    uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);
    EXPECT_EQ(long(count), t);
  }
}

// Each facet carries its face's normal, and the corners wind counter-clockwise about
// it, so every normal points outward: out of the convex meshes' centres.
TEST(ExportStl, FacetsAreTheFanTrianglesWithOutwardFaceNormals) {
  for (bool ascii : {false, true}) {
    for (auto& [name, m] : stl_meshes()) {
      SCOPED_TRACE(name + (ascii ? " ascii" : " binary"));
      const auto tris = read_stl_triangles(write_stl_bytes(m, ascii), name + ".stl");
      ASSERT_EQ(long(tris.size()), fan_triangles(m));
      size_t i = 0;
      const double tol = ascii ? 1e-12 : 1e-6;  // binary STL holds floats
      // Z-up in the file: (x, y, z) -> (x, -z, y), normals too.
      auto z_up = [](const Vec3& q) { return Vec3(q.x, -q.z, q.y); };
      for (FaceId f : m.faces()) {
        const Vec3 n = z_up(face_normal(m, f));
        auto ps = face_positions(m, f);
        for (Vec3& q : ps) q = z_up(q);
        for (size_t k = 1; k + 1 < ps.size(); ++k, ++i) {
          const StlTriangle& s = tris[i];
          EXPECT_LT(distance(s.normal, n), tol);
          EXPECT_LT(distance(s.p[0], ps[0]), tol);
          EXPECT_LT(distance(s.p[1], ps[k]), tol);
          EXPECT_LT(distance(s.p[2], ps[k + 1]), tol);
          // Winding agrees with the normal.
          EXPECT_GT(dot(cross(s.p[1] - s.p[0], s.p[2] - s.p[0]), s.normal), 0);
        }
      }
    }
  }
  // Convex: outward means away from the centre.
  const Mesh cube = cube_mesh();
  for (const StlTriangle& s : read_stl_triangles(write_stl_bytes(cube, false), "cube.stl"))
    EXPECT_GT(dot(s.normal, (s.p[0] + s.p[1] + s.p[2]) / 3.0), 0);
}

TEST(ExportStl, ReadBackIsTheTriangulatedMeshWithItsGenus) {
  const std::string dir = scratch_dir("export_stl");
  for (bool ascii : {false, true}) {
    for (auto& [name, m] : stl_meshes()) {
      SCOPED_TRACE(name + (ascii ? " ascii" : " binary"));
      const std::string path = dir + "/" + name + (ascii ? "-ascii" : "") + ".stl";
      WriteOptions o;
      o.ascii = ascii;
      EXPECT_TRUE(write_mesh(path, m, o).empty());
      const ReadResult r = read_mesh(path);
      ASSERT_VALID(r.mesh);
      const long t = fan_triangles(m);
      const Counts c = counts(m);
      // Fanning adds sum(d - 3) diagonals; vertices and genus stay.
      EXPECT_EQ(counts(r.mesh), (Counts{c.V, c.E + t - c.F, t, c.components, c.genus}));
      EXPECT_EQ(r.boundary_faces, 0u);    // watertight
      EXPECT_EQ(r.reoriented_faces, 0u);  // consistently wound
    }
  }
}

TEST(ExportStl, AssimpReadsEveryExportWithItsTriangleCount) {
  const std::string dir = scratch_dir("export_stl_assimp");
  for (bool ascii : {false, true}) {
    for (auto& [name, m] : stl_meshes()) {
      SCOPED_TRACE(name + (ascii ? " ascii" : " binary"));
      const std::string path = dir + "/" + name + (ascii ? "-ascii" : "") + ".stl";
      WriteOptions o;
      o.ascii = ascii;
      write_mesh(path, m, o);
      const CommandResult r = assimp_info(path);
      ASSERT_EQ(r.status, 0) << r.output;
      EXPECT_EQ(assimp_count(r.output, "Faces"), fan_triangles(m)) << r.output;
    }
  }
}

TEST(ExportStl, BadFilesAreRefusedNamingThem) {
  std::string bytes = write_stl_bytes(cube_mesh(), false);
  EXPECT_MESSAGE_HAS(io_error([&] { read_stl_bytes(bytes.substr(0, 100), "cut.stl"); }),
                     "cut.stl: ", "not an STL file");
  EXPECT_MESSAGE_HAS(
      io_error([&] { read_stl_bytes("solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 zero\n", "a.stl"); }),
      "a.stl:4: ", "expected a number", "zero");
  EXPECT_MESSAGE_HAS(io_error([&] { read_stl_bytes("solid x\n facet normal 0 0 1\n", "b.stl"); }),
                     "b.stl:", "expected 'outer'");
  EXPECT_MESSAGE_HAS(io_error([&] { read_stl_bytes("hello", "c.stl"); }), "c.stl: ", "too short");
  // One triangle alone is an open surface: the reader closes it like an OBJ's hole.
  const ReadResult one = read_stl_bytes(
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n",
      "one.stl");
  EXPECT_EQ(one.boundary_faces, 1u);
}

}  // namespace
}  // namespace topmod
