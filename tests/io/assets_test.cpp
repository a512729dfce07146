// Every file in assets/: good meshes load with the counts assets/README.md lists, the
// open and misoriented ones with the documented repair, the bad ones with a clear error.
// The expected numbers come from the sources' own tables, cross-checked by
// tests/io/derive_expected.py (plain Python over the face lists, independent of the
// readers): V, E, F, boundary loops, faces turned round, and the closed genus.
#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

struct Good {
  const char* file;
  Counts closed;  // after closing every boundary loop
  size_t boundary_faces = 0, reoriented = 0, dropped = 0;
};

const Good kGood[] = {
    // The original's samples (assets/topmod/README table).
    {"topmod/cube.obj", {8, 12, 6, 1, 0}},
    {"topmod/tetrahedron.obj", {4, 6, 4, 1, 0}},
    {"topmod/octahedron.obj", {6, 12, 8, 1, 0}},
    {"topmod/dodecahedron.obj", {20, 30, 12, 1, 0}},
    {"topmod/icosahedron.obj", {12, 30, 20, 1, 0}},
    {"topmod/soccerball.obj", {60, 90, 32, 1, 0}},
    {"topmod/sphericalcube.obj", {98, 192, 96, 1, 0}},
    {"topmod/geodesicdome.obj", {272, 810, 540, 1, 0}},
    {"topmod/buckminister.obj", {540, 810, 272, 1, 0}},
    {"topmod/donuthexa1.obj", {100, 150, 50, 1, 1}},
    {"topmod/genus3hexa1.obj", {161, 247, 82, 1, 3}},
    {"topmod/dlfl/cube-identity.dlfl", {8, 12, 6, 1, 0}},
    {"topmod/dlfl/dodecahedron-identity.dlfl", {20, 30, 12, 1, 0}},
    {"topmod/dlfl/genus3hexa1-identity.dlfl", {161, 247, 82, 1, 3}},
    {"topmod/dlfl/cube-connect_faces.dlfl", {44, 88, 44, 1, 1}},
    {"topmod/dlfl/tetrahedron-sierpinski.dlfl", {10, 30, 16, 1, 3}},
    {"topmod/dlfl/cube-menger.dlfl", {64, 156, 84, 1, 5}},
    // Closed 2-manifolds from packages.
    {"external/cgal/cube_quad.off", {8, 12, 6, 1, 0}},
    {"external/obj/cube_quad.obj", {8, 12, 6, 1, 0}},
    {"external/cgal/cube_poly.off", {8, 13, 7, 1, 0}},
    {"external/obj/cube_poly.obj", {8, 13, 7, 1, 0}},
    {"external/cgal/torus_quad.off", {25, 50, 25, 1, 1}},
    {"external/obj/torus_quad.obj", {25, 50, 25, 1, 1}},
    {"external/cgal/3torus.off", {19, 46, 23, 1, 3}},
    {"external/obj/3torus.obj", {19, 46, 23, 1, 3}},
    {"external/geomview/dodec.off", {20, 30, 12, 1, 0}},
    {"external/obj/dodec.obj", {20, 30, 12, 1, 0}},
    {"external/cgal/cow.off", {2904, 8706, 5804, 1, 0}},
    {"external/npm/bunny.obj", {1839, 5511, 3674, 1, 0}},
    {"external/assimp/OBJ/box.obj", {8, 12, 6, 1, 0}},
    {"external/assimp/OBJ/box_without_lineending.obj", {8, 12, 6, 1, 0}},
    {"external/assimp/OBJ/testmixed.obj", {8, 12, 6, 1, 0}},
    {"external/assimp/OBJ/cube_usemtl.obj", {8, 18, 12, 1, 0}},
    {"external/handmade/two_tetrahedra_touching.obj", {8, 12, 8, 2, 0}},
    {"external/handmade/two_cubes_touching_edge.obj", {16, 36, 24, 2, 0}},
    // Repaired on reading: F below counts the boundary faces.
    {"external/cgal/open_cube.off", {8, 17, 11, 1, 0}, 1},
    {"external/obj/open_cube.obj", {8, 17, 11, 1, 0}, 1},
    {"external/cgal/mesh_with_border.off", {548, 1561, 1015, 1, 0}, 1},
    {"external/cgal/elephant-with-holes.off", {2798, 7371, 4569, 1, 3}, 106},
    {"external/cgal/quads_to_stitch.off", {20, 26, 10, 2, 0}, 2},
    {"external/obj/quads_to_stitch.obj", {20, 26, 10, 2, 0}, 2},
    {"external/npm/teapot.obj", {792, 1752, 1024, 32, 0}, 32},
    {"external/geomview/tref.off", {1280, 1280, 640, 320, 0}, 320},
    {"external/handmade/flipped_face_cube.obj", {8, 12, 6, 1, 0}, 0, 1},
    {"external/assimp/OBJ/spider.obj", {762, 2100, 1376, 19, 0}, 8, 4},
    {"external/assimp/OBJ/concave_polygon.obj", {64, 65, 3, 1, 0}, 2},
    {"external/assimp/OBJ/multiple_spaces.obj", {3, 3, 2, 1, 0}, 1, 0, 1},
};

