// glTF 2.0 export (.gltf, .glb): structure checked with tinygltf, every file checked by
// the Khronos validator (zero errors) and by assimp, and read back.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "dlfl/geometry.h"
#include "export_test_tools.h"
#include "io/export.h"

namespace topmod {
namespace {

using namespace testing;

tinygltf::Model parse(const std::string& bytes, bool binary) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; },
                        nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           unsigned(bytes.size()))
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), "");
  EXPECT_TRUE(ok) << err;
  return model;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors[size_t(accessor)];
  const auto& v = m.bufferViews[size_t(a.bufferView)];
  const size_t n = a.count * size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset, 4 * n);
  return out;
}

std::vector<uint32_t> indices(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors[size_t(accessor)];
  const auto& v = m.bufferViews[size_t(a.bufferView)];
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  std::vector<uint32_t> out(a.count);
  std::memcpy(out.data(), m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset, 4 * a.count);
  return out;
}

struct Summary {
  size_t vertices = 0, indices = 0, primitives = 0;
};

// Checks what the validator does not see about our intent: bounds exact, normals unit,
// triangles indexing inside the vertex range; returns the sizes.
Summary check_structure(const tinygltf::Model& g) {
  Summary s;
  EXPECT_EQ(g.asset.version, "2.0");
  EXPECT_EQ(g.meshes.size(), 1u);
  for (const auto& prim : g.meshes[0].primitives) {
    EXPECT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
    const int pa = prim.attributes.at("POSITION"), na = prim.attributes.at("NORMAL");
    const auto pos = floats(g, pa), nrm = floats(g, na);
    s.vertices = pos.size() / 3;
    for (int k = 0; k < 3; ++k) {
      float lo = pos[size_t(k)], hi = pos[size_t(k)];
      for (size_t i = 0; i < s.vertices; ++i) {
        lo = std::min(lo, pos[3 * i + size_t(k)]);
        hi = std::max(hi, pos[3 * i + size_t(k)]);
      }
      EXPECT_EQ(g.accessors[size_t(pa)].minValues[size_t(k)], double(lo));
      EXPECT_EQ(g.accessors[size_t(pa)].maxValues[size_t(k)], double(hi));
    }
    for (size_t i = 0; i < s.vertices; ++i)
      EXPECT_NEAR(
          std::sqrt(nrm[3 * i] * nrm[3 * i] + nrm[3 * i + 1] * nrm[3 * i + 1] + nrm[3 * i + 2] * nrm[3 * i + 2]), 1.0,
          1e-6);
    const auto idx = indices(g, prim.indices);
    EXPECT_EQ(idx.size() % 3, 0u);
    for (uint32_t i : idx) EXPECT_LT(i, s.vertices);
    s.indices += idx.size();
    ++s.primitives;
  }
  return s;
}

TEST(ExportGltf, VerticesAreSplitExactlyWherePerCornerDataDiffer) {
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "glb" : "gltf");
    // Smooth normals and no other per-corner data: one glTF vertex per mesh vertex.
    WriteOptions smooth;
    smooth.normals = NormalsMode::smooth;
    const Mesh cube = cube_mesh();
    Summary s = check_structure(parse(write_gltf_bytes(cube, smooth, binary, ""), binary));
    EXPECT_EQ(s.vertices, 8u);
    EXPECT_EQ(s.indices, 36u);
    // The default crease of 30 degrees splits each vertex into its three faces' copies.
    s = check_structure(parse(write_gltf_bytes(cube, {}, binary, ""), binary));
    EXPECT_EQ(s.vertices, 24u);
    // Stored normals are not what is written: shared ones on a cube still give 24.
    Mesh stored = cube_mesh();
    stored.enable_normals();
    for (CornerId c : stored.corners()) stored.set_normal(c, Vec3(0, 1, 0));
    s = check_structure(parse(write_gltf_bytes(stored, {}, binary, ""), binary));
    EXPECT_EQ(s.vertices, 24u);
    // Texture coordinates differing per face: 24 again, smooth or not.
    s = check_structure(parse(write_gltf_bytes(textured_cube(), smooth, binary, ""), binary));
    EXPECT_EQ(s.vertices, 24u);
    // Texture coordinates shared around each vertex: 8.
    Mesh shared = cube_mesh();
    shared.enable_texcoords();
    for (CornerId c : shared.corners()) {
      const Vec3 p = shared.position(shared.vertex(c));
      shared.set_texcoord(c, {(p.x + 1) / 4, (p.y + p.z + 2) / 8});
    }
    s = check_structure(parse(write_gltf_bytes(shared, smooth, binary, ""), binary));
    EXPECT_EQ(s.vertices, 8u);
    // The genus-3 slab: V + the fan's triangles.
    s = check_structure(parse(write_gltf_bytes(genus3_mesh(), smooth, binary, ""), binary));
    EXPECT_EQ(s.vertices, 64u);
    EXPECT_EQ(long(s.indices), 3 * fan_triangles(genus3_mesh()));
  }
}

