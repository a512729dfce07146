// glTF 2.0 through tinygltf (Debian's shared library). tinygltf only serialises and
// parses: triangulation (dlfl/geometry.h, as drawn), vertex splitting, unit normals,
// accessor bounds, alignment and every check are done here.
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <unordered_map>

#include "dlfl/geometry.h"
#include "io/export.h"
#include "io/polygon_source.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

namespace {

constexpr int kArrayBuffer = 34962;         // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL_ELEMENT_ARRAY_BUFFER
constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kClampToEdge = 33071;

// One glTF vertex: the values exactly as written (float bits), so corners that would
// write the same data share a vertex and the rest are split.
struct VertexKey {
  uint32_t vertex;
  std::array<uint32_t, 5> bits;  // normal xyz, u, v
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = k.vertex * 0x9E3779B97F4A7C15ull;
    for (uint32_t b : k.bits) h = (h ^ b) * 0x100000001B3ull;
    return size_t(h ^ (h >> 32));
  }
};

// Appends bytes to the buffer at a 4-byte aligned offset and returns a buffer view.
int add_view(tinygltf::Model& model, const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& buf = model.buffers[0].data;
  buf.resize((buf.size() + 3) & ~size_t(3), 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  model.bufferViews.push_back(view);
  return int(model.bufferViews.size() - 1);
}

// An accessor of `count` float vectors of `dim` components, with their exact bounds.
int add_float_accessor(tinygltf::Model& model, const std::vector<float>& values, int dim, int type) {
  const size_t count = values.size() / size_t(dim);
  tinygltf::Accessor a;
  a.bufferView = add_view(model, values.data(), values.size() * 4, kArrayBuffer);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = count;
  a.minValues.assign(size_t(dim), 0);
  a.maxValues.assign(size_t(dim), 0);
  for (size_t i = 0; i < count; ++i)
    for (int k = 0; k < dim; ++k) {
      const double v = values[i * size_t(dim) + size_t(k)];
      if (i == 0 || v < a.minValues[size_t(k)]) a.minValues[size_t(k)] = v;
      if (i == 0 || v > a.maxValues[size_t(k)]) a.maxValues[size_t(k)] = v;
    }
  model.accessors.push_back(a);
  return int(model.accessors.size() - 1);
}

std::string image_mime_type(const std::string& bytes, const std::string& path) {
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
  if (bytes.size() >= 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0) return "image/jpeg";
  throw IoError(path + ": a glTF texture must be a PNG or JPEG image, and this file is neither");
}

// A relative path as a URI reference: unreserved characters and '/' stay, the rest is
// percent-encoded.
std::string uri_of_path(const std::string& path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += char(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

// Images keep the uri or buffer view the writer gave them; tinygltf is not asked to
// encode pixels.
bool keep_image_reference(const std::string*, const std::string*, const tinygltf::Image*, bool, std::string*, void*) {
  return false;
}

// Geometry is all that is read: images are not decoded (nor needed to exist).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace

std::string write_gltf_bytes(const Mesh& mesh, const WriteOptions& options, bool binary, const std::string& base_dir,
                             std::vector<std::string>* warnings) {
  const char* format = binary ? "glTF (.glb)" : "glTF";
  if (warnings) add_exactness_warnings(mesh, format, *warnings);
  const bool tex = options.texcoords && mesh.has_texcoords();
  const bool nrm = options.normals != NormalsMode::none;
  ShadingNormals shading;
  if (nrm) shading = shading_normals(mesh, normals_crease(options));

  std::vector<float> positions, normals, uvs;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> ids;
  std::map<uint32_t, std::vector<uint32_t>> indices_by_material;
  std::vector<uint32_t> face_ids;
  FaceTriangulator tri;
  for (FaceId f : mesh.faces()) {
    if (!is_exported_face(mesh, f)) continue;
    face_ids.clear();
    for (CornerId c : mesh.face_corners(f)) {
      const VertexId v = mesh.vertex(c);
      const Vec3 n = nrm ? shading.corner[c.idx] : Vec3();
      const float nf[3] = {float(n.x), float(n.y), float(n.z)};
      const Vec2 t = tex ? mesh.texcoord(c) : Vec2();
      // glTF's texture origin is the top left: v is flipped.
      const float tf[2] = {float(t.u), float(1.0 - t.v)};
      VertexKey key{v.idx,
                    {std::bit_cast<uint32_t>(nf[0]), std::bit_cast<uint32_t>(nf[1]), std::bit_cast<uint32_t>(nf[2]),
                     std::bit_cast<uint32_t>(tf[0]), std::bit_cast<uint32_t>(tf[1])}};
      if (!tex) key.bits[3] = key.bits[4] = 0;
      if (!nrm) key.bits[0] = key.bits[1] = key.bits[2] = 0;
      auto [it, fresh] = ids.emplace(key, uint32_t(positions.size() / 3));
      if (fresh) {
        const Vec3& p = mesh.position(v);
        positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
        if (nrm) normals.insert(normals.end(), nf, nf + 3);
        if (tex) uvs.insert(uvs.end(), tf, tf + 2);
      }
      face_ids.push_back(it->second);
    }
    std::vector<uint32_t>& idx = indices_by_material[mesh.material(f)];
    // face_ids follows the face from its first corner, as the triangulator's indices do.
    tri.run(mesh, f);
    for (size_t k = 0; k < tri.num_triangles(); ++k) {
      const LocalTriangle t = tri.triangle(k);
      idx.insert(idx.end(), {face_ids[t[0]], face_ids[t[1]], face_ids[t[2]]});
    }
  }
  if (positions.empty())
    throw IoError(std::string(format) + ": the mesh has no face of three or more corners to write");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "TopMod";
  model.buffers.resize(1);
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = add_float_accessor(model, positions, 3, TINYGLTF_TYPE_VEC3);
  if (nrm) prim.attributes["NORMAL"] = add_float_accessor(model, normals, 3, TINYGLTF_TYPE_VEC3);
  if (tex) prim.attributes["TEXCOORD_0"] = add_float_accessor(model, uvs, 2, TINYGLTF_TYPE_VEC2);

  // The textures: one image for every material (texture_image), or each material's own
  // (material_images), when there is something to map them with. Each distinct image is
  // one glTF image and texture.
  std::map<std::string, int> texture_of_image;
  auto texture_for = [&](const std::string& path) -> int {
    if (path.empty() || !tex) return -1;
    if (auto it = texture_of_image.find(path); it != texture_of_image.end()) return it->second;
    tinygltf::Image image;
    std::filesystem::path p(path);
    if (binary) {
      const std::string file =
          p.is_absolute() || base_dir.empty() ? p.string() : (std::filesystem::path(base_dir) / p).string();
      const std::string bytes = read_file(file);
      image.mimeType = image_mime_type(bytes, file);
      image.bufferView = add_view(model, bytes.data(), bytes.size(), 0);
      model.bufferViews.back().target = 0;  // image data is no vertex data
    } else {
      image.uri = uri_of_path(path);
    }
    image.name = p.stem().string();
    model.images.push_back(image);
    if (model.samplers.empty()) {
      tinygltf::Sampler sampler;
      sampler.magFilter = kLinear;
      sampler.minFilter = kLinearMipmapLinear;
      sampler.wrapS = kClampToEdge;
      sampler.wrapT = kClampToEdge;
      model.samplers.push_back(sampler);
    }
    tinygltf::Texture t;
    t.sampler = 0;
    t.source = int(model.images.size() - 1);
    model.textures.push_back(t);
    return texture_of_image[path] = int(model.textures.size() - 1);
  };
  const bool any_image =
      !options.texture_image.empty() || std::any_of(options.material_images.begin(), options.material_images.end(),
                                                    [](const std::string& i) { return !i.empty(); });
  if (any_image && !tex && warnings)
    warnings->push_back("the mesh has no texture coordinates, so the texture image is left out");

  static const std::string kNoImage;
  tinygltf::Mesh gmesh;
  gmesh.name = "topmod";
  for (auto& [material, idx] : indices_by_material) {
    tinygltf::Material mat;
    mat.name = mesh.material_names()[material];
    mat.pbrMetallicRoughness.metallicFactor = 0;  // a diffuse surface, like the .mtl's
    mat.pbrMetallicRoughness.roughnessFactor = 1;
    const std::string& image = !options.texture_image.empty()              ? options.texture_image
                               : material < options.material_images.size() ? options.material_images[material]
                                                                           : kNoImage;
    if (const int texture = texture_for(image); texture >= 0) {
      mat.pbrMetallicRoughness.baseColorTexture.index = texture;
    } else if (mesh.material_look(material) != Mesh::MaterialLook{}) {  // its colour, as the .mtl's Kd
      const Vec3 kd = mesh.material_look(material).kd;
      mat.pbrMetallicRoughness.baseColorFactor = {kd.x, kd.y, kd.z, 1.0};
    }
    model.materials.push_back(mat);
    tinygltf::Accessor a;
    a.bufferView = add_view(model, idx.data(), idx.size() * 4, kElementArrayBuffer);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = idx.size();
    model.accessors.push_back(a);
    tinygltf::Primitive pm = prim;
    pm.indices = int(model.accessors.size() - 1);
    pm.material = int(model.materials.size() - 1);
    gmesh.primitives.push_back(pm);
  }
  model.meshes.push_back(gmesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = "topmod";
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  // The binary chunk is padded to 4 bytes by the container; keep the length exact.
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) & ~size_t(3), 0);

  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(keep_image_reference, nullptr);
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary))
    throw IoError(std::string(format) + ": the file could not be serialised");
  return out.str();
}

