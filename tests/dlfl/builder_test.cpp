// adopt_mesh_arrays(): ready-made records become a mesh as they are; broken records are
// refused with a BuildError when checked.
#include "dlfl/builder.h"

#include <gtest/gtest.h>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// The 2-gon sphere: vertices 0 (at z = -1) and 1 (z = +1), faces (0 1) and (1 0).
// Face 0 owns corners 0 (at 0) and 1 (at 1); face 1 owns 2 (at 1) and 3 (at 0).
// Sides 0 and 3 run 0->1, sides 1 and 2 run 1->0, so the sides facing each other are
// (0, 2) and (1, 3).
MeshArrays digon_sphere() {
  MeshArrays a;
  const uint32_t P = Mesh::kPrimaryBit;
  a.corners = {{0, 0, 1, 1, 2 | P}, {1, 0, 0, 0, 3 | P}, {1, 1, 3, 3, 0}, {0, 1, 2, 2, 1}};
  a.faces = {{0, 2}, {2, 2}};
  a.vertex_corner = {0, 1};
  a.positions = {{0, 0, -1}, {0, 0, 1}};
  a.num_edges = 2;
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
    a.corners[2].mate = 1;  // 0 -> 2 but 2 -> 1: not paired both ways
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), true), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.corners[0].mate = 3 | Mesh::kPrimaryBit;  // sides 0 and 3 run the same way
    a.corners[3].mate = 0;
    a.corners[1].mate = 2 | Mesh::kPrimaryBit;
    a.corners[2].mate = 1;
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), true), BuildError);
  }
  {
    MeshArrays a = digon_sphere();
    a.num_edges = 1;  // two primary corners
    EXPECT_THROW(adopt_mesh_arrays(std::move(a), true), BuildError);
  }
}

TEST(AdoptMeshArrays, RefusesMismatchedSizesAlways) {
  {
    MeshArrays a = digon_sphere();
    a.vertex_corner.pop_back();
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
}

TEST(AdoptMeshArrays, MessageNamesTheProblem) {
  MeshArrays a = digon_sphere();
  a.corners[2].mate = 1;
  try {
    adopt_mesh_arrays(std::move(a), true);
    FAIL() << "no error";
  } catch (const BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("corner"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace topmod::testing
