// Materials and names travel: the MTL reader, OBJ with its .mtl and images (read, then
// written again by export_mesh), object and group names (o/g), and .dlfl keeping both.
#include <filesystem>
#include <fstream>

#include "dlfl/validate.h"
#include "io/export.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The material name of each face, and its object/group names, by rank.
std::vector<std::string> face_objects(const Mesh& m) {
  std::vector<std::string> out;
  for (FaceId f : m.faces()) {
    const Mesh::FaceGroupName& n = m.face_group_names()[m.face_group(f)];
    out.push_back(n.object + "/" + n.group);
  }
  return out;
}

// ---- the MTL reader ------------------------------------------------------------------------

TEST(MtlRead, ColoursImagesAndUnknownStatements) {
  const std::vector<MtlMaterial> mats = read_mtl_text(
      "# a library\n"
      "newmtl red\n"
      "Ka 0 0 0\n"
      "Kd 1 0 0.25\n"
      "illum 2\n"
      "map_Bump bump.png\n"
      "unheard_of 1 2 3\n"
      "\n"
      "newmtl wood grain\n"
      "Kd 0.5\n"
      "map_Kd -s 2 2 1 -o 0.5 -clamp on textures/oak panel.png\r\n"
      "newmtl bare\n",
      "lib.mtl");
  ASSERT_EQ(mats.size(), 3u);
  EXPECT_EQ(mats[0].name, "red");
  EXPECT_TRUE(mats[0].has_kd);
  EXPECT_EQ(mats[0].kd, Vec3(1, 0, 0.25));
  EXPECT_EQ(mats[0].map_kd, "");  // map_Bump is not the diffuse map
  EXPECT_EQ(mats[1].name, "wood grain");
  EXPECT_EQ(mats[1].kd, Vec3(0.5, 0.5, 0.5));  // one number: a grey
  EXPECT_EQ(mats[1].map_kd, "textures/oak panel.png");
  EXPECT_EQ(mats[2].name, "bare");
  EXPECT_FALSE(mats[2].has_kd);
  EXPECT_EQ(mats[2].map_kd, "");
}

TEST(MtlRead, ErrorsNameTheLine) {
  EXPECT_MESSAGE_HAS(io_error([] { read_mtl_text("# x\nKd 1 1 1\n", "a.mtl"); }), "a.mtl:2:", "before any 'newmtl'");
  EXPECT_MESSAGE_HAS(io_error([] { read_mtl_text("newmtl m\n\nKd 1 red 1\n", "a.mtl"); }),
                     "a.mtl:3:", "'red' is not a number");
  EXPECT_MESSAGE_HAS(io_error([] { read_mtl_text("newmtl m\nKd 1 1\n", "a.mtl"); }), "a.mtl:2:", "found 2");
  EXPECT_MESSAGE_HAS(io_error([] { read_mtl_text("newmtl\n", "a.mtl"); }), "a.mtl:1:", "without a material name");
  EXPECT_MESSAGE_HAS(io_error([] { read_mtl_text("newmtl m\nmap_Kd\n", "a.mtl"); }),
                     "a.mtl:2:", "without an image file name");
}

// ---- OBJ with its library, through export_mesh -------------------------------------------------

// A cube whose top and bottom are "painted" (with an image) and the rest "plain" (a colour).
constexpr const char* kPaintedCubeObj =
    "mtllib painted.mtl\n"
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "usemtl painted\n"
    "f 1/1 4/2 3/3 2/4\n"
    "f 5/1 6/2 7/3 8/4\n"
    "usemtl plain\n"
    "f 1/1 2/2 6/3 5/4\n"
    "f 2/1 3/2 7/3 6/4\n"
    "f 3/1 4/2 8/3 7/4\n"
    "f 4/1 1/2 5/3 8/4\n";

constexpr const char* kPaintedMtl =
    "newmtl painted\nKd 1 1 1\nmap_Kd images/checker.png\n"
    "newmtl plain\nKd 0.25 0.5 0.75\n"
    "newmtl unused\nKd 0 1 0\n";

