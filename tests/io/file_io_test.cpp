// Files: dispatch by extension, atomic writes, and errors that name the file.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Files, WriteAndReadEachFormatByExtension) {
  const std::string dir = scratch_dir("formats");
  const Mesh cube = read_obj_text(kCubeObj, "cube.obj").mesh;
  for (const char* ext : {".obj", ".off", ".dlfl", ".OBJ", ".Off", ".DLFL"}) {
    SCOPED_TRACE(ext);
    const std::string path = dir + "/cube" + ext;
    WriteOptions no_normals;  // .obj would get computed normals, which the cube read did not have
    no_normals.normals = NormalsMode::none;
    EXPECT_TRUE(write_mesh(path, cube, no_normals).empty());
    ReadResult r = read_mesh(path);
    EXPECT_TRUE(r.mesh == cube);
  }
  EXPECT_EQ(read_file(dir + "/cube.obj"), kCubeObj);
  EXPECT_EQ(read_file(dir + "/cube.dlfl").substr(0, 5), "DLFL\n");
  EXPECT_EQ(read_file(dir + "/cube.off").substr(0, 4), "OFF\n");
  // Nothing but the targets is left behind.
  EXPECT_EQ(files_in(dir).size(), 6u);
}

TEST(Files, WarningsNameTheFile) {
  const std::string dir = scratch_dir("warnings");
  Mesh m = read_obj_text(kCubeObj, "cube.obj").mesh;
  m.create_vertex({1, 2, 3});
  const std::vector<std::string> w = write_mesh(dir + "/p.obj", m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_MESSAGE_HAS(w[0], dir + "/p.obj: ", "point-sphere", ".dlfl");
  EXPECT_TRUE(write_mesh(dir + "/p.dlfl", m).empty());
}

TEST(Files, MtllibOption) {
  const std::string dir = scratch_dir("mtllib");
  WriteOptions o;
  o.mtllib = "look.mtl";
  const Mesh cube = read_obj_text(kCubeObj, "cube.obj").mesh;
  write_mesh(dir + "/c.obj", cube, o);
  write_mesh(dir + "/c.dlfl", cube, o);
  EXPECT_EQ(read_mesh(dir + "/c.obj").mtllib, "look.mtl");
  EXPECT_EQ(read_mesh(dir + "/c.dlfl").mtllib, "look.mtl");
}

TEST(Files, ReplacingAFileKeepsItsPermissionsAndLeavesNoTemporary) {
  const std::string dir = scratch_dir("replace");
  const std::string path = dir + "/m.obj";
  { std::ofstream(path) << "old contents\n"; }
  ::chmod(path.c_str(), 0640);
  write_file_atomically(path, "new contents\n");
  EXPECT_EQ(read_file(path), "new contents\n");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"m.obj"}));
  // Large contents in one go.
  const std::string big(8 << 20, 'x');
  write_file_atomically(path, big);
  EXPECT_EQ(read_file(path), big);
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"m.obj"}));
}

TEST(Files, ErrorsNameTheFile) {
  const std::string dir = scratch_dir("errors");
  const Mesh cube = read_obj_text(kCubeObj, "cube.obj").mesh;
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/missing.obj"); }), dir + "/missing.obj: cannot open");
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/m.3ds"); }), "m.3ds: unknown file type '.3ds'",
                     ".obj, .off, .dlfl");
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/noext"); }), "no file extension");
  EXPECT_MESSAGE_HAS(io_error([&] { write_mesh(dir + "/m.xyz", cube); }), "unknown file type '.xyz'");
  EXPECT_MESSAGE_HAS(io_error([&] { write_mesh(dir + "/no/such/folder/m.obj", cube); }),
                     "no/such/folder/m.obj: cannot write");
  fs::create_directories(dir + "/folder.obj");
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/folder.obj"); }), "folder.obj: is a folder");
  EXPECT_MESSAGE_HAS(io_error([&] { write_mesh(dir + "/folder.obj", cube); }), "folder.obj:");
  EXPECT_TRUE(fs::is_directory(dir + "/folder.obj"));
  // Reading errors carry the path given.
  { std::ofstream(dir + "/bad.obj") << "v 0 0 0\nf 1 2 3\n"; }
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/bad.obj"); }), dir + "/bad.obj:2:", "out of range");
  { std::ofstream(dir + "/empty.off"); }
  EXPECT_MESSAGE_HAS(io_error([&] { read_mesh(dir + "/empty.off"); }), dir + "/empty.off: ", "empty");
  // Nothing was left behind by the failed writes.
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"bad.obj", "empty.off", "folder.obj"}));
}

TEST(Files, AFailedReadLeavesNoPartialMesh) {
  // The result is all or nothing: a bad face at the end refuses the whole file.
  std::string text = kCubeObj;
  text += "f 1 2 99\n";
  ReadResult r;
  r.mesh = read_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj").mesh;
  const Mesh before = r.mesh;
  EXPECT_THROW(r = read_obj_text(text, "t.obj"), IoError);
  EXPECT_TRUE(r.mesh == before);
}

}  // namespace
}  // namespace topmod::testing
