// adopt_mesh_arrays() and the record writer of dlfl/mesh_records.h: ready-made records
// become a mesh as they are; broken records are refused with a BuildError, what costs
// nothing per record always, the rest when checked.
#include "dlfl/builder.h"

#include <gtest/gtest.h>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// The 2-gon sphere: vertices 0 (at z = -1) and 1 (z = +1), faces (0 1) and (1 0).
// Face 0 owns corners 0 (at 0) and 1 (at 1); face 1 owns 2 (at 1) and 3 (at 0).
// Sides 0 and 3 run 0->1, sides 1 and 2 run 1->0, so the sides facing each other are
// (0, 2) and (1, 3); the lower corner of each pair, 0 and 1, is primary.
MeshArrays digon_sphere() {
  MeshArrays a(2, 2, 4);
  a.begin_corners();
  a.set_corner(0, 0, 0, 1, 1, 2);
  a.set_corner(1, 1, 0, 0, 0, 3);
  a.set_corner(2, 1, 1, 3, 3, 0);
  a.set_corner(3, 0, 1, 2, 2, 1);
  a.begin_faces();
  a.set_face(0, 0, 2);
  a.set_face(1, 2, 2);
  a.begin_vertex_corners();
  a.set_vertex_corner(0, 0);
  a.set_vertex_corner(1, 1);
  a.positions = {{0, 0, -1}, {0, 0, 1}};
  return a;
}

TEST(AdoptMeshArrays, RecordsOfAMeshGiveTheSameMesh) {
  for (const Mesh& m : {cube_mesh(), torus_mesh(4, 3), digon_cube_mesh()}) {
    Mesh copy = adopt_mesh_arrays(mesh_arrays_of(m), true);
    EXPECT_VALID(copy);
    EXPECT_TRUE(copy == m);
    EXPECT_EQ(counts(copy), counts(m));
  }
}

TEST(AdoptMeshArrays, HandWrittenDigonSphere) {
  Mesh m = adopt_mesh_arrays(digon_sphere(), true);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{2, 2, 2, 1, 0}));
  EXPECT_EQ(m.degree(FaceId(0)), 2u);
  EXPECT_EQ(m.valence(VertexId(0)), 2u);
  EXPECT_EQ(m.mate(CornerId(0)), CornerId(2));
  EXPECT_TRUE(m.is_primary(CornerId(1)));
  EXPECT_FALSE(m.is_primary(CornerId(3)));
}

TEST(AdoptMeshArrays, CarriesTexcoordsAndMaterials) {
  MeshArrays a = digon_sphere();
  a.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  a.face_materials = {0, 1};
  a.material_names = {"default", "red"};
  Mesh m = adopt_mesh_arrays(std::move(a), true);
  EXPECT_VALID(m);
  ASSERT_TRUE(m.has_texcoords());
  EXPECT_EQ(m.texcoord(CornerId(2)).u, 1.0);
  EXPECT_EQ(m.texcoord(CornerId(3)).v, 1.0);
  EXPECT_EQ(m.material(FaceId(1)), 1u);
  EXPECT_EQ(m.material_names()[1], "red");
}

TEST(AdoptMeshArrays, RefusesBrokenRecordsWhenChecked) {
  {
    MeshArrays a = digon_sphere();
    a.set_corner(2, 1, 1, 3, 3, 1);  // 0 -> 2 but 2 -> 1: not paired both ways
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), true), BuildError);
  }
  {
    MeshArrays a = digon_sphere();  // sides 0 and 3 run the same way
    a.set_corner(0, 0, 0, 1, 1, 3);
    a.set_corner(3, 0, 1, 2, 2, 0);
    a.set_corner(1, 1, 0, 0, 0, 2);
    a.set_corner(2, 1, 1, 3, 3, 1);
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), true), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.set_corner(2, 1, 1, 3, 3, 0, /*primary=*/true);  // both sides of edge 0 primary
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), true), BuildError);
  }
}

// The checks that cost nothing per record hold in every build, check or not.
TEST(AdoptMeshArrays, RefusesMismatchedSizesAlways) {
  {
    MeshArrays a = digon_sphere();
    a.positions.pop_back();
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), false), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.texcoords = {{0, 0}};
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), false), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.face_materials = {0, 0, 0};
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), false), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.set_face(1, 2, 1);  // the faces hold 3 of the 4 corners
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), false), BuildError);
  }
  {
    MeshArrays a(2, 2, 4);  // records never begun
    a.positions = {{0, 0, -1}, {0, 0, 1}};
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), false), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.set_point_sphere_corner(3, 0, 1);  // three corners with an edge cannot pair up
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), false), BuildError);
  }
}

TEST(AdoptMeshArrays, PointSphereCorner) {
  MeshArrays a(1, 1, 1);
  a.begin_corners();
  a.set_point_sphere_corner(0, 0, 0);
  a.begin_faces();
  a.set_face(0, 0, 1);
  a.begin_vertex_corners();
  a.set_vertex_corner(0, 0);
  a.positions = {{1, 2, 3}};
  const Mesh m = adopt_mesh_arrays(std::move(a), true);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{1, 0, 1, 1, 0}));
  EXPECT_TRUE(m.is_point_sphere(VertexId(0)));
  // A point-sphere's corner is refused out of range in every build.
  MeshArrays b(1, 1, 1);
  b.begin_corners();
  EXPECT_THROW(b.set_point_sphere_corner(0, 1, 0), BuildError);
}

// The writer makes the lower corner of each pair primary, and the readers give back what
// was written, whatever the packing.
TEST(MeshRecords, LowerCornerIsPrimaryAndReadsBack) {
  const Mesh m = adopt_mesh_arrays(digon_sphere(), true);
  const auto& cr = m.corner_records();
  const uint32_t mates[4] = {2, 3, 0, 1};
  for (uint32_t c = 0; c < 4; ++c) {
    ASSERT_TRUE(record_has_mate(cr[c]));
    EXPECT_EQ(record_mate(cr[c]), mates[c]);
    EXPECT_EQ(record_is_primary(cr[c]), c < mates[c]);
    EXPECT_EQ(m.is_primary(CornerId(c)), c < mates[c]);
  }
  EXPECT_EQ(m.num_edges(), 2u);
  Mesh p;
  const CreateVertexResult r = p.create_vertex({0, 0, 0});
  EXPECT_FALSE(record_has_mate(p.corner_records()[r.corner.idx]));
}

TEST(AdoptMeshArrays, MessageNamesTheProblem) {
  MeshArrays a = digon_sphere();
  a.set_corner(2, 1, 1, 3, 3, 1);
  try {
    adopt_mesh_arrays(std::move(a), true);
    FAIL() << "no error";
  } catch (const BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("corner"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace topmod::testing