TEST(Assets, GoodAndRepairedMeshesLoadWithTheirCounts) {
  for (const Good& g : kGood) {
    SCOPED_TRACE(g.file);
    ReadResult r = read_mesh(asset(g.file));
    EXPECT_VALID(r.mesh);
    EXPECT_EQ(counts(r.mesh), g.closed);
    EXPECT_EQ(r.boundary_faces, g.boundary_faces);
    EXPECT_EQ(compute_stats(r.mesh).boundary_faces, g.boundary_faces);
    EXPECT_EQ(r.reoriented_faces, g.reoriented);
    EXPECT_EQ(r.dropped_vertices, g.dropped);
    // Saved in its own format and read again, it is the same mesh.
    const std::string file = g.file;
    if (file.size() > 4 && file.substr(file.size() - 4) == ".obj") {
      // Without normals: the writer computes its own rather than keep the file's. The
      // OBJ text alone (no .mtl beside it: the library travels through export_mesh,
      // materials_test.cpp).
      Mesh plain = read_obj_text(read_file(asset(g.file)), g.file).mesh;
      plain.disable_normals();
      WriteOptions no_normals;
      no_normals.normals = NormalsMode::none;
      const std::string text = write_obj_text(plain, no_normals);
      const Mesh back = read_obj_text(text, "again.obj").mesh;
      EXPECT_TRUE(back == plain);
      EXPECT_EQ(write_obj_text(back, no_normals), text);
    } else if (file.substr(file.size() - 4) == ".off") {
      const std::string text = write_off_text(r.mesh);
      const Mesh back = read_off_text(text, "again.off").mesh;
      EXPECT_TRUE(back == r.mesh);
      EXPECT_EQ(write_off_text(back), text);
    } else {
      const std::string text = write_dlfl_text(r.mesh, r.mtllib);
      EXPECT_TRUE(read_dlfl_text(text, "again.dlfl").mesh == r.mesh);
    }
  }
}

TEST(Assets, OffAndObjCopiesGiveTheSameMesh) {
  for (const char* name : {"cube_quad", "cube_poly", "torus_quad", "3torus", "open_cube", "quads_to_stitch"}) {
    SCOPED_TRACE(name);
    const Mesh a = read_mesh(asset(std::string("external/cgal/") + name + ".off")).mesh;
    const Mesh b = read_mesh(asset(std::string("external/obj/") + name + ".obj")).mesh;
    EXPECT_TRUE(a == b);
  }
  EXPECT_TRUE(read_mesh(asset("external/geomview/dodec.off")).mesh == read_mesh(asset("external/obj/dodec.obj")).mesh);
}

