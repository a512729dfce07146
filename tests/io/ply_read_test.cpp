// The PLY reader: round trips through the writer, hand-made files in every encoding
// with extra elements and properties, normals and texture coordinates, every refusal
// with its exact message; and the Z-up convention of STL and PLY (Blender, when
// installed, stands the files upright).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "dlfl/geometry.h"
#include "export_test_tools.h"
#include "io/export.h"

namespace topmod {
namespace {

using namespace testing;

std::vector<std::pair<std::string, Mesh>> ply_meshes() {
  return {{"cube", cube_mesh()}, {"prism", prism_mesh(6)}, {"torus", torus_mesh(6, 5)}, {"genus3", genus3_mesh()}};
}

// What a float file keeps of a position.
Vec3 as_floats(const Vec3& p) { return Vec3(double(float(p.x)), double(float(p.y)), double(float(p.z))); }

// The vertex ranks of each face, walking from its first corner.
std::vector<std::vector<uint32_t>> face_lists(const Mesh& m) {
  std::vector<std::vector<uint32_t>> out;
  for (FaceId f : m.faces()) {
    std::vector<uint32_t> l;
    for (CornerId c : m.face_corners(f)) l.push_back(uint32_t(rank_of(m, m.vertex(c))));
    out.push_back(l);
  }
  return out;
}

TEST(PlyRead, WriterOutputComesBackExactlyInBothEncodingsAndAxes) {
  for (bool ascii : {false, true})
    for (UpAxis up : {UpAxis::z, UpAxis::y})
      for (auto& [name, m] : ply_meshes()) {
        SCOPED_TRACE(name + (ascii ? " ascii" : " binary") + (up == UpAxis::z ? " z-up" : " y-up"));
        ReadOptions ro;
        ro.up = up;
        const ReadResult r = read_ply_bytes(write_ply_bytes(m, ascii, nullptr, up), name + ".ply", ro);
        ASSERT_VALID(r.mesh);
        EXPECT_EQ(counts(r.mesh), counts(m));
        EXPECT_TRUE(r.warnings.empty());
        ASSERT_EQ(r.mesh.num_vertices(), m.num_vertices());
        std::vector<Vec3> want, got;
        for (VertexId v : m.vertices()) want.push_back(as_floats(m.position(v)));
        for (VertexId v : r.mesh.vertices()) got.push_back(r.mesh.position(v));
        EXPECT_EQ(got, want);  // bit for bit: the turn to Z-up and back loses nothing
        EXPECT_EQ(face_lists(r.mesh), face_lists(m));
      }
}

TEST(PlyRead, ReadMeshAndWriteMeshChooseItByExtension) {
  const std::string dir = scratch_dir("ply_read_files");
  const Mesh m = genus3_mesh();
  for (bool ascii : {false, true}) {
    const std::string path = dir + (ascii ? "/g-ascii.PLY" : "/g.ply");
    WriteOptions o;
    o.ascii = ascii;
    EXPECT_TRUE(write_mesh(path, m, o).empty());
    const ReadResult r = read_mesh(path);
    ASSERT_VALID(r.mesh);
    EXPECT_EQ(counts(r.mesh), counts(m));
    EXPECT_EQ(counts(r.mesh).genus, 3);
  }
}

// Z-up on disk: the file's z is the mesh's y; read back, positions are equal.
TEST(PlyRead, StlAndPlyAreZUpAndRoundTripEqual) {
  Mesh tall = cube_mesh();
  for (VertexId v : tall.vertices()) {
    const Vec3 p = tall.position(v);
    tall.set_position(v, Vec3(p.x, 3 * p.y + 0.5, p.z * 0.25));
  }
  const std::string dir = scratch_dir("ply_read_z_up");
  for (const char* ext : {".stl", ".ply"})
    for (bool ascii : {false, true}) {
      SCOPED_TRACE(std::string(ext) + (ascii ? " ascii" : " binary"));
      const std::string path = dir + "/tall" + (ascii ? "-ascii" : "") + ext;
      WriteOptions o;
      o.ascii = ascii;
      write_mesh(path, tall, o);
      // In the file: z spans the mesh's y (-2.5 .. 3.5), y the mesh's -z.
      double zmin = 1e9, zmax = -1e9, ymax = -1e9;
      if (std::string(ext) == ".stl") {
        for (const StlTriangle& t : read_stl_triangles(read_file(path), path))
          for (const Vec3& p : t.p) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z), ymax = std::max(ymax, p.y);
      } else {
        ReadOptions as_is;
        as_is.up = UpAxis::y;
        const ReadResult raw = read_mesh(path, as_is);
        for (VertexId v : raw.mesh.vertices()) {
          const Vec3& p = raw.mesh.position(v);
          zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z), ymax = std::max(ymax, p.y);
        }
      }
      EXPECT_EQ(zmin, -2.5);
      EXPECT_EQ(zmax, 3.5);
      EXPECT_EQ(ymax, 0.25);
      const ReadResult r = read_mesh(path);
      ASSERT_VALID(r.mesh);
      std::vector<Vec3> want, got;
      for (VertexId v : tall.vertices()) want.push_back(tall.position(v));
      for (VertexId v : r.mesh.vertices()) got.push_back(r.mesh.position(v));
      auto less = [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
      std::sort(want.begin(), want.end(), less);
      std::sort(got.begin(), got.end(), less);
      EXPECT_EQ(got, want);
      // --up y: the file holds the mesh's own axes.
      o.up = UpAxis::y;
      write_mesh(path, tall, o);
      ReadOptions y;
      y.up = UpAxis::y;
      const ReadResult ry = read_mesh(path, y);
      double ytop = -1e9;
      for (VertexId v : ry.mesh.vertices()) ytop = std::max(ytop, ry.mesh.position(v).y);
      EXPECT_EQ(ytop, 3.5);
    }
}

// ---- hand-made files ----

// A cube as ASCII PLY with what other programs add: comments, obj_info, colours, an
// extra list in the vertex element, a property before the face list, and elements
// before and after the faces.
std::string extra_ascii_cube() {
  return "ply\r\n"
         "format ascii 1.0\n"
         "comment made by hand\n"
         "obj_info nothing to see\n"
         "element camera 1\n"
         "property float view_px\n"
         "property list uchar float params\n"
         "element vertex 8\n"
         "property double x\n"
         "property uchar red\n"
         "property uchar green\n"
         "property uchar blue\n"
         "property uchar alpha\n"
         "property float y\n"
         "property list int short junk\n"
         "property float z\n"
         "property float confidence\n"
         "element face 6\n"
         "property uchar flags\n"
         "property list uint8 uint32 vertex_index\n"
         "property list uchar float texcoord\n"
         "element edge 2\n"
         "property int vertex1\n"
         "property int vertex2\n"
         "end_header\n"
         "1.5 3 1 2 3\n"
         "1 255 0 0 255 1 0 1 0.5\n"
         "1 0 255 0 255 1 2 7 7 -1 0.5\n"
         "-1 0 0 255 255 1 0 -1 0.5\n"
         "-1 9 9 9 9 1 0 1 0.5\n"
         "1 0 0 0 0 -1 1 -5 1 0.5\n"
         "1 0 0 0 0 -1 0 -1 0.5\n"
         "-1 0 0 0 0 -1 0 -1 0.5\n"
         "-1 0 0 0 0 -1 0 1 0.5\n"
         "7 4 0 1 2 3 0\n"
         "7 4 4 5 1 0 2 0.5 0.5\n"
         "7 4 5 6 2 1 0\n"
         "7 4 6 7 3 2 0\n"
         "7 4 7 4 0 3 0\n"
         "7 4 7 6 5 4 0\n"
         "0 1\n"
         "1 2\n";
}

TEST(PlyRead, ExtraElementsAndPropertiesAreSkippedByTheirTypes) {
  ReadOptions y;
  y.up = UpAxis::y;
  const ReadResult r = read_ply_bytes(extra_ascii_cube(), "extra.ply", y);
  ASSERT_VALID(r.mesh);
  EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(r.mesh.position(VertexId{0}), Vec3(1, 1, 1));
  EXPECT_EQ(r.mesh.position(VertexId{1}), Vec3(1, 1, -1));
  EXPECT_EQ(r.mesh.position(VertexId{7}), Vec3(-1, -1, 1));
  EXPECT_FALSE(r.mesh.has_texcoords());
  EXPECT_FALSE(r.mesh.has_normals());
  EXPECT_EQ(face_lists(r.mesh), face_lists(cube_mesh()));
}

// Binary writing by hand, either byte order.
struct Bin {
  bool big;
  std::string bytes;
  template <class T>
  Bin& put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    if (big) std::reverse(b, b + sizeof v);
    bytes.append(b, sizeof v);
    return *this;
  }
};

