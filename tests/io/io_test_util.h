#pragma once
// Helpers shared by the file-layer tests.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

// The message of the IoError that `f` throws ("" and a test failure when it throws none).
inline std::string io_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an IoError";
  return "";
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Expects every part in the message.
#define EXPECT_MESSAGE_HAS(msg, ...)                                              \
  do {                                                                            \
    const std::string topmod_msg_ = (msg);                                        \
    for (const std::string& topmod_part_ : std::vector<std::string>{__VA_ARGS__}) \
      EXPECT_TRUE(::topmod::testing::contains(topmod_msg_, topmod_part_))         \
          << "message: " << topmod_msg_ << "\n lacks: " << topmod_part_;          \
  } while (0)

// A fresh folder for files a test writes.
std::string scratch_dir(const std::string& test_name);

// The eight corners of a cube at +-1 and its six faces (OBJ text, 1-based), wound outwards.
extern const char* const kCubeObj;

// Material name of every face, in storage order.
std::vector<std::string> face_material_names(const Mesh& m);

}  // namespace topmod::testing
