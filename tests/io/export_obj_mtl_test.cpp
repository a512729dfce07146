// OBJ + MTL: a textured OBJ names its material library and every face group's
// material, the .mtl maps the image; assimp loads it with the texture; Blender (when
// installed) imports it with its UVs.
#include <gtest/gtest.h>

#include <filesystem>

#include "export_test_tools.h"
#include "io/export.h"

namespace topmod {
namespace {

using namespace testing;

TEST(ExportObjMtl, TexturedObjWritesItsMtlBesideIt) {
  const std::string dir = scratch_dir("export_obj_mtl");
  const Mesh m = two_material_cube();
  WriteOptions o;
  o.texture_image = "atlas.png";
  Mesh tm = textured_cube();
  EXPECT_TRUE(write_mesh(dir + "/tex.obj", tm, o).empty());
  const std::string obj = read_file(dir + "/tex.obj");
  const std::string mtl = read_file(dir + "/tex.mtl");
  EXPECT_EQ(obj.substr(0, 15), "mtllib tex.mtl\n");
  // The default material is named too, before the first face.
  const size_t use = obj.find("\nusemtl default\n"), first_face = obj.find("\nf ");
  ASSERT_NE(use, std::string::npos);
  EXPECT_LT(use, first_face);
  EXPECT_MESSAGE_HAS(mtl, "newmtl default\n", "map_Kd atlas.png\n", "Kd 1 1 1\n");
  // Per-corner texture coordinates survive the round trip exactly.
  const ReadResult back = read_mesh(dir + "/tex.obj");
  EXPECT_EQ(back.mtllib, "tex.mtl");
  ASSERT_TRUE(back.mesh.has_texcoords());
  EXPECT_EQ(back.mesh.texcoord_records(), tm.texcoord_records());

  // Two materials: each gets a newmtl with the map, and each face group a usemtl.
  write_mesh(dir + "/two.obj", m, o);
  const std::string mtl2 = read_file(dir + "/two.mtl");
  EXPECT_MESSAGE_HAS(mtl2, "newmtl default\n", "newmtl red\n");
  EXPECT_EQ(face_material_names(read_mesh(dir + "/two.obj").mesh), face_material_names(m));

  // An explicit mtllib names the .mtl file.
  o.mtllib = "look.mtl";
  write_mesh(dir + "/named.obj", tm, o);
  EXPECT_TRUE(std::filesystem::exists(dir + "/look.mtl"));
  EXPECT_EQ(read_mesh(dir + "/named.obj").mtllib, "look.mtl");
}

TEST(ExportObjMtl, WithoutAnImageTheObjIsAsBefore) {
  const std::string dir = scratch_dir("export_obj_plain");
  const Mesh m = textured_cube();
  write_mesh(dir + "/plain.obj", m, {});
  EXPECT_FALSE(std::filesystem::exists(dir + "/plain.mtl"));
  EXPECT_EQ(read_file(dir + "/plain.obj"), write_obj_text(m, {}));
  EXPECT_EQ(read_file(dir + "/plain.obj").find("usemtl"), std::string::npos);
}

TEST(ExportObjMtl, AssimpLoadsTheTexturedObjWithItsTexture) {
  const std::string dir = scratch_dir("export_obj_assimp");
  write_tiny_png(dir + "/atlas.png");
  WriteOptions o;
  o.texture_image = "atlas.png";
  for (auto& [name, m] : std::vector<std::pair<std::string, Mesh>>{
           {"tex", textured_cube()}, {"two", two_material_cube()}, {"genus3", genus3_mesh()}}) {
    SCOPED_TRACE(name);
    if (!m.has_texcoords()) {
      // Unit-square coordinates on every face, so that the map applies.
      m.enable_texcoords();
      const Vec2 sq[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (FaceId f : m.faces()) {
        int j = 0;
        for (CornerId c : m.face_corners(f)) m.set_texcoord(c, sq[j++ % 4]);
      }
    }
    const std::string path = dir + "/" + name + ".obj";
    write_mesh(path, m, o);
    const CommandResult r = assimp_info(path);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(assimp_count(r.output, "Faces"), fan_triangles(m)) << r.output;
    EXPECT_NE(r.output.find("$tex.file"), std::string::npos) << "no texture in the materials:\n" << r.output;
    // Unprocessed, every material of the .mtl is there by name (assimp may add its own default).
    const CommandResult raw = assimp_info(path, true);
    ASSERT_EQ(raw.status, 0) << raw.output;
    EXPECT_GE(assimp_count(raw.output, "Materials"), long(m.material_names().size())) << raw.output;
    for (const std::string& mat : m.material_names())
      EXPECT_NE(raw.output.find("'" + mat + "'"), std::string::npos) << mat;
  }
}

// Blender's own OBJ importer (Blender is a required test client).
TEST(ExportObjMtl, BlenderImportsTheObjWithItsUvs) {
  const std::string dir = scratch_dir("export_obj_blender");
  write_tiny_png(dir + "/atlas.png");
  WriteOptions o;
  o.texture_image = "atlas.png";
  const Mesh m = textured_cube();
  write_mesh(dir + "/tex.obj", m, o);
  const std::string script = dir + "/count.py";
  write_file_atomically(script,
                        "import bpy, sys\n"
                        "bpy.ops.wm.read_factory_settings(use_empty=True)\n"
                        "path = sys.argv[sys.argv.index('--') + 1]\n"
                        "try:\n    bpy.ops.wm.obj_import(filepath=path)\n"
                        "except AttributeError:\n    bpy.ops.import_scene.obj(filepath=path)\n"
                        "me = [o for o in bpy.context.scene.objects if o.type == 'MESH'][0].data\n"
                        "print('COUNTS', len(me.vertices), len(me.edges), len(me.polygons), len(me.uv_layers))\n");
  const CommandResult r = run_blender(TOPMOD_BLENDER, script, shell_quote(dir + "/tex.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("COUNTS 8 12 6 1"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace topmod