// A cube, big-endian or little: double positions, uint list counts and ushort indices,
// with normals and s t texture coordinates per vertex, and an extra element.
std::string binary_cube(bool big) {
  Bin b{big, std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                 " 1.0\n"
                 "element vertex 8\n"
                 "property float64 x\nproperty float64 y\nproperty float64 z\n"
                 "property float nx\nproperty float ny\nproperty float nz\n"
                 "property short s\nproperty int8 t\n"
                 "element face 6\n"
                 "property list uint ushort vertex_indices\n"
                 "property list ushort double weights\n"
                 "element tail 1\nproperty uint16 n\n"
                 "end_header\n"};
  const Mesh cube = cube_mesh();
  int i = 0;
  for (VertexId v : cube.vertices()) {
    const Vec3 p = cube.position(v);
    b.put(p.x).put(p.y).put(p.z);
    b.put(float(p.x)).put(float(p.y)).put(float(p.z));  // the vertex's direction, as a normal
    b.put(int16_t(i)).put(int8_t(-i));
    ++i;
  }
  for (const auto& f : face_lists(cube)) {
    b.put(uint32_t(f.size()));
    for (uint32_t x : f) b.put(uint16_t(x));
    b.put(uint16_t(1)).put(2.5);
  }
  b.put(uint16_t(7));
  return b.bytes;
}