TEST(ObjMaterials, ReadKeepsTheLibraryDefinitionsAndImages) {
  const std::string dir = scratch_dir("ObjMaterialsRead");
  std::filesystem::create_directories(dir + "/images");
  write_text(dir + "/painted.obj", kPaintedCubeObj);
  write_text(dir + "/painted.mtl", kPaintedMtl);
  write_text(dir + "/images/checker.png", "not really a png, but bytes to copy");
  const ReadResult r = read_mesh(dir + "/painted.obj");
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_EQ(r.mtllib, "painted.mtl");
  // The table: default, the two used (in order of use), then the one no face uses.
  EXPECT_EQ(r.mesh.material_names(), (std::vector<std::string>{"default", "painted", "plain", "unused"}));
  EXPECT_EQ(face_material_names(r.mesh),
            (std::vector<std::string>{"painted", "painted", "plain", "plain", "plain", "plain"}));
  EXPECT_EQ(r.mesh.material_look(1).map_kd, dir + "/images/checker.png");  // found from the .mtl's folder
  EXPECT_EQ(r.mesh.material_look(2).kd, Vec3(0.25, 0.5, 0.75));
  EXPECT_EQ(r.mesh.material_look(2).map_kd, "");
  EXPECT_EQ(r.mesh.material_look(3).kd, Vec3(0, 1, 0));
  EXPECT_EQ(r.mesh.material_look(0), Mesh::MaterialLook{});  // "default": the file says nothing of it
}

TEST(ObjMaterials, ObjToObjWritesTheLibraryAndCopiesTheImage) {
  const std::string dir = scratch_dir("ObjMaterialsRoundTrip");
  std::filesystem::create_directories(dir + "/images");
  std::filesystem::create_directories(dir + "/out");
  write_text(dir + "/painted.obj", kPaintedCubeObj);
  write_text(dir + "/painted.mtl", kPaintedMtl);
  const std::string image_bytes = "image bytes \x01\x02\x03";
  write_text(dir + "/images/checker.png", image_bytes);
  const ReadResult r = read_mesh(dir + "/painted.obj");
  const std::vector<std::string> w = export_mesh(dir + "/out/copy.obj", r.mesh);
  EXPECT_TRUE(w.empty()) << w.front();

  const std::string obj = read_file(dir + "/out/copy.obj");
  EXPECT_TRUE(obj.starts_with("mtllib copy.mtl\n")) << obj;
  EXPECT_EQ(read_file(dir + "/out/checker.png"), image_bytes);  // copied, named by its bare name
  const std::vector<MtlMaterial> mtl = read_mtl_text(read_file(dir + "/out/copy.mtl"), "copy.mtl");
  ASSERT_EQ(mtl.size(), 4u);
  EXPECT_EQ(mtl[1].name, "painted");
  EXPECT_EQ(mtl[1].map_kd, "checker.png");
  EXPECT_EQ(mtl[2].name, "plain");
  EXPECT_EQ(mtl[2].kd, Vec3(0.25, 0.5, 0.75));
  EXPECT_EQ(mtl[2].map_kd, "");
  EXPECT_EQ(mtl[3].kd, Vec3(0, 1, 0));

  // Read back from the new folder: the same faces, materials, looks (the image now beside it).
  const ReadResult back = read_mesh(dir + "/out/copy.obj");
  EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
  EXPECT_EQ(face_material_names(back.mesh), face_material_names(r.mesh));
  EXPECT_EQ(back.mesh.material_names(), r.mesh.material_names());
  EXPECT_EQ(back.mesh.material_look(1).map_kd, dir + "/out/checker.png");
  EXPECT_EQ(back.mesh.material_look(2), r.mesh.material_look(2));
  EXPECT_EQ(back.mesh.num_faces(), 6u);
  EXPECT_TRUE(back.mesh.has_texcoords());
}

TEST(ObjMaterials, SavingOverItselfKeepsALibraryThatSaysTheSame) {
  const std::string dir = scratch_dir("ObjMaterialsOverItself");
  // The user's library, with statements TopMod does not read (images beside the OBJ).
  const std::string mtl =
      "newmtl painted\nKd 1 1 1\nNs 96\nmap_Kd checker.png\nmap_Bump bumps.png\n"
      "newmtl plain\nKd 0.25 0.5 0.75\nillum 2\n"
      "newmtl unused\nKd 0 1 0\n";
  std::string obj = kPaintedCubeObj;
  obj.replace(0, std::string("mtllib painted.mtl").size(), "mtllib cube.mtl");
  write_text(dir + "/cube.obj", obj);
  write_text(dir + "/cube.mtl", mtl);
  write_text(dir + "/checker.png", "png");
  Mesh m = read_mesh(dir + "/cube.obj").mesh;
  const std::vector<std::string> w = export_mesh(dir + "/cube.obj", m);
  EXPECT_TRUE(w.empty()) << w.front();
  EXPECT_EQ(read_file(dir + "/cube.mtl"), mtl);  // untouched: it says what the mesh has
  // A changed colour is written: the library then says something else.
  Mesh::MaterialLook look = m.material_look(2);
  look.kd = Vec3(1, 0, 0);
  m.set_material_look(2, look);
  export_mesh(dir + "/cube.obj", m);
  const std::vector<MtlMaterial> now = read_mtl_text(read_file(dir + "/cube.mtl"), "cube.mtl");
  ASSERT_EQ(now.size(), 4u);
  EXPECT_EQ(now[2].kd, Vec3(1, 0, 0));
  EXPECT_EQ(now[1].map_kd, "checker.png");
}

