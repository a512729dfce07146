// The glTF reader against hostile declarations: every size the file states is checked
// against what its buffers hold before anything is allocated, in arithmetic that cannot
// wrap, and indices must be unsigned integers in range. Each case was a crash, an
// undefined behaviour or an out-of-memory before; now each is a one-line IoError.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "dlfl/validate.h"
#include "io/export.h"

namespace topmod {
namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

template <class T>
void append(std::vector<unsigned char>& b, const T& v) {
  const auto* p = reinterpret_cast<const unsigned char*>(&v);
  b.insert(b.end(), p, p + sizeof v);
}

// A tetrahedron: 4 float positions (48 bytes), then 12 indices of `index_type`
// (5121 ubyte, 5123 ushort, 5125 uint, 5126 float), in one buffer.
struct Tetra {
  std::vector<unsigned char> buffer;
  size_t index_bytes = 0;
};
Tetra tetra_buffer(int index_type, const std::vector<double>& index_values = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2}) {
  Tetra t;
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& v : p)
    for (float x : v) append(t.buffer, x);
  const size_t before = t.buffer.size();
  for (double i : index_values) {
    if (index_type == 5121) append(t.buffer, uint8_t(i));
    if (index_type == 5123) append(t.buffer, uint16_t(i));
    if (index_type == 5125) append(t.buffer, uint32_t(i));
    if (index_type == 5126) append(t.buffer, float(i));
  }
  t.index_bytes = t.buffer.size() - before;
  while (t.buffer.size() % 4) t.buffer.push_back(0);
  return t;
}

// The glTF text with the given POSITION and index accessors (JSON objects).
std::string gltf(const Tetra& t, const std::string& position_accessor, const std::string& index_accessor) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("buffers":[{"byteLength":)" +
         std::to_string(t.buffer.size()) + R"(,"uri":"data:application/octet-stream;base64,)" + base64(t.buffer) +
         R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":)" +
         std::to_string(t.index_bytes) + R"(}],"accessors":[)" + position_accessor + "," + index_accessor + "]}";
}

const std::string kPositions = R"({"bufferView":0,"componentType":5126,"count":4,"type":"VEC3",)"
                               R"("min":[0,0,0],"max":[1,1,1]})";
std::string indices(int type, const std::string& count = "12") {
  return R"({"bufferView":1,"componentType":)" + std::to_string(type) + R"(,"count":)" + count + R"(,"type":"SCALAR"})";
}

std::string refusal(const std::string& text) {
  try {
    read_gltf_bytes(text, "t.gltf", ".");
  } catch (const IoError& e) {
    return e.what();
  }
  return "(read without an error)";
}

TEST(GltfRead, AWellFormedTetrahedronReads) {
  for (int type : {5121, 5123, 5125}) {
    SCOPED_TRACE(type);
    const Tetra t = tetra_buffer(type);
    const ReadResult r = read_gltf_bytes(gltf(t, kPositions, indices(type)), "t.gltf", ".");
    EXPECT_EQ(r.mesh.num_vertices(), 4u);
    EXPECT_EQ(r.mesh.num_faces(), 4u);
    EXPECT_TRUE(validate(r.mesh).ok());
  }
}

TEST(GltfRead, ACountThatWrapsTheAllocationIsRefused) {
  // 6148914691236517206 * 3 wraps to 2 in 64 bits, and so did the bounds check.
  const Tetra t = tetra_buffer(5123);
  const std::string pos = R"({"bufferView":0,"componentType":5126,"count":6148914691236517206,"type":"VEC3"})";
  const std::string e = refusal(gltf(t, pos, indices(5123)));
  EXPECT_NE(e.find("t.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("POSITION (accessor 0)"), std::string::npos) << e;
  EXPECT_NE(e.find("count"), std::string::npos) << e;
}

TEST(GltfRead, ACountLargerThanItsBufferViewIsRefusedBeforeAllocating) {
  const Tetra t = tetra_buffer(5123);
  const std::string pos = R"({"bufferView":0,"componentType":5126,"count":2147483648,"type":"VEC3"})";
  const std::string e = refusal(gltf(t, pos, indices(5123)));
  EXPECT_NE(e.find("more than"), std::string::npos) << e;
  // Without a buffer view the accessor is all zeros: its count is bounded by a stated limit.
  const std::string zeros = R"({"componentType":5126,"count":1000000000000,"type":"VEC3"})";
  const std::string z = refusal(gltf(t, zeros, indices(5123)));
  EXPECT_NE(z.find("more than this reader takes"), std::string::npos) << z;
  // An index count of 2^62 + 1.
  const std::string i = refusal(gltf(t, kPositions, indices(5123, "4611686018427387905")));
  EXPECT_NE(i.find("indices (accessor 1)"), std::string::npos) << i;
}

TEST(GltfRead, FloatIndicesAreRefused) {
  // -1e6 once passed `i >= nv` and read out of bounds; 1.5 was truncated and accepted.
  for (const std::vector<double>& values : {std::vector<double>{0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, -1e6},
                                            std::vector<double>{0, 2, 1.5, 0, 1, 3, 1, 2, 3, 0, 3, 2},
                                            std::vector<double>{0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 3e19}}) {
    const Tetra t = tetra_buffer(5126, values);
    const std::string e = refusal(gltf(t, kPositions, indices(5126)));
    EXPECT_NE(e.find("indices must be unsigned"), std::string::npos) << e;
  }
}

TEST(GltfRead, AnIndexPastTheVerticesIsRefused) {
  const Tetra t = tetra_buffer(5125, {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 4000000000.0});
  const std::string e = refusal(gltf(t, kPositions, indices(5125)));
  EXPECT_NE(e.find("index 4000000000 is out of range"), std::string::npos) << e;
}

}  // namespace
}  // namespace topmod