TEST(PlyRead, BinaryOfEitherByteOrderWithNormalsAndTextureCoordinates) {
  const Mesh cube = cube_mesh();
  for (bool big : {true, false}) {
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    const ReadResult r = read_ply_bytes(binary_cube(big), "bin.ply");
    ASSERT_VALID(r.mesh);
    EXPECT_EQ(counts(r.mesh), (Counts{8, 12, 6, 1, 0}));
    EXPECT_EQ(face_lists(r.mesh), face_lists(cube));
    ASSERT_TRUE(r.mesh.has_texcoords());
    ASSERT_TRUE(r.mesh.has_normals());
    // Z-up by default: the file's (x, y, z) is the mesh's (x, z, -y), normals too; every
    // corner of a vertex has the vertex's texture coordinate.
    for (VertexId v : r.mesh.vertices()) {
      const Vec3 q = cube.position(VertexId{v.idx});
      EXPECT_EQ(r.mesh.position(v), Vec3(q.x, q.z, -q.y));
    }
    for (FaceId f : r.mesh.faces())
      for (CornerId c : r.mesh.face_corners(f)) {
        const uint32_t v = uint32_t(rank_of(r.mesh, r.mesh.vertex(c)));
        EXPECT_EQ(r.mesh.texcoord(c).u, double(v));
        EXPECT_EQ(r.mesh.texcoord(c).v, -double(v));
        EXPECT_EQ(r.mesh.normal(c), r.mesh.position(r.mesh.vertex(c)));
      }
  }
  // The same in ASCII, with u v names.
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property float u\nproperty float v\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n0 0 1 0.5 0.5\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const ReadResult t = read_ply_bytes(ascii, "uv.ply");
  ASSERT_VALID(t.mesh);
  EXPECT_EQ(counts(t.mesh), (Counts{4, 6, 4, 1, 0}));
  ASSERT_TRUE(t.mesh.has_texcoords());
  EXPECT_FALSE(t.mesh.has_normals());
  for (FaceId f : t.mesh.faces())
    for (CornerId c : t.mesh.face_corners(f))
      if (rank_of(t.mesh, t.mesh.vertex(c)) == 3) {
        EXPECT_EQ(t.mesh.texcoord(c).u, 0.5);
      }
}

// ---- refusals: one line each, naming the line (header, ASCII) or the record ----

std::string ascii_tri(const std::string& vertex_count, const std::string& body,
                      const std::string& face_decl = "property list uchar int vertex_indices\n") {
  return "ply\nformat ascii 1.0\nelement vertex " + vertex_count +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n" + face_decl + "end_header\n" + body;
}
const char* const kTriBody = "0 0 0\n1 0 0\n0 1 0\n";

std::string binary_header(const std::string& elements) {
  return "ply\nformat binary_little_endian 1.0\n" + elements + "end_header\n";
}

