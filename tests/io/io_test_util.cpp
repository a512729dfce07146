#include "io_test_util.h"

#include <filesystem>

namespace topmod::testing {

std::string scratch_dir(const std::string& test_name) {
  const std::filesystem::path dir = std::filesystem::path(TOPMOD_BINARY_DIR) / "io_test_files" / test_name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

const char* const kCubeObj =
    "v -1 -1 -1\n"
    "v 1 -1 -1\n"
    "v 1 1 -1\n"
    "v -1 1 -1\n"
    "v -1 -1 1\n"
    "v 1 -1 1\n"
    "v 1 1 1\n"
    "v -1 1 1\n"
    "f 4 3 2 1\n"
    "f 5 6 7 8\n"
    "f 1 2 6 5\n"
    "f 2 3 7 6\n"
    "f 3 4 8 7\n"
    "f 4 1 5 8\n";

std::vector<std::string> face_material_names(const Mesh& m) {
  std::vector<std::string> out;
  for (FaceId f : m.faces()) out.push_back(m.material_names()[m.material(f)]);
  return out;
}

}  // namespace topmod::testing