TEST(ObjMaterials, MissingLibraryOrImageWarnsAndKeepsTheNames) {
  const std::string dir = scratch_dir("ObjMaterialsMissing");
  write_text(dir + "/painted.obj", kPaintedCubeObj);
  ReadResult r = read_mesh(dir + "/painted.obj");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_MESSAGE_HAS(r.warnings[0], "painted.mtl", "not found");
  EXPECT_EQ(r.mesh.material_names(), (std::vector<std::string>{"default", "painted", "plain"}));

  // An image the library names but that is not there: the export warns and writes the rest.
  write_text(dir + "/painted.mtl", kPaintedMtl);
  r = read_mesh(dir + "/painted.obj");
  std::filesystem::create_directories(dir + "/out");
  const std::vector<std::string> w = export_mesh(dir + "/out/copy.obj", r.mesh);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_MESSAGE_HAS(w[0], "checker.png", "not found");
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/copy.obj"));
  EXPECT_NE(read_file(dir + "/out/copy.mtl").find("map_Kd checker.png\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/checker.png"));
}

TEST(ObjMaterials, BadLibraryIsAnErrorNamingItsLine) {
  const std::string dir = scratch_dir("ObjMaterialsBadLibrary");
  write_text(dir + "/painted.obj", kPaintedCubeObj);
  write_text(dir + "/painted.mtl", "newmtl painted\nKd one 1 1\n");
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/painted.obj"); }), "painted.mtl:2:", "'one' is not a number");
}