TEST(PlyRead, HostileCountsAreRefusedBeforeAllocating) {
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("1000000000000", kTriBody), "big.ply"); }),
            "big.ply:3: element 'vertex' declares 1000000000000 records of at least 6 bytes (as text), more than "
            "the 18 bytes left in the file");
  const std::string vdecl =
      "element vertex 4611686018427387904\nproperty float x\nproperty float y\nproperty float z\n";
  EXPECT_EQ(io_error([&] { read_ply_bytes(binary_header(vdecl) + std::string(24, '\0'), "huge.ply"); }),
            "huge.ply:3: element 'vertex' declares 4611686018427387904 records of at least 12 bytes, more than the "
            "24 bytes left in the file");
  // A skipped element is checked the same way.
  EXPECT_EQ(io_error([] {
              read_ply_bytes(binary_header("element junk 99999\nproperty double a\n") + std::string(16, '\0'), "j.ply");
            }),
            "j.ply:3: element 'junk' declares 99999 records of at least 8 bytes, more than the 16 bytes left in the "
            "file");
  // A list's length, binary and ASCII.
  Bin b{false, binary_header("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uint int vertex_indices\n")};
  for (int i = 0; i < 9; ++i) b.put(0.0f);
  b.put(uint32_t(0xFFFFFFFFu)).put(int32_t(0));
  EXPECT_EQ(io_error([&] { read_ply_bytes(b.bytes, "list.ply"); }),
            "list.ply: face 0: list 'vertex_indices' claims 4294967295 items, more than the 4 bytes left in the file "
            "can hold");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", std::string(kTriBody) + "200 0 1 2\n"), "l.ply"); }),
            "l.ply:13: face 0: list 'vertex_indices' claims 200 items, more than the 7 bytes left in the file can "
            "hold");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("-3", kTriBody), "neg.ply"); }),
            "neg.ply:3: element 'vertex': the count -3 is negative");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3x", kTriBody), "nan.ply"); }),
            "nan.ply:3: element 'vertex': the count '3x' is not a whole number");
}

TEST(PlyRead, BadIndicesAndFacesAreRefusedWithTheirLineOrRecord) {
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", std::string(kTriBody) + "3 0 1 3\n"), "r.ply"); }),
            "r.ply:13: face 0: vertex index 3 is out of range: the file has 3 vertices (0 to 2)");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", std::string(kTriBody) + "3 0 -1 2\n"), "n.ply"); }),
            "n.ply:13: face 0: vertex index -1 is negative");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", std::string(kTriBody) + "2 0 1\n"), "two.ply"); }),
            "two.ply:13: face 0: a face needs at least 3 vertices, this one has 2");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", std::string(kTriBody) + "3 0 1 two\n"), "w.ply"); }),
            "w.ply:13: face 0: vertex index 2: 'two' is not a whole number (declared int)");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", "0 0 0\n1 0 0\n0 1 zero\n3 0 1 2\n"), "c.ply"); }),
            "c.ply:12: vertex 2: property 'z': 'zero' is not a number");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", std::string(kTriBody) + "300 0 1 2\n"), "u8.ply"); }),
            "u8.ply:13: face 0: the length of list 'vertex_indices': 300 does not fit the declared type uchar");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", "0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n"), "f.ply"); }),
            "f.ply:12: vertex 2: the position has a coordinate that is not a finite number (NaN or infinity)");
  // Binary: the record's number, no line.
  Bin b{true,
        "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"};
  for (int i = 0; i < 9; ++i) b.put(float(i % 4 == 0));
  b.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2));
  b.put(uint8_t(3)).put(int32_t(0)).put(int32_t(-7)).put(int32_t(1));
  EXPECT_EQ(io_error([&] { read_ply_bytes(b.bytes, "b.ply"); }), "b.ply: face 1: vertex index -7 is negative");
}