namespace {

using Mat4 = std::array<double, 16>;  // column-major, as glTF

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[size_t(k * 4 + row)] * b[size_t(c * 4 + k)];
      r[size_t(c * 4 + row)] = s;
    }
  return r;
}

Mat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    Mat4 m;
    for (size_t i = 0; i < 16; ++i) m[i] = n.matrix[i];
    return m;
  }
  Mat4 t = identity(), r = identity(), s = identity();
  if (n.translation.size() == 3) {
    t[12] = n.translation[0];
    t[13] = n.translation[1];
    t[14] = n.translation[2];
  }
  if (n.rotation.size() == 4) {
    const double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    r = {1 - 2 * (y * y + z * z),
         2 * (x * y + z * w),
         2 * (x * z - y * w),
         0,
         2 * (x * y - z * w),
         1 - 2 * (x * x + z * z),
         2 * (y * z + x * w),
         0,
         2 * (x * z + y * w),
         2 * (y * z - x * w),
         1 - 2 * (x * x + y * y),
         0,
         0,
         0,
         0,
         1};
  }
  if (n.scale.size() == 3) {
    s[0] = n.scale[0];
    s[5] = n.scale[1];
    s[10] = n.scale[2];
  }
  return multiply(t, multiply(r, s));
}

Vec3 transform(const Mat4& m, const Vec3& p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

double determinant3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

// The most values (components) one accessor may hold: 2^28 doubles, 2 GiB once read.
constexpr size_t kMaxAccessorValues = size_t(1) << 28;

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, const std::string& name) : model_(model), name_(name) {}

  // Reads accessor `index` as `count` x `dim` doubles (float, or integer components
  // for indices). Every size the file declares is checked against what its buffer holds
  // (or, without a buffer view, against kMaxAccessorValues) before anything is allocated,
  // in arithmetic that cannot wrap. Indices must be unsigned integers (glTF 2.0, 3.7.2.1).
  std::vector<double> read(int index, int want_type, const char* what, bool indices = false) const {
    if (index < 0 || size_t(index) >= model_.accessors.size())
      fail(name_, 0, std::string(what) + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[size_t(index)];
    const std::string label = std::string(what) + " (accessor " + std::to_string(index) + ")";
    if (a.type != want_type) fail(name_, 0, label + " has the wrong type");
    if (a.sparse.isSparse) fail(name_, 0, label + " is sparse; sparse accessors are not read");
    const int dim = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    if (dim <= 0 || csize <= 0) fail(name_, 0, label + " has an unknown component type");
    if (indices && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(name_, 0,
           label + " has component type " + std::to_string(a.componentType) +
               "; indices must be unsigned bytes, shorts or ints");
    if (indices && a.normalized) fail(name_, 0, label + " is normalized; indices must be plain integers");
    const size_t count = a.count;
    if (count > kMaxAccessorValues / size_t(dim))
      fail(name_, 0,
           label + ": its count " + std::to_string(count) + " is more than this reader takes (" +
               std::to_string(kMaxAccessorValues / size_t(dim)) + ")");
    if (a.bufferView < 0) return std::vector<double>(count * size_t(dim), 0.0);  // zeros, as glTF says
    if (size_t(a.bufferView) >= model_.bufferViews.size())
      fail(name_, 0, label + " names buffer view " + std::to_string(a.bufferView) + ", which does not exist");
    const tinygltf::BufferView& v = model_.bufferViews[size_t(a.bufferView)];
    if (v.buffer < 0 || size_t(v.buffer) >= model_.buffers.size())
      fail(name_, 0, label + ": its buffer view names a buffer that does not exist");
    const std::vector<unsigned char>& buf = model_.buffers[size_t(v.buffer)].data;
    const size_t elem = size_t(dim) * size_t(csize);
    const size_t stride = v.byteStride ? v.byteStride : elem;
    // The view inside its buffer, the accessor's first element inside the view, then as
    // many elements as the rest of the view holds: each step subtracts, none multiplies.
    if (v.byteOffset > buf.size() || v.byteLength > buf.size() - v.byteOffset)
      fail(name_, 0, label + ": its buffer view reaches past the end of its buffer");
    if (count > 0) {
      if (a.byteOffset > v.byteLength || elem > v.byteLength - a.byteOffset)
        fail(name_, 0, label + " reaches past the end of its buffer view");
      const size_t room = (v.byteLength - a.byteOffset - elem) / stride + 1;  // elements that fit
      if (count > room)
        fail(name_, 0,
             label + ": its count " + std::to_string(count) + " is more than its buffer view holds (" +
                 std::to_string(room) + ")");
    }
    const size_t start = v.byteOffset + a.byteOffset;
    std::vector<double> out(count * size_t(dim), 0.0);
    for (size_t i = 0; i < count; ++i) {
      const unsigned char* p = buf.data() + start + i * stride;
      for (int k = 0; k < dim; ++k) {
        const unsigned char* q = p + size_t(k) * size_t(csize);
        double x = 0;
        switch (a.componentType) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, q, 4);
            x = f;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t u;
            std::memcpy(&u, q, 4);
            x = u;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t u;
            std::memcpy(&u, q, 2);
            x = a.normalized ? u / 65535.0 : u;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            x = a.normalized ? *q / 255.0 : *q;
            break;
          default:
            fail(name_, 0, label + " has a component type this reader does not take");
        }
        if (!std::isfinite(x)) fail(name_, 0, label + " holds a number that is not finite");
        out[i * size_t(dim) + size_t(k)] = x;
      }
    }
    return out;
  }

  const tinygltf::Model& model_;
  const std::string& name_;
};

}  // namespace