TEST(Assets, TopModSamplesInObjAndDlflAgree) {
  // The original wrote its .dlfl "identity" files from the same OBJ samples.
  for (const char* name : {"dodecahedron", "genus3hexa1"}) {
    SCOPED_TRACE(name);
    const Mesh a = read_mesh(asset(std::string("topmod/") + name + ".obj")).mesh;
    const Mesh b = read_mesh(asset(std::string("topmod/dlfl/") + name + "-identity.dlfl")).mesh;
    EXPECT_EQ(counts(a), counts(b));
    EXPECT_EQ(a.positions(), b.positions());
  }
}

TEST(Assets, WeldStitchesTheTwoStrips) {
  // quads_to_stitch: two 1x4 strips whose facing rows of five vertices coincide.
  // Welded: 15 vertices, 22 edges, 8 quads, one boundary loop of 12 edges.
  ReadOptions weld;
  weld.weld_epsilon = 1e-9;
  ReadResult r = read_mesh(asset("external/cgal/quads_to_stitch.off"), weld);
  EXPECT_VALID(r.mesh);
  EXPECT_EQ(r.welded_vertices, 5u);
  EXPECT_EQ(r.boundary_faces, 1u);
  EXPECT_EQ(counts(r.mesh), (Counts{15, 22, 9, 1, 0}));
  FaceId boundary;
  for (FaceId f : r.mesh.faces())
    if (r.mesh.is_boundary(f)) boundary = f;
  EXPECT_EQ(r.mesh.degree(boundary), 12u);
}

TEST(Assets, MaterialsOfCubeUsemtl) {
  ReadResult r = read_mesh(asset("external/assimp/OBJ/cube_usemtl.obj"));
  EXPECT_EQ(r.mtllib, "cube_usemtl.mtl");
  // The usemtl line before each of its twelve faces; written back, each face keeps its name.
  const std::vector<std::string> names = face_material_names(r.mesh);
  EXPECT_EQ(names, (std::vector<std::string>{"mtl3", "mtl3", "mtl", "mtl", "mtl", "mtl2", "mtl2", "mtl2", "mtl2", "mtl",
                                             "mtl", "mtl"}));
  EXPECT_TRUE(r.mesh.has_normals());
  const Mesh back = read_obj_text(write_obj_text(r.mesh, {}, nullptr, r.mtllib), "again.obj").mesh;
  EXPECT_EQ(face_material_names(back), names);
}

TEST(Assets, BadFilesGiveClearErrors) {
  struct Bad {
    const char* file;
    std::vector<std::string> words;
  };
  const Bad bad[] = {
      {"external/handmade/two_cubes_shared_edge.obj",
       {"two_cubes_shared_edge.obj:", "non-manifold edge", "4 faces", ".dlfl"}},
      {"external/assimp/OBJ/box_UTF16BE.obj", {"box_UTF16BE.obj:", "UTF-16"}},
      {"external/assimp/OBJ/point_cloud.obj", {"point_cloud.obj:", "no faces", "3 vertices"}},
      {"external/assimp/invalid/empty.obj", {"empty.obj:", "no faces"}},
      {"external/assimp/invalid/malformed.obj", {"malformed.obj:23:", "vertex index 12", "out of range"}},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.file);
    const std::string msg = io_error([&] { read_mesh(asset(b.file)); });
    for (const std::string& w : b.words) EXPECT_TRUE(contains(msg, w)) << msg << "\n lacks: " << w;
  }
  // Two cubes sharing an edge: the message names a line with one of the four faces on it.
  const std::string msg = io_error([&] { read_mesh(asset("external/handmade/two_cubes_shared_edge.obj")); });
  EXPECT_TRUE(contains(msg, ":19:") || contains(msg, ":20:") || contains(msg, ":24:") || contains(msg, ":27:")) << msg;
}

}  // namespace
}  // namespace topmod::testing
