// PLY export, ASCII and binary, parsed back here and checked by assimp.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "export_test_tools.h"
#include "io/export.h"

namespace topmod {
namespace {

using namespace testing;

struct Ply {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int32_t>> faces;
};

// A reader for exactly the layout the writer promises (float xyz; uchar/int list).
Ply parse_ply(const std::string& bytes) {
  Ply p;
  const size_t end = bytes.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  size_t nv = 0, nf = 0;
  bool ascii = false;
  while (std::getline(header, line)) {
    if (line == "format ascii 1.0") ascii = true;
    if (line.rfind("element vertex ", 0) == 0) nv = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) nf = std::stoul(line.substr(13));
  }
  const char* q = bytes.data() + end + 11;
  if (ascii) {
    std::istringstream body(std::string(q, bytes.data() + bytes.size()));
    for (size_t i = 0; i < nv; ++i) {
      Vec3 v;
      body >> v.x >> v.y >> v.z;
      p.vertices.push_back(v);
    }
    for (size_t i = 0; i < nf; ++i) {
      int d;
      body >> d;
      std::vector<int32_t> f(static_cast<size_t>(d));
      for (auto& x : f) body >> x;
      p.faces.push_back(f);
    }
    return p;
  }
  for (size_t i = 0; i < nv; ++i, q += 12) {
    float f[3];
    std::memcpy(f, q, 12);
    p.vertices.push_back({f[0], f[1], f[2]});
  }
  for (size_t i = 0; i < nf; ++i) {
    const int d = uint8_t(*q++);
    std::vector<int32_t> f(static_cast<size_t>(d));
    std::memcpy(f.data(), q, 4 * size_t(d));
    q += 4 * d;
    p.faces.push_back(f);
  }
  EXPECT_EQ(q, bytes.data() + bytes.size());  // nothing left over
  return p;
}

TEST(ExportPly, VerticesAndPolygonsComeBackExactly) {
  for (bool ascii : {false, true}) {
    for (const Mesh& m : {cube_mesh(), prism_mesh(6), genus3_mesh()}) {
      const Ply p = parse_ply(write_ply_bytes(m, ascii));
      ASSERT_EQ(p.vertices.size(), m.num_vertices());
      ASSERT_EQ(p.faces.size(), m.num_faces());
      size_t i = 0;
      // Z-up in the file: (x, y, z) -> (x, -z, y).
      for (VertexId v : m.vertices()) {
        const Vec3& q = m.position(v);
        EXPECT_LT(distance(p.vertices[i++], Vec3(q.x, -q.z, q.y)), 1e-6);
      }
      i = 0;
      for (FaceId f : m.faces()) {
        std::vector<int32_t> want;
        for (CornerId c : m.face_corners(f)) want.push_back(int32_t(rank_of(m, m.vertex(c))));
        EXPECT_EQ(p.faces[i++], want);
      }
    }
  }
}

TEST(ExportPly, AssimpReadsBothEncodings) {
  const std::string dir = scratch_dir("export_ply");
  for (bool ascii : {false, true}) {
    for (auto& [name, m] :
         std::vector<std::pair<std::string, Mesh>>{{"cube", cube_mesh()}, {"genus3", genus3_mesh()}}) {
      SCOPED_TRACE(name);
      const std::string path = dir + "/" + name + (ascii ? "-ascii" : "") + ".ply";
      WriteOptions o;
      o.ascii = ascii;
      write_mesh(path, m, o);
      const CommandResult r = assimp_info(path);
      ASSERT_EQ(r.status, 0) << r.output;
      EXPECT_EQ(assimp_count(r.output, "Faces"), fan_triangles(m)) << r.output;
    }
  }
}

}  // namespace
}  // namespace topmod
