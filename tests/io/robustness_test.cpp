// Damaged files: thousands of random edits of good files. Each read either refuses
// with an IoError naming the file, or returns a mesh that validate() accepts.
#include <random>

#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod::testing {
namespace {

std::string damage(std::string s, std::mt19937& rng) {
  const int edits = 1 + int(rng() % 3);
  for (int i = 0; i < edits && !s.empty(); ++i) {
    const size_t at = rng() % s.size();
    switch (rng() % 7) {
      case 0:
        s.resize(at);
        break;  // truncated
      case 1:
        s[at] = char(rng());
        break;  // a byte changed
      case 2:
        s.insert(s.begin() + long(at), char(rng()));
        break;  // a byte added
      case 3:
        s.erase(at, 1);
        break;  // a byte lost
      case 4:
        s[at] = "0123456789-+.e/ #\n"[rng() % 18];
        break;   // plausible characters
      case 5: {  // a line repeated
        const size_t b = s.rfind('\n', at), e = s.find('\n', at);
        const size_t from = b == std::string::npos ? 0 : b + 1;
        s.insert(from, s.substr(from, (e == std::string::npos ? s.size() : e + 1) - from));
        break;
      }
      default: {  // a line removed
        const size_t b = s.rfind('\n', at), e = s.find('\n', at);
        const size_t from = b == std::string::npos ? 0 : b + 1;
        s.erase(from, (e == std::string::npos ? s.size() : e + 1) - from);
      }
    }
  }
  return s;
}

void survive(const std::string& good, const std::string& name,
             const std::function<ReadResult(const std::string&)>& read) {
  std::mt19937 rng(uint32_t(std::hash<std::string>()(name)));
  size_t refused = 0, read_ok = 0;
  for (int i = 0; i < 1500; ++i) {
    const std::string text = damage(good, rng);
    try {
      ReadResult r = read(text);
      ++read_ok;
      const ValidationReport v = validate(r.mesh);
      ASSERT_TRUE(v.ok()) << v.text() << "\n" << text;
    } catch (const IoError& e) {
      ++refused;
      ASSERT_EQ(std::string(e.what()).rfind(name + ":", 0), 0u) << e.what();
    }
  }
  // Both outcomes occur, so the edits do reach the checks and the builder.
  EXPECT_GT(refused, 0u);
  EXPECT_GT(read_ok, 0u);
}

TEST(Robustness, DamagedObjOffAndDlflNeverCrash) {
  const Mesh cube = read_obj_text(kCubeObj, "cube.obj").mesh;
  Mesh textured = cube;
  textured.enable_texcoords();
  textured.enable_normals();
  for (CornerId c : textured.corners()) {
    textured.set_texcoord(c, {c.idx * 0.25, 1});
    textured.set_normal(c, {0, 0, 1});
  }
  survive(write_obj_text(textured), "d.obj", [](const std::string& t) { return read_obj_text(t, "d.obj"); });
  survive(write_off_text(cube), "d.off", [](const std::string& t) { return read_off_text(t, "d.off"); });
  survive(write_dlfl_text(cube), "d.dlfl", [](const std::string& t) { return read_dlfl_text(t, "d.dlfl"); });
  survive(read_file(asset("topmod/dlfl/cube-menger.dlfl")), "m.dlfl",
          [](const std::string& t) { return read_dlfl_text(t, "m.dlfl"); });
  ReadOptions weld;
  weld.weld_epsilon = 0.5;
  survive(read_file(asset("topmod/cube.obj")), "w.obj",
          [&](const std::string& t) { return read_obj_text(t, "w.obj", weld); });
}

}  // namespace
}  // namespace topmod::testing