TEST(ObjMaterials, PlainMeshGetsNoLibrary) {
  const std::string dir = scratch_dir("ObjMaterialsPlain");
  export_mesh(dir + "/cube.obj", cube_mesh());
  EXPECT_EQ(read_file(dir + "/cube.obj").find("mtllib"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/cube.mtl"));
}

// ---- object and group names ------------------------------------------------------------------

// Two tetrahedra, the second in two groups.
constexpr const char* kTwoObjectsObj =
    "o Left\n"
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    "o Right\n"
    "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\n"
    "g base\n"
    "f 5 7 6\n"
    "g sides\n"
    "f 5 6 8\nf 5 8 7\nf 6 7 8\n";

TEST(ObjNames, ObjectsAndGroupsAreReadAndWrittenBack) {
  const ReadResult r = read_obj_text(kTwoObjectsObj, "two.obj");
  const std::vector<std::string> expected{"Left/",      "Left/",       "Left/",       "Left/",
                                          "Right/base", "Right/sides", "Right/sides", "Right/sides"};
  EXPECT_EQ(face_objects(r.mesh), expected);
  WriteOptions no_normals;
  no_normals.normals = NormalsMode::none;
  const std::string text = write_obj_text(r.mesh, no_normals);
  // `o` once per object, `g` where the group changes; an object without groups has its
  // own name as its `g` (Maya makes objects from `g`), read back as no group.
  EXPECT_NE(text.find("o Left\ng Left\nf"), std::string::npos) << text;
  EXPECT_NE(text.find("o Right\ng base\nf"), std::string::npos) << text;
  EXPECT_NE(text.find("g sides\nf"), std::string::npos) << text;
  const ReadResult back = read_obj_text(text, "back.obj");
  EXPECT_EQ(face_objects(back.mesh), expected);
  EXPECT_EQ(back.mesh.num_faces(), 8u);
}

// Faces of one object stored apart (as a remesher leaves them: the faces made from faces,
// then from edges, then from vertices) are written as one run, so readers that make an
// object per `o` run see each object once.
TEST(ObjNames, EachObjectIsWrittenAsOneRun) {
  Mesh m = cube_mesh();  // faces 0..5 in storage order
  const uint32_t a = m.add_face_group({"A", ""}), b = m.add_face_group({"B", "lid"}),
                 a_top = m.add_face_group({"A", "top"});
  const uint32_t of_face[6] = {a, b, a, a_top, b, a};
  for (uint32_t f = 0; f < 6; ++f) m.set_face_group(FaceId(f), of_face[f]);
  WriteOptions no_normals;
  no_normals.normals = NormalsMode::none;
  const std::string text = write_obj_text(m, no_normals);
  auto count = [&](const std::string& line) {
    size_t n = 0;
    for (size_t at = text.find(line); at != std::string::npos; at = text.find(line, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("\no A\n"), 1u) << text;
  EXPECT_EQ(count("\no B\n"), 1u) << text;
  // A's faces first (its unnamed group, then "top"), then B's.
  EXPECT_LT(text.find("o A\n"), text.find("g top\n"));
  EXPECT_LT(text.find("g top\n"), text.find("o B\n"));
  const ReadResult back = read_obj_text(text, "back.obj");
  const std::vector<std::string> expected{"A/", "A/", "A/", "A/top", "B/lid", "B/lid"};
  EXPECT_EQ(face_objects(back.mesh), expected);
}

TEST(ObjNames, InsertEdgeAndDeleteEdgeCarryTheNames) {
  Mesh m = cube_mesh();
  const FaceId lid = face_by_rank(m, 0);
  const uint32_t g = m.add_face_group({"Box", "lid"});
  m.set_face_group(lid, g);
  // A chord across the lid (corners 0 and 2) splits it: both halves are the lid's.
  //   3---2        3---2
  //   |   |   ->   | / |
  //   0---1        0---1
  const CornerId c0 = m.first_corner(lid), c2 = m.next(m.next(c0));
  const InsertEdgeResult ins = m.insert_edge(c0, c2);
  ASSERT_TRUE(ins.split);
  ASSERT_TRUE(validate(m).ok());
  EXPECT_EQ(m.num_faces(), 7u);
  EXPECT_EQ(m.face_group(m.face(ins.c1_copy)), g);
  EXPECT_EQ(m.face_group(m.face(ins.c2_copy)), g);
  size_t named = 0;
  for (FaceId f : m.faces()) named += m.face_group(f) == g;
  EXPECT_EQ(named, 2u);
  // Deleting it again joins the halves: one lid face, still named.
  m.delete_edge(ins.edge);
  ASSERT_TRUE(validate(m).ok());
  named = 0;
  for (FaceId f : m.faces()) named += m.face_group(f) == g;
  EXPECT_EQ(named, 1u);
  EXPECT_EQ(m.num_faces(), 6u);
}

// ---- .dlfl ----------------------------------------------------------------------------------

TEST(DlflMaterials, LooksAndNamesRoundTripExactly) {
  Mesh m = read_obj_text(kTwoObjectsObj, "two.obj").mesh;
  const uint32_t red = m.add_material("red"), wood = m.add_material("wood");
  m.set_material(face_by_rank(m, 1), red);
  m.set_material(face_by_rank(m, 6), wood);
  m.set_material_look(red, {{1, 0, 0.125}, ""});
  m.set_material_look(wood, {{0.5, 0.25, 0.1}, "textures/oak panel.png"});
  const std::string text = write_dlfl_text(m);
  const ReadResult r = read_dlfl_text(text, "m.dlfl");
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_TRUE(r.mesh == m);
  EXPECT_EQ(r.mesh.material_look(wood).map_kd, "textures/oak panel.png");
  EXPECT_EQ(face_objects(r.mesh), face_objects(m));
  EXPECT_EQ(write_dlfl_text(r.mesh), text);
}

TEST(DlflMaterials, OlderFilesStillReadAndBadStatementsAreRefused) {
  // A file without our new statements: default looks, no names.
  const std::string plain = write_dlfl_text(cube_mesh());
  const ReadResult r = read_dlfl_text(plain, "old.dlfl");
  EXPECT_FALSE(r.mesh.has_face_groups());
  EXPECT_TRUE(r.mesh.material_looks().empty());
  EXPECT_MESSAGE_HAS(io_error([&] { read_dlfl_text(plain + "facegroups 0 1\n", "x.dlfl"); }),
                     "x.dlfl:", "lists 2 faces, but the file has 6");
  EXPECT_MESSAGE_HAS(io_error([&] { read_dlfl_text(plain + "look 3 1 1 1\n", "x.dlfl"); }),
                     "x.dlfl:", "look for material 3");
  EXPECT_MESSAGE_HAS(io_error([&] { read_dlfl_text(plain + "facegroup 1 x A\n", "x.dlfl"); }),
                     "expected 'o NAME' or 'g NAME'");
}

}  // namespace
}  // namespace topmod::testing
