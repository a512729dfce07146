// The normals the writers compute (WriteOptions::normals, dlfl/geometry.h shading_normals):
// never zero, never the stale stored ones, split at creases, shared where smooth.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <numbers>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"
#include "io/export.h"
#include "io/mesh_io.h"
#include "io_test_util.h"
#include "ops/extrude.h"

namespace topmod::testing {
namespace {

WriteOptions mode(NormalsMode n) {
  WriteOptions o;
  o.normals = n;
  return o;
}

bool near(const Vec3& a, const Vec3& b, double eps = 1e-6) { return distance(a, b) < eps; }

// The cube with faceted `vn` as another program writes it, then extruded on face 1 (as
// `extrude-cubical:faces=1`): its stored normals are now stale (zero on the new corners).
Mesh extruded_cube_with_vn() {
  const std::string text = std::string(kCubeObj).substr(0, std::string(kCubeObj).find("f ")) +
                           "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n"
                           "f 4//1 3//1 2//1 1//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
                           "f 2//4 3//4 7//4 6//4\nf 3//5 4//5 8//5 7//5\nf 4//6 1//6 5//6 8//6\n";
  Mesh m = read_obj_text(text, "cube.obj").mesh;
  EXPECT_TRUE(m.has_normals());
  extrude_cubical(m, {face_by_rank(m, 1)});
  EXPECT_EQ(m.num_faces(), 10u);
  return m;
}

// A UV sphere: `rings` bands of `segments` faces, triangles at the poles.
Mesh uv_sphere(uint32_t segments, uint32_t rings) {
  PolygonMeshInput in;
  in.positions.push_back({0, 1, 0});
  for (uint32_t r = 1; r < rings; ++r) {
    const double phi = std::numbers::pi * r / rings;
    for (uint32_t s = 0; s < segments; ++s) {
      const double th = 2 * std::numbers::pi * s / segments;
      in.positions.push_back({std::sin(phi) * std::cos(th), std::cos(phi), -std::sin(phi) * std::sin(th)});
    }
  }
  in.positions.push_back({0, -1, 0});
  const uint32_t south = uint32_t(in.positions.size() - 1);
  auto at = [&](uint32_t r, uint32_t s) { return 1 + (r - 1) * segments + s % segments; };
  auto face = [&](std::initializer_list<uint32_t> vs) {
    in.face_vertices.insert(in.face_vertices.end(), vs);
    in.face_offsets.push_back(uint32_t(in.face_vertices.size()));
  };
  for (uint32_t s = 0; s < segments; ++s) face({0, at(1, s), at(1, s + 1)});
  for (uint32_t r = 1; r + 1 < rings; ++r)
    for (uint32_t s = 0; s < segments; ++s) face({at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
  for (uint32_t s = 0; s < segments; ++s) face({at(rings - 1, s), south, at(rings - 1, s + 1)});
  return build_polygon_mesh(in);
}

// glTF: every triangle's three vertex normals, with the triangle's own unit normal.
struct GltfTriangle {
  Vec3 p[3], n[3];
};
std::vector<GltfTriangle> gltf_triangles(const std::string& bytes, size_t* vertices = nullptr,
                                         bool* has_normals = nullptr) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model g;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadASCIIFromString(&g, &err, &warn, bytes.data(), unsigned(bytes.size()), "")) << err;
  auto floats = [&](int accessor) {
    const auto& a = g.accessors[size_t(accessor)];
    const auto& v = g.bufferViews[size_t(a.bufferView)];
    const float* f =
        reinterpret_cast<const float*>(g.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(f, f + a.count * 3);
  };
  std::vector<GltfTriangle> out;
  if (vertices) *vertices = 0;
  for (const auto& prim : g.meshes.at(0).primitives) {
    const auto pos = floats(prim.attributes.at("POSITION"));
    const bool nrm = prim.attributes.count("NORMAL") > 0;
    if (has_normals) *has_normals = nrm;
    const auto nor = nrm ? floats(prim.attributes.at("NORMAL")) : std::vector<float>(pos.size(), 0.f);
    if (vertices) *vertices += pos.size() / 3;
    const auto& a = g.accessors[size_t(prim.indices)];
    const auto& v = g.bufferViews[size_t(a.bufferView)];
    const unsigned char* d = g.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    for (size_t t = 0; t + 2 < a.count; t += 3) {
      GltfTriangle tri;
      for (int k = 0; k < 3; ++k) {
        uint32_t i = 0;
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
          i = reinterpret_cast<const uint16_t*>(d)[t + size_t(k)];
        else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
          i = d[t + size_t(k)];
        else
          i = reinterpret_cast<const uint32_t*>(d)[t + size_t(k)];
        tri.p[k] = {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
        tri.n[k] = {nor[3 * i], nor[3 * i + 1], nor[3 * i + 2]};
      }
      out.push_back(tri);
    }
  }
  return out;
}
Vec3 triangle_normal(const GltfTriangle& t) { return unit(cross(t.p[1] - t.p[0], t.p[2] - t.p[0])); }

// Every corner's normal (as read back from OBJ) equals its face's normal.
void expect_face_normals_on_corners(const Mesh& back) {
  ASSERT_TRUE(back.has_normals());
  for (FaceId f : back.faces()) {
    const Vec3 fn = face_normal(back, f);
    for (CornerId c : back.face_corners(f)) EXPECT_TRUE(near(back.normal(c), fn)) << "face " << f.idx;
  }
}

TEST(ExportNormals, ExtrudedObjWithVnGetsNoZeroAndNoStaleNormal) {
  const Mesh m = extruded_cube_with_vn();
  const std::string text = write_obj_text(m);
  EXPECT_EQ(text.find("vn 0 0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("s off\n"), std::string::npos);  // a box: every edge a crease
  const Mesh back = read_obj_text(text, "back.obj").mesh;
  expect_face_normals_on_corners(back);
  for (CornerId c : back.corners()) EXPECT_NEAR(length(back.normal(c)), 1, 1e-12);
  // The top face (cube face 1 at z = +1 moved up) and the side faces: perpendicular.
  FaceId top = face_by_rank(back, 0);
  for (FaceId f : back.faces())
    if (centroid(back, f).z > centroid(back, top).z) top = f;
  const Vec3 up = back.normal(back.first_corner(top));
  EXPECT_TRUE(near(up, Vec3(0, 0, 1)));
  EXPECT_NEAR(centroid(back, top).z, 3, 1e-12);
  size_t sides = 0;
  for (FaceId f : back.faces()) {
    const Vec3 n = back.normal(back.first_corner(f));
    if (near(n, up) || near(n, -1.0 * up)) continue;
    EXPECT_NEAR(dot(n, up), 0, 1e-12);
    ++sides;
  }
  EXPECT_EQ(sides, 8u);  // four of the cube and the four new side faces
}

TEST(ExportNormals, ExtrudedGltfAndPlyWithVnGetNoZeroAndNoStaleNormal) {
  const Mesh m = extruded_cube_with_vn();
  // glTF: each triangle's vertex normals are its face's.
  const auto tris = gltf_triangles(write_gltf_bytes(m, {}, false, ""));
  ASSERT_EQ(tris.size(), 20u);
  for (const GltfTriangle& t : tris)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(near(t.n[k], triangle_normal(t), 1e-6));
  // PLY: one unit normal per vertex, the smooth one; the cube's untouched corner at
  // (-1, -1, -1) points along the diagonal.
  const Mesh back = read_ply_bytes(write_ply_bytes(m, true, nullptr, UpAxis::z, true), "x.ply").mesh;
  ASSERT_TRUE(back.has_normals());
  for (VertexId v : back.vertices()) {
    const Vec3 n = back.normal(back.corner(v));
    EXPECT_NEAR(length(n), 1, 1e-6);
    const Vec3 p = back.position(v);
    EXPECT_GT(dot(n, p - Vec3(0, 0, 1)), 0);  // outward from the extruded box's middle
    if (p == Vec3(-1, -1, -1)) {
      EXPECT_TRUE(near(n, unit(Vec3(-1, -1, -1))));
    }
  }
}

TEST(ExportNormals, DodecahedronGltfKeepsFlatFaces) {
  const Mesh m = read_mesh(asset("topmod/dodecahedron.obj")).mesh;
  size_t vertices = 0;
  const auto tris = gltf_triangles(write_gltf_bytes(m, {}, false, ""), &vertices);
  ASSERT_EQ(tris.size(), 36u);
  EXPECT_EQ(vertices, 60u);  // five corners per face, none shared: every edge is a crease
  // A face's three triangles (in face order) carry one normal, its face's (the file's
  // six digits leave the faces planar to about 1e-6).
  for (size_t f = 0; f < 12; ++f)
    for (size_t t = 3 * f; t < 3 * f + 3; ++t)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(tris[t].n[k], tris[3 * f].n[0]);
        EXPECT_TRUE(near(tris[t].n[k], triangle_normal(tris[t]), 1e-4));
      }
}

TEST(ExportNormals, SphereIsSmooth) {
  const Mesh m = uv_sphere(32, 16);
  const Mesh back = read_obj_text(write_obj_text(m), "s.obj").mesh;
  ASSERT_TRUE(back.has_normals());
  for (VertexId v : back.vertices()) {
    const Vec3 n = back.normal(back.corner(v));
    for (CornerId c : back.vertex_corners(v)) EXPECT_EQ(back.normal(c), n);  // neighbouring corners share it
    EXPECT_GT(dot(n, back.position(v)), 0.99);
  }
  EXPECT_NE(write_obj_text(m).find("s 1\n"), std::string::npos);
  size_t vertices = 0;
  gltf_triangles(write_gltf_bytes(m, {}, false, ""), &vertices);
  EXPECT_EQ(vertices, m.num_vertices());  // no vertex split
  // A crease below the faces' angle splits them again.
  const Mesh creased = read_obj_text(write_obj_text(m,
                                                    [] {
                                                      WriteOptions o;
                                                      o.crease_angle = 0.5;  // below the pole triangles' 1.1 degrees
                                                      return o;
                                                    }()),
                                     "c.obj")
                           .mesh;
  expect_face_normals_on_corners(creased);
}

TEST(ExportNormals, NoneWritesNoNormals) {
  const Mesh m = extruded_cube_with_vn();
  const std::string obj = write_obj_text(m, mode(NormalsMode::none));
  EXPECT_EQ(obj.find("vn "), std::string::npos);
  EXPECT_EQ(obj.find("s "), std::string::npos);
  EXPECT_FALSE(read_obj_text(obj, "n.obj").mesh.has_normals());
  bool has = true;
  gltf_triangles(write_gltf_bytes(m, mode(NormalsMode::none), false, ""), nullptr, &has);
  EXPECT_FALSE(has);
  EXPECT_EQ(write_ply_bytes(m, true).find("nx"), std::string::npos);
}

TEST(ExportNormals, FlatWritesFaceNormals) {
  const Mesh m = uv_sphere(12, 6);
  const std::string obj = write_obj_text(m, mode(NormalsMode::flat));
  EXPECT_EQ(obj.find("s 1"), std::string::npos);
  expect_face_normals_on_corners(read_obj_text(obj, "f.obj").mesh);
  size_t vertices = 0;
  for (const GltfTriangle& t : gltf_triangles(write_gltf_bytes(m, mode(NormalsMode::flat), false, ""), &vertices))
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(near(t.n[k], triangle_normal(t), 1e-6));
  EXPECT_EQ(vertices, m.num_corners());
  // Smooth: one normal per vertex even on the box, where the crease would split.
  const Mesh box = extruded_cube_with_vn();
  const Mesh back = read_obj_text(write_obj_text(box, mode(NormalsMode::smooth)), "s.obj").mesh;
  for (VertexId v : back.vertices())
    for (CornerId c : back.vertex_corners(v)) EXPECT_EQ(back.normal(c), back.normal(back.corner(v)));
}

TEST(ExportNormals, ObjNormalsReadBackAsWritten) {
  const Mesh m = uv_sphere(10, 7);
  const ShadingNormals expected = shading_normals(m, 30);
  const std::string once = write_obj_text(m);
  const Mesh back = read_obj_text(once, "r.obj").mesh;
  ASSERT_TRUE(back.has_normals());
  ASSERT_EQ(back.num_faces(), m.num_faces());
  for (uint32_t i = 0; i < m.num_faces(); ++i) {
    CornerId a = m.first_corner(face_by_rank(m, i)), b = back.first_corner(face_by_rank(back, i));
    for (uint32_t k = 0; k < m.degree(face_by_rank(m, i)); ++k, a = m.next(a), b = back.next(b))
      EXPECT_EQ(back.normal(b), expected.corner[a.idx]);  // shortest exact numbers: bit for bit
  }
  EXPECT_EQ(write_obj_text(back), once);
}

TEST(ExportNormals, TheOptionIsParsed) {
  WriteOptions o;
  EXPECT_EQ(o.normals, NormalsMode::crease);
  EXPECT_EQ(o.crease_angle, 30);
  EXPECT_TRUE(parse_normals_option("crease=45.5", o));
  EXPECT_EQ(o.normals, NormalsMode::crease);
  EXPECT_EQ(o.crease_angle, 45.5);
  EXPECT_TRUE(parse_normals_option("flat", o));
  EXPECT_EQ(o.normals, NormalsMode::flat);
  EXPECT_TRUE(parse_normals_option("none", o));
  EXPECT_EQ(o.normals, NormalsMode::none);
  for (const char* bad : {"", "crease", "crease=", "crease=-1", "crease=181", "crease=3x", "Smooth", "crease=nan"})
    EXPECT_FALSE(parse_normals_option(bad, o)) << bad;
  EXPECT_EQ(o.normals, NormalsMode::none);  // untouched by a refusal
}

}  // namespace
}  // namespace topmod::testing

namespace topmod::testing {
namespace {

// Two quads sharing the edge x = 0, the second bent down by 10 degrees (below the default
// crease angle of 30), each in the smoothing group given ("off" or a number; empty: no
// `s` statement at all).
//
//   (-1,0,1)---(0,0,1)---(cos10, -sin10, 1)
//      |   A     |     B      |
//   (-1,0,0)---(0,0,0)---(cos10, -sin10, 0)
std::string bent_quads(const std::string& a, const std::string& b) {
  const double c = std::cos(10 * std::numbers::pi / 180), s = std::sin(10 * std::numbers::pi / 180);
  std::string text = "v -1 0 0\nv 0 0 0\nv 0 0 1\nv -1 0 1\nv " + std::to_string(c) + " " + std::to_string(-s) +
                     " 0\nv " + std::to_string(c) + " " + std::to_string(-s) + " 1\n";
  text += (a.empty() ? "" : "s " + a + "\n") + std::string("f 1 2 3 4\n");
  text += (b.empty() ? "" : "s " + b + "\n") + std::string("f 2 5 6 3\n");
  return text;
}

// The normals of A's and B's corners at the shared vertex 2 (0, 0, 0).
std::pair<Vec3, Vec3> normals_at_the_shared_edge(const Mesh& m) {
  const ShadingNormals n = shading_normals(m, 30);
  Vec3 at[2];
  for (FaceId f : m.faces()) {
    if (m.is_boundary(f)) continue;
    for (CornerId c : m.face_corners(f))
      if (m.position(m.vertex(c)) == Vec3(0, 0, 0)) at[rank_of(m, f)] = n.corner[c.idx];
  }
  return {at[0], at[1]};
}

TEST(SmoothingGroups, DifferentGroupsSplitTheNormalsWhereTheAngleAloneWouldNot) {
  // No `s`, or both in group 1: one smooth normal across the 10-degree bend.
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"", ""}, {"1", "1"}}) {
    const Mesh m = read_obj_text(bent_quads(a, b), "bent.obj").mesh;
    EXPECT_EQ(m.has_smoothing_groups(), !a.empty());
    const auto [na, nb] = normals_at_the_shared_edge(m);
    EXPECT_TRUE(near(na, nb)) << a << "/" << b;
    EXPECT_FALSE(near(na, face_normal(m, face_by_rank(m, 0)), 1e-3));  // averaged, not A's own
  }
  // Groups 1 and 2, or B off: split at the shared edge, each side its own face's normal.
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"1", "2"}, {"1", "off"}, {"off", "0"}}) {
    const Mesh m = read_obj_text(bent_quads(a, b), "bent.obj").mesh;
    ASSERT_TRUE(m.has_smoothing_groups());
    const auto [na, nb] = normals_at_the_shared_edge(m);
    EXPECT_FALSE(near(na, nb, 1e-3)) << a << "/" << b;
    EXPECT_TRUE(near(na, face_normal(m, face_by_rank(m, 0)))) << a << "/" << b;
    EXPECT_TRUE(near(nb, face_normal(m, face_by_rank(m, 1)))) << a << "/" << b;
  }
}