TEST(ExportGltf, TextureCoordinatesAreFlippedInV) {
  const Mesh m = textured_cube();
  const tinygltf::Model g = parse(write_gltf_bytes(m, {}, false, ""), false);
  const auto& prim = g.meshes[0].primitives[0];
  const auto pos = floats(g, prim.attributes.at("POSITION")), uv = floats(g, prim.attributes.at("TEXCOORD_0"));
  std::set<std::array<float, 5>> ours, theirs;
  for (CornerId c : m.corners()) {
    const Vec3 p = m.position(m.vertex(c));
    const Vec2 t = m.texcoord(c);
    ours.insert({float(p.x), float(p.y), float(p.z), float(t.u), float(1 - t.v)});
  }
  for (size_t i = 0; i < pos.size() / 3; ++i)
    theirs.insert({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], uv[2 * i], uv[2 * i + 1]});
  EXPECT_EQ(ours, theirs);
}

TEST(ExportGltf, OnePrimitivePerMaterialAndTheTextureEmbeddedOrBeside) {
  const std::string dir = scratch_dir("export_gltf_texture");
  write_tiny_png(dir + "/atlas.png");
  WriteOptions o;
  o.texture_image = "atlas.png";
  Mesh m = two_material_cube();
  m.enable_texcoords();
  for (CornerId c : m.corners()) m.set_texcoord(c, {0.5, 0.25});
  // .glb: the image's bytes are inside, with their mime type.
  const tinygltf::Model glb = parse(write_gltf_bytes(m, o, true, dir), true);
  EXPECT_EQ(check_structure(glb).primitives, 2u);
  ASSERT_EQ(glb.materials.size(), 2u);
  EXPECT_EQ(glb.materials[0].name, "default");
  EXPECT_EQ(glb.materials[1].name, "red");
  ASSERT_EQ(glb.images.size(), 1u);
  EXPECT_EQ(glb.images[0].mimeType, "image/png");
  const auto& view = glb.bufferViews[size_t(glb.images[0].bufferView)];
  const auto& buf = glb.buffers[0].data;
  EXPECT_EQ(std::vector<unsigned char>(buf.begin() + long(view.byteOffset),
                                       buf.begin() + long(view.byteOffset + view.byteLength)),
            tiny_png());
  EXPECT_EQ(glb.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
  // .gltf: the image by its uri.
  const tinygltf::Model gl = parse(write_gltf_bytes(m, o, false, dir), false);
  ASSERT_EQ(gl.images.size(), 1u);
  EXPECT_EQ(gl.images[0].uri, "atlas.png");
  // A missing image cannot be embedded.
  o.texture_image = "missing.png";
  EXPECT_MESSAGE_HAS(io_error([&] { write_gltf_bytes(m, o, true, dir); }), "missing.png");
}

// Without one image for all, each material brings its own look: its image as its base
// colour texture (two materials sharing an image share the texture), or its Kd as its
// base colour.
TEST(ExportGltf, EachMaterialItsOwnImageOrColour) {
  const std::string dir = scratch_dir("export_gltf_material_images");
  write_tiny_png(dir + "/a.png");
  write_tiny_png(dir + "/b.png");
  Mesh m = cube_mesh();
  m.enable_texcoords();
  for (CornerId c : m.corners()) m.set_texcoord(c, {0.5, 0.25});
  const uint32_t a = m.add_material("a"), b = m.add_material("b"), b2 = m.add_material("b2"),
                 plain = m.add_material("plain");
  const uint32_t of_face[6] = {a, b, b2, plain, plain, a};
  for (uint32_t f = 0; f < 6; ++f) m.set_material(FaceId(f), of_face[f]);
  m.set_material_look(a, {{1, 1, 1}, dir + "/a.png"});
  m.set_material_look(b, {{1, 1, 1}, dir + "/b.png"});
  m.set_material_look(b2, {{1, 1, 1}, dir + "/b.png"});
  m.set_material_look(plain, {{0.25, 0.5, 0.75}, ""});
  ASSERT_TRUE(export_mesh(dir + "/out.gltf", m).empty());
  const tinygltf::Model gl = parse(read_file(dir + "/out.gltf"), false);
  ASSERT_EQ(gl.images.size(), 2u);
  EXPECT_EQ(gl.images[0].uri, "a.png");
  EXPECT_EQ(gl.images[1].uri, "b.png");
  EXPECT_EQ(read_file(dir + "/b.png").size(), tiny_png().size());
  std::map<std::string, const tinygltf::Material*> by_name;
  for (const auto& mat : gl.materials) by_name[mat.name] = &mat;
  ASSERT_EQ(by_name.size(), 4u);
  auto texture_image = [&](const std::string& name) {
    const int t = by_name.at(name)->pbrMetallicRoughness.baseColorTexture.index;
    return t < 0 ? -1 : gl.textures[size_t(t)].source;
  };
  EXPECT_EQ(texture_image("a"), 0);
  EXPECT_EQ(texture_image("b"), 1);
  EXPECT_EQ(texture_image("b2"), 1);
  EXPECT_EQ(texture_image("plain"), -1);
  EXPECT_EQ(by_name.at("plain")->pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(validate_gltf({dir + "/out.gltf"}).status, 0);
}

// Every export, textured or not, one or several materials, passes the Khronos validator
// with zero errors, and assimp reads it with the right triangle count.
TEST(ExportGltf, EveryExportPassesTheKhronosValidatorAndAssimp) {
  const std::string dir = scratch_dir("export_gltf_validate");
  write_tiny_png(dir + "/atlas.png");
  Mesh flat = cube_mesh();
  flat.enable_normals();
  for (FaceId f : flat.faces())
    for (CornerId c : flat.face_corners(f)) flat.set_normal(c, face_normal(flat, f));
  Mesh two = two_material_cube();
  two.enable_texcoords();
  for (CornerId c : two.corners()) two.set_texcoord(c, {0.25, 0.75});
  std::vector<std::pair<std::string, Mesh>> meshes{{"cube", cube_mesh()},         {"flat", flat},
                                                   {"textured", textured_cube()}, {"two", two},
                                                   {"torus", torus_mesh(8, 6)},   {"genus3", genus3_mesh()},
                                                   {"prism", prism_mesh(6)},      {"digon", digon_cube_mesh()}};
  std::vector<std::string> files;
  for (auto& [name, m] : meshes) {
    for (const char* ext : {".gltf", ".glb"}) {
      WriteOptions o;
      if (m.has_texcoords()) o.texture_image = "atlas.png";
      const std::string path = dir + "/" + name + ext;
      const auto warnings = write_mesh(path, m, o);
      EXPECT_EQ(warnings.empty(), name != "digon") << name;  // the 2-gon is left out, with a warning
      files.push_back(path);
      const CommandResult a = assimp_info(path);
      EXPECT_EQ(a.status, 0) << a.output;
      EXPECT_EQ(assimp_count(a.output, "Faces"), fan_triangles(m)) << path << "\n" << a.output;
    }
  }
  const CommandResult v = validate_gltf(files);
  EXPECT_EQ(v.status, 0) << v.output;
  for (const auto& f : files) EXPECT_NE(v.output.find(f + ": errors 0 "), std::string::npos) << v.output;
}

TEST(ExportGltf, ReadBackGivesTheTriangulatedMeshAndItsTextureCoordinates) {
  const std::string dir = scratch_dir("export_gltf_read");
  for (const char* ext : {".gltf", ".glb"}) {
    SCOPED_TRACE(ext);
    for (const Mesh& m : {textured_cube(), genus3_mesh(), torus_mesh(5, 4)}) {
      const std::string path = dir + "/m" + ext;
      write_mesh(path, m, {});
      const ReadResult r = read_mesh(path);
      ASSERT_VALID(r.mesh);
      const Counts c = counts(m);
      const long t = fan_triangles(m);
      EXPECT_EQ(counts(r.mesh), (Counts{c.V, c.E + t - c.F, t, c.components, c.genus}));
      EXPECT_EQ(r.boundary_faces, 0u);
      EXPECT_EQ(r.mesh.has_texcoords(), m.has_texcoords());
      if (m.has_texcoords()) {
        // The same (position, coordinate) pairs, V flipped back.
        std::set<std::array<double, 5>> a, b;
        auto key = [](const Mesh& mm, CornerId k) {
          const Vec3 p = mm.position(mm.vertex(k));
          const Vec2 tt = mm.texcoord(k);
          auto r6 = [](double x) { return std::round(x * 1e6) / 1e6; };
          return std::array<double, 5>{r6(p.x), r6(p.y), r6(p.z), r6(tt.u), r6(tt.v)};
        };
        for (CornerId k : m.corners()) a.insert(key(m, k));
        for (CornerId k : r.mesh.corners()) b.insert(key(r.mesh, k));
        EXPECT_EQ(a, b);
      }
    }
  }
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
    for (int k = 3; k >= 0; --k) out += t[(v >> (6 * k)) & 63];
  }
  if (i < in.size()) {
    uint32_t v = uint32_t(uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) v |= uint32_t(uint8_t(in[i + 1])) << 8;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A file written by hand (not by our writer): a tetrahedron as 12 unshared vertices and
// no index list, under a node translated by (10, 0, 0) and one scaled by -1 in x.
TEST(ExportGltf, ReadsATriangleFileWrittenElsewhereWithNodeTransforms) {
  const float p[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const int tris[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  std::string buf;
  for (auto& tr : tris)
    for (int k : tr) buf.append(reinterpret_cast<const char*>(p[k]), 12);
  const std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
    "nodes":[{"mesh":0,"translation":[10,0,0]},{"mesh":0,"scale":[-1,1,1],"translation":[-10,0,0]}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":12,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]}],
    "bufferViews":[{"buffer":0,"byteLength":144}],
    "buffers":[{"byteLength":144,"uri":"data:application/octet-stream;base64,)" +
                           base64(buf) + R"("}]})";
  const ReadResult r = read_gltf_bytes(json, "hand.gltf", "");
  ASSERT_VALID(r.mesh);
  // Two tetrahedra: the second mirrored, and still wound outward.
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 8, 2, 0}));
  EXPECT_EQ(r.reoriented_faces, 0u);
  double xs = 0;
  for (VertexId v : r.mesh.vertices()) xs += r.mesh.position(v).x;
  EXPECT_DOUBLE_EQ(xs, 0.0);  // 4 vertices around x = 10, 4 around x = -10
  EXPECT_GT(signed_volume(r.mesh), 0);

  EXPECT_MESSAGE_HAS(io_error([&] { read_gltf_bytes("{not json", "bad.gltf", ""); }),
                     "bad.gltf: ", "not a readable glTF");
  EXPECT_MESSAGE_HAS(io_error([&] { read_gltf_bytes(R"({"asset":{"version":"2.0"}})", "empty.gltf", ""); }),
                     "empty.gltf: ", "no faces");
}

}  // namespace
}  // namespace topmod