TEST(PlyRead, TruncatedFilesAndBadHeadersAreRefused) {
  const std::string whole = write_ply_bytes(cube_mesh(), false);
  // Cut inside the last face (1 + 4 * 4 bytes): its list can no longer be whole; cut
  // before it: the file ends before its list's length.
  EXPECT_EQ(io_error([&] { read_ply_bytes(whole.substr(0, whole.size() - 3), "cut.ply"); }),
            "cut.ply: face 5: list 'vertex_indices' claims 4 items, more than the 13 bytes left in the file can hold");
  EXPECT_EQ(io_error([&] { read_ply_bytes(whole.substr(0, whole.size() - 17), "cut.ply"); }),
            "cut.ply: face 5: the file ends before the length of list 'vertex_indices' (face 5 of 6)");
  const std::string text = write_ply_bytes(cube_mesh(), true);
  EXPECT_EQ(io_error([&] { read_ply_bytes(text.substr(0, text.size() - 2), "cut.ply"); }),
            "cut.ply:24: face 5: the file ends before vertex index 3 (face 5 of 6)");
  EXPECT_EQ(io_error([&] { read_ply_bytes(whole.substr(0, 80), "hdr.ply"); }),
            "hdr.ply:5: the header ends without an 'end_header' line (the file is cut short or not a PLY file)");
  EXPECT_EQ(io_error([] { read_ply_bytes("", "e.ply"); }), "e.ply: the file is empty: expected a PLY header");
  EXPECT_EQ(io_error([] { read_ply_bytes("solid x\nfacet\n", "s.ply"); }),
            "s.ply:1: not a PLY file: it does not start with a line 'ply'");
  EXPECT_EQ(io_error([] { read_ply_bytes("ply\nformat binary_middle_endian 1.0\nend_header\n", "m.ply"); }),
            "m.ply:2: unknown PLY format 'binary_middle_endian' (known: ascii, binary_little_endian, "
            "binary_big_endian)");
  EXPECT_EQ(io_error([] { read_ply_bytes("ply\nformat ascii 2.0\nend_header\n", "v.ply"); }),
            "v.ply:2: unsupported PLY version '2.0' (known: 1.0)");
  EXPECT_EQ(io_error([] { read_ply_bytes("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "p.ply"); }),
            "p.ply:3: a property before any 'element' line");
  EXPECT_EQ(io_error([] { read_ply_bytes("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\n", "t.ply"); }),
            "t.ply:4: unknown property type 'real' (known: char, uchar, short, ushort, int, uint, float, double, "
            "int8 .. float64)");
  EXPECT_EQ(io_error([] {
              read_ply_bytes("ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n",
                             "lc.ply");
            }),
            "lc.ply:4: the count type of list 'vertex_indices' is 'float', not an integer type");
  EXPECT_EQ(io_error([] { read_ply_bytes("ply\nformat ascii 1.0\nelemnt vertex 1\nend_header\n", "k.ply"); }),
            "k.ply:3: unknown header line 'elemnt' (known: format, element, property, comment, end_header)");
  EXPECT_EQ(io_error([] { read_ply_bytes("ply\nelement vertex 0\nend_header\n", "nf.ply"); }),
            "nf.ply:3: the header has no 'format' line");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", kTriBody, "property list uchar int corners\n"), "nl.ply"); }),
            "nl.ply:7: element 'face' has no list property 'vertex_indices' (or 'vertex_index')");
  EXPECT_EQ(io_error([] {
              read_ply_bytes(
                  "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                  "end_header\n0 0\n",
                  "nz.ply");
            }),
            "nz.ply:3: element 'vertex' has no property 'z'");
  EXPECT_EQ(io_error([] { read_ply_bytes(ascii_tri("3", kTriBody, ""), "nofaces.ply"); }),
            "nofaces.ply: the file holds no faces (only 3 vertices): a mesh needs at least one face");
}

// Blender's STL and PLY importers take files as Z-up, so the mesh's up (Y, here its
// tall side) must come out as Blender's Z.
TEST(PlyRead, BlenderStandsStlAndPlyUpright) {
  Mesh tall = cube_mesh();
  for (VertexId v : tall.vertices()) {
    const Vec3 p = tall.position(v);
    tall.set_position(v, Vec3(p.x, 4 * p.y, p.z));
  }
  const std::string dir = scratch_dir("ply_read_blender");
  write_mesh(dir + "/tall.stl", tall);
  write_mesh(dir + "/tall.ply", tall);
  const std::string script = dir + "/extent.py";
  write_file_atomically(script,
                        "import bpy, sys\n"
                        "for path in sys.argv[sys.argv.index('--') + 1:]:\n"
                        "    bpy.ops.wm.read_factory_settings(use_empty=True)\n"
                        "    stl = path.endswith('.stl')\n"
                        "    op = getattr(bpy.ops.wm, 'stl_import' if stl else 'ply_import', None)\n"
                        "    try:\n"
                        "        op(filepath=path)\n"
                        "    except (AttributeError, TypeError, RuntimeError):\n"
                        "        (bpy.ops.import_mesh.stl if stl else bpy.ops.import_mesh.ply)(filepath=path)\n"
                        "    ob = [o for o in bpy.context.scene.objects if o.type == 'MESH'][0]\n"
                        "    vs = [ob.matrix_world @ v.co for v in ob.data.vertices]\n"
                        "    ext = [max(v[k] for v in vs) - min(v[k] for v in vs) for k in range(3)]\n"
                        "    print('EXTENT', path[-3:], ' '.join('%g' % e for e in ext))\n");
  const CommandResult r =
      run_blender(TOPMOD_BLENDER, script, shell_quote(dir + "/tall.stl") + " " + shell_quote(dir + "/tall.ply"), dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("EXTENT stl 2 2 8"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("EXTENT ply 2 2 8"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace topmod