TEST(SmoothingGroups, WrittenBackReadBackAndCarriedByTheCoreOperators) {
  Mesh m = read_obj_text(bent_quads("1", "off"), "bent.obj").mesh;
  ASSERT_EQ(m.smoothing_group(face_by_rank(m, 0)), 1u);
  ASSERT_EQ(m.smoothing_group(face_by_rank(m, 1)), 0u);
  // OBJ: the groups as they were, whatever the normals mode.
  for (NormalsMode n : {NormalsMode::none, NormalsMode::crease}) {
    const std::string text = write_obj_text(m, mode(n));
    EXPECT_NE(text.find("s 1\nf "), std::string::npos) << text;
    EXPECT_NE(text.find("s off\nf "), std::string::npos) << text;
    const Mesh back = read_obj_text(text, "back.obj").mesh;
    EXPECT_EQ(back.smoothing_group(face_by_rank(back, 0)), 1u);
    EXPECT_EQ(back.smoothing_group(face_by_rank(back, 1)), 0u);
  }
  // .dlfl: kept exactly.
  const Mesh from_dlfl = read_dlfl_text(write_dlfl_text(m), "bent.dlfl").mesh;
  EXPECT_EQ(from_dlfl.face_smoothing_records(), m.face_smoothing_records());
  // A chord across A splits it: both halves stay in group 1.
  const FaceId a = face_by_rank(m, 0);
  const CornerId c0 = m.first_corner(a);
  const InsertEdgeResult cut = m.insert_edge(c0, m.next(m.next(c0)));
  ASSERT_TRUE(cut.split);
  EXPECT_EQ(m.smoothing_group(m.face(cut.c1_copy)), 1u);
  EXPECT_EQ(m.smoothing_group(m.face(cut.c2_copy)), 1u);
}

TEST(SmoothingGroups, ABadGroupIsAnErrorNamingTheLine) {
  EXPECT_EQ(io_error([] { read_obj_text(bent_quads("1", "smooth"), "bad.obj"); }),
            "bad.obj:9: smoothing group: expected a number or 'off', found 'smooth'");
}

}  // namespace
}  // namespace topmod::testing