ReadResult read_gltf_bytes(std::string_view bytes, const std::string& name, const std::string& base_dir,
                           const ReadOptions& options) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const bool ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(bytes.size()), base_dir)
                      : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base_dir);
  if (!ok) {
    std::string first = err.substr(0, err.find('\n'));
    fail(name, 0,
         std::string("not a readable glTF ") + (glb ? "binary " : "") +
             "file: " + (first.empty() ? "unknown error" : first));
  }

  PolygonSource src;
  GltfReader reader(model, name);
  std::vector<std::string>& materials = src.input.material_names;
  materials = {"default"};
  std::map<int, uint32_t> material_of;  // glTF material -> ours
  bool any_uv = false;
  std::vector<Vec2> uvs;  // per corner, when any primitive has them
  size_t skipped = 0, degenerate = 0;

  std::function<void(int, const Mat4&, int)> visit = [&](int node_index, const Mat4& parent, int depth) {
    if (node_index < 0 || size_t(node_index) >= model.nodes.size())
      fail(name, 0, "node " + std::to_string(node_index) + " does not exist");
    if (depth > 64) fail(name, 0, "the node hierarchy is deeper than 64 levels (a cycle?)");
    const tinygltf::Node& node = model.nodes[size_t(node_index)];
    const Mat4 m = multiply(parent, node_matrix(node));
    const bool mirrored = determinant3(m) < 0;  // keeps faces outward under a reflection
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model.meshes.size())
        fail(name, 0, "node " + std::to_string(node_index) + " names a mesh that does not exist");
      for (const tinygltf::Primitive& prim : model.meshes[size_t(node.mesh)].primitives) {
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
          ++skipped;
          continue;
        }
        const auto pos_it = prim.attributes.find("POSITION");
        if (pos_it == prim.attributes.end()) {
          ++skipped;
          continue;
        }
        const std::vector<double> pos = reader.read(pos_it->second, TINYGLTF_TYPE_VEC3, "POSITION");
        const size_t nv = pos.size() / 3;
        // Every primitive's vertices as they are; weld_vertices joins equal positions below.
        const uint32_t first = uint32_t(src.input.positions.size());
        if (nv > size_t(Mesh::kNone) - 1 - first) fail(name, 0, "more vertices than TopMod can number");
        for (size_t i = 0; i < nv; ++i)
          src.input.positions.push_back(transform(m, Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])));
        std::vector<double> tc;
        if (auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) {
          tc = reader.read(t->second, TINYGLTF_TYPE_VEC2, "TEXCOORD_0");
          if (tc.size() != 2 * nv) fail(name, 0, "TEXCOORD_0 and POSITION have different counts");
          if (!any_uv) uvs.assign(src.input.face_vertices.size(), Vec2());
          any_uv = true;
        }
        std::vector<double> idx;
        if (prim.indices >= 0) {
          idx = reader.read(prim.indices, TINYGLTF_TYPE_SCALAR, "indices", /*indices=*/true);
        } else {
          idx.resize(nv);
          for (size_t i = 0; i < nv; ++i) idx[i] = double(i);
        }
        if (idx.size() % 3 != 0)
          fail(name, 0, "a triangle primitive has " + std::to_string(idx.size()) + " indices, not a multiple of 3");
        uint32_t material = 0;
        if (prim.material >= 0) {
          auto [it, fresh] = material_of.emplace(prim.material, uint32_t(materials.size()));
          if (fresh) {
            const std::string mn =
                size_t(prim.material) < model.materials.size() && !model.materials[size_t(prim.material)].name.empty()
                    ? model.materials[size_t(prim.material)].name
                    : "material" + std::to_string(prim.material);
            materials.push_back(mn);
          }
          material = it->second;
        }
        for (size_t t = 0; t < idx.size(); t += 3) {
          uint32_t corner[3];
          for (int k = 0; k < 3; ++k) {
            // An unsigned integer below 2^32 (read() refuses other component types).
            const double i = idx[t + size_t(k)];
            if (!(i >= 0 && i < double(nv)))
              fail(name, 0,
                   "index " + std::to_string(uint64_t(i)) + " is out of range: the primitive has " +
                       std::to_string(nv) + " vertices");
            corner[k] = uint32_t(i);
          }
          if (mirrored) std::swap(corner[1], corner[2]);
          const uint32_t a = first + corner[0], b = first + corner[1], c = first + corner[2];
          if (a == b || b == c || a == c) {
            ++degenerate;
            continue;
          }
          src.input.add_face({a, b, c});
          src.face_line.push_back(0);
          src.input.face_materials.push_back(material);
          if (any_uv)
            for (int k = 0; k < 3; ++k)
              uvs.push_back(tc.empty() ? Vec2() : Vec2(tc[2 * corner[k]], 1.0 - tc[2 * corner[k] + 1]));
        }
      }
    }
    for (int child : node.children) visit(child, m, depth + 1);
  };

  if (model.scenes.empty()) {
    for (size_t i = 0; i < model.nodes.size(); ++i) visit(int(i), identity(), 0);
  } else {
    const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(s) >= model.scenes.size()) fail(name, 0, "the default scene " + std::to_string(s) + " does not exist");
    for (int n : model.scenes[size_t(s)].nodes) visit(n, identity(), 0);
  }
  if (any_uv) src.input.texcoords = std::move(uvs);
  size_t welded_away = 0;
  weld_vertices(src, 0, &welded_away);
  degenerate += welded_away;
  if (materials.size() == 1) {
    src.input.face_materials.clear();
    src.input.material_names.clear();
  }
  if (skipped)
    src.warnings.push_back(
        located(name, 0, "left out " + std::to_string(skipped) + " primitives that are not triangles with positions"));
  if (degenerate)
    src.warnings.push_back(
        located(name, 0, "dropped " + std::to_string(degenerate) + " triangles with two corners at one position"));
  ReadResult r = build_from_polygons(std::move(src), name, options);
  // The materials' looks, as the .mtl would give them: the base colour as Kd, and the
  // base colour texture's image as map_Kd when it is a file (an image inside a .glb or a
  // data URI has no file to name: the material keeps its colour, with a warning).
  size_t embedded = 0;
  for (const auto& [gltf_material, ours] : material_of) {
    // A primitive may name a material the file does not have (read as "materialN").
    if (ours >= r.mesh.material_names().size() || gltf_material < 0 || size_t(gltf_material) >= model.materials.size())
      continue;
    const auto& pbr = model.materials[size_t(gltf_material)].pbrMetallicRoughness;
    Mesh::MaterialLook look;
    if (pbr.baseColorFactor.size() >= 3)
      look.kd = Vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
    const int t = pbr.baseColorTexture.index;
    if (t >= 0 && size_t(t) < model.textures.size()) {
      const int source = model.textures[size_t(t)].source;
      if (source >= 0 && size_t(source) < model.images.size()) {
        const std::string& uri = model.images[size_t(source)].uri;
        if (uri.empty() || uri.rfind("data:", 0) == 0) {
          ++embedded;
        } else {
          std::filesystem::path p(uri);  // (tinygltf leaves %-escapes as written)
          look.map_kd = (p.is_absolute() || base_dir.empty() ? p : std::filesystem::path(base_dir) / p).string();
        }
      }
    }
    if (!(look == Mesh::MaterialLook{})) r.mesh.set_material_look(ours, look);
  }
  if (embedded)
    r.warnings.push_back(located(
        name, 0,
        std::to_string(embedded) + " materials' images are inside the file: they are not kept (their colours are)"));
  return r;
}

}  // namespace topmod
