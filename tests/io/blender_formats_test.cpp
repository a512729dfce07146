// A model made by Blender arrives whole from every format, goes through the remeshers
// with its holes kept, and arrives whole in Blender again.
//
// Blender makes Suzanne in the test and writes her as OBJ, glTF (.glb), STL and PLY;
// topmod-cli reads each file, runs catmull-clark or doo-sabin and writes the result in
// the same format; Blender imports every result. The expected counts are derived from
// the input's counts below, and Blender's own Subdivision Surface of Suzanne gives the
// Catmull-Clark ones a second time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "dlfl/validate.h"
#include "export_test_tools.h"
#include "io/mesh_io.h"
#include "io_test_util.h"

namespace topmod {
namespace {

using testing::CommandResult;
using testing::run_blender;
using testing::run_command;
using testing::scratch_dir;
using testing::shell_quote;

// The lines "WORD NAME FIELDS..." a Blender script printed, by NAME: `read` takes the
// fields from the rest of the line into a Report and says whether they were all there.
template <class Report, class Read>
std::map<std::string, Report> parse_reports(const std::string& output, const std::string& word, Read read) {
  std::map<std::string, Report> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string first, name;
    Report r;
    if (ls >> first && first == word && ls >> name && read(ls, r)) out[name] = r;
  }
  return out;
}

// What Blender reports of a mesh: "COUNTS TAG V E F BOUNDARY_EDGES".
struct BlenderCounts {
  long V = -1, E = -1, F = -1, boundary_edges = -1;
};
std::map<std::string, BlenderCounts> parse_counts(const std::string& output) {
  return parse_reports<BlenderCounts>(output, "COUNTS", [](std::istream& in, BlenderCounts& c) {
    return bool(in >> c.V >> c.E >> c.F >> c.boundary_edges);
  });
}

// Makes Suzanne and writes her in every format (Blender's default axes: OBJ and glTF
// Y-up, STL and PLY Z-up), then reports her counts and those of her Subdivision
// Surface (one level, limit surface off, boundary smooth "All").
constexpr const char* kMakeSuzanne = R"PY(
import bpy, bmesh, sys
out = sys.argv[sys.argv.index('--') + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_monkey_add()
ob = bpy.context.active_object
bpy.ops.wm.obj_export(filepath=out + '/suzanne.obj', export_uv=False, export_normals=False,
                      export_materials=False, export_triangulated_mesh=False)
bpy.ops.export_scene.gltf(filepath=out + '/suzanne.glb', export_format='GLB', export_materials='NONE')
bpy.ops.export_mesh.stl(filepath=out + '/suzanne.stl', ascii=False)
bpy.ops.export_mesh.ply(filepath=out + '/suzanne.ply', use_normals=False, use_uv_coords=False, use_colors=False)
def report(tag, me):
    bm = bmesh.new()
    bm.from_mesh(me)
    print('COUNTS', tag, len(bm.verts), len(bm.edges), len(bm.faces), sum(1 for e in bm.edges if e.is_boundary))
report('suzanne', ob.data)
sub = ob.modifiers.new('subdivision', 'SUBSURF')
sub.levels = 1
sub.use_limit_surface = False
sub.boundary_smooth = 'ALL'
report('suzanne-subsurf', ob.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh())
)PY";

// Imports each file given and reports its counts, tagged by the file's name. glTF and
// STL store triangles with vertices of their own (glTF splits them where normals
// differ, STL repeats them per triangle), so those are welded at 1e-5 first, as a
// user would, for the boundary edges to be counted.
constexpr const char* kImportAll = R"PY(
import bpy, bmesh, os, sys
import numpy
if not hasattr(numpy, 'bool'):
    numpy.bool = bool  # Blender 3.4's glTF importer still uses it
for path in sys.argv[sys.argv.index('--') + 1:]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    ext = os.path.splitext(path)[1]
    if ext == '.obj':
        bpy.ops.wm.obj_import(filepath=path)
    elif ext == '.glb':
        bpy.ops.import_scene.gltf(filepath=path)
    elif ext == '.stl':
        bpy.ops.import_mesh.stl(filepath=path)
    else:
        bpy.ops.import_mesh.ply(filepath=path)
    obs = [o for o in bpy.context.scene.objects if o.type == 'MESH']
    bm = bmesh.new()
    for o in obs:
        bm.from_mesh(o.data)
    if ext in ('.glb', '.stl'):
        bmesh.ops.remove_doubles(bm, verts=bm.verts, dist=1e-5)
    print('COUNTS', os.path.basename(path), len(bm.verts), len(bm.edges), len(bm.faces),
          sum(1 for e in bm.edges if e.is_boundary))
)PY";

// The mesh as written (boundary faces left out): its counts as Blender would count them.
struct WrittenCounts {
  long V = 0, E = 0, F = 0, boundary_edges = 0, triangles = 0, boundary_loops = 0;
  long valence2 = 0;  // vertices with two edges (on a rim: one written face and the hole)
};
WrittenCounts written_counts(const Mesh& m) {
  WrittenCounts c;
  c.V = long(m.num_vertices());
  for (VertexId v : m.vertices()) c.valence2 += m.valence(v) == 2;
  for (FaceId f : m.faces()) {
    if (m.is_boundary(f)) {
      c.boundary_edges += m.degree(f);
      ++c.boundary_loops;
    } else {
      ++c.F;
      c.triangles += long(m.degree(f)) - 2;
    }
  }
  c.E = long(m.num_edges());
  return c;
}

std::vector<Vec3> sorted_positions(const Mesh& m) {
  std::vector<Vec3> p;
  for (VertexId v : m.vertices()) p.push_back(m.position(v));
  std::sort(p.begin(), p.end(),
            [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
  return p;
}

// Every position of `a` within `tolerance` of one of `b`'s and back (sizes equal).
bool same_point_sets(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tolerance) {
  if (a.size() != b.size()) return false;
  auto covered = [tolerance](const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
    for (const Vec3& p : from) {
      bool found = false;
      for (const Vec3& q : to)
        if (std::abs(p.x - q.x) <= tolerance && std::abs(p.y - q.y) <= tolerance && std::abs(p.z - q.z) <= tolerance) {
          found = true;
          break;
        }
      if (!found) return false;
    }
    return true;
  };
  return covered(a, b) && covered(b, a);
}

TEST(BlenderFormats, SuzanneFromEveryFormatThroughTheRemeshersAndBack) {
  const std::string dir = scratch_dir("blender_formats_suzanne");
  write_file_atomically(dir + "/make.py", kMakeSuzanne);
  const CommandResult made = run_blender(TOPMOD_BLENDER, dir + "/make.py", shell_quote(dir), dir);
  ASSERT_EQ(made.status, 0) << made.output;
  const auto blender = parse_counts(made.output);
  ASSERT_TRUE(blender.count("suzanne") && blender.count("suzanne-subsurf")) << made.output;
  const BlenderCounts suzanne = blender.at("suzanne");

  // Read from OBJ, Suzanne is Blender's mesh exactly: her quads and triangles, her two
  // eyes and the head with their 42 boundary edges in 4 loops, and her two pairs of
  // coincident vertices kept apart.
  const ReadResult from_obj = read_mesh(dir + "/suzanne.obj");
  const WrittenCounts obj = written_counts(from_obj.mesh);
  EXPECT_EQ(obj.V, suzanne.V);
  EXPECT_EQ(obj.E, suzanne.E);
  EXPECT_EQ(obj.F, suzanne.F);
  EXPECT_EQ(obj.boundary_edges, suzanne.boundary_edges);
  EXPECT_EQ(obj.boundary_loops, 4);
  const long quads = obj.triangles - obj.F;  // a quad is two triangles, a triangle one
  EXPECT_EQ(obj.valence2, 1);                // one rim vertex of the head has a single face

  // The other formats hold the same surface: PLY Blender's polygons, glTF and STL their
  // triangles (each quad split by a diagonal: one more edge, one more face), all with the
  // same vertices where they are, the coincident pairs split apart again by the weld.
  const std::vector<Vec3> obj_positions = sorted_positions(from_obj.mesh);
  std::map<std::string, WrittenCounts> input{{".obj", obj}};
  for (const std::string ext : {".glb", ".stl", ".ply"}) {
    SCOPED_TRACE(ext);
    const ReadResult r = read_mesh(dir + "/suzanne" + ext);
    EXPECT_TRUE(validate(r.mesh).ok());
    const WrittenCounts c = input[ext] = written_counts(r.mesh);
    const bool triangles = ext != ".ply";
    EXPECT_EQ(c.V, obj.V);
    EXPECT_EQ(c.E, obj.E + (triangles ? quads : 0));
    EXPECT_EQ(c.F, triangles ? obj.triangles : obj.F);
    EXPECT_EQ(c.boundary_edges, obj.boundary_edges);
    EXPECT_EQ(c.boundary_loops, obj.boundary_loops);
    EXPECT_TRUE(same_point_sets(sorted_positions(r.mesh), obj_positions, 1e-5)) << "the positions moved";
  }

  // Through the remeshers with topmod-cli, written back in the same format.
  std::vector<std::string> outputs;
  for (const std::string op : {"catmull-clark", "doo-sabin"})
    for (const std::string ext : {".obj", ".glb", ".stl", ".ply"}) {
      const std::string out = dir + "/" + op + ext;
      const CommandResult r = run_command("'" TOPMOD_BINARY_DIR "/topmod-cli' " + shell_quote(dir + "/suzanne" + ext) +
                                          " --op " + op + " -o " + shell_quote(out));
      ASSERT_EQ(r.status, 0) << op << ext << ": " << r.output;
      outputs.push_back(out);
    }
  write_file_atomically(dir + "/import.py", kImportAll);
  std::string args;
  for (const auto& o : outputs) args.append(" ").append(shell_quote(o));
  const CommandResult imported = run_blender(TOPMOD_BLENDER, dir + "/import.py", args, dir);
  ASSERT_EQ(imported.status, 0) << imported.output;
  const auto back = parse_counts(imported.output);

  for (const std::string ext : {".obj", ".glb", ".stl", ".ply"}) {
    SCOPED_TRACE(ext);
    const bool triangles = ext == ".glb" || ext == ".stl";
    // The input as this format gave it to the remeshers.
    const WrittenCounts& in = input.at(ext);
    const long V = in.V, E = in.E, F = in.F, B = in.boundary_edges;
    const long corners = 2 * E - B;  // corners of the written faces
    // Blender counts the edges of the triangles glTF and STL hold: a face of degree d
    // adds d - 3 diagonals to its own d sides.
    auto diagonals = [triangles](long face_corners, long faces) { return triangles ? face_corners - 3 * faces : 0; };

    // Catmull-Clark: a face point per face, an edge point per edge, the vertices moved;
    // a quad per corner of a written face. Every edge is split, the boundary too, and
    // each face adds an edge per corner: E' = 2E + corners. The boundary faces are not
    // subdivided, so the holes have twice the edges: 2B.
    ASSERT_TRUE(back.count("catmull-clark" + ext)) << imported.output;
    const BlenderCounts cc = back.at("catmull-clark" + ext);
    EXPECT_EQ(cc.V, V + E + F);
    EXPECT_EQ(cc.E, 2 * E + corners + diagonals(4 * corners, corners));
    EXPECT_EQ(cc.F, triangles ? 2 * corners : corners);
    EXPECT_EQ(cc.boundary_edges, 2 * B);
    if (!triangles) {  // Blender's own subdivision of the same polygons
      const BlenderCounts subsurf = blender.at("suzanne-subsurf");
      EXPECT_EQ(cc.V, subsurf.V);
      EXPECT_EQ(cc.E, subsurf.E);
      EXPECT_EQ(cc.F, subsurf.F);
      EXPECT_EQ(cc.boundary_edges, subsurf.boundary_edges);
    }

    // Doo-Sabin: a vertex per corner of the input (2E, the boundary faces' included); a
    // face per written face, per edge and per vertex, while each boundary face's child
    // stays a boundary face of the same size, so the holes keep their B edges. Corners
    // of the written faces: a child has its parent's, an edge's quad 4, a vertex's face
    // one per face around the vertex (2E in all). Every edge of the result has two
    // sides: the written corners and the B of the boundary children. A vertex of
    // valence 2 (a rim vertex with one face beside the hole) would get a 2-gon, which
    // Doo-Sabin leaves out (check=true), its two sides one edge: a face, two corners
    // and an edge fewer each.
    ASSERT_TRUE(back.count("doo-sabin" + ext)) << imported.output;
    const BlenderCounts ds = back.at("doo-sabin" + ext);
    const long ds_faces = F + E + V - in.valence2;
    const long ds_corners = corners + 4 * E + 2 * E - 2 * in.valence2;  // written faces only
    EXPECT_EQ(ds.V, 2 * E);  // a vertex per corner of the input, boundary corners included
    EXPECT_EQ(ds.E, (ds_corners + B) / 2 + diagonals(ds_corners, ds_faces));
    EXPECT_EQ(ds.F, triangles ? ds_corners - 2 * ds_faces : ds_faces);
    EXPECT_EQ(ds.boundary_edges, B);
  }
}

// Imports each file given and reports how far the normals it brings (Blender keeps a file's
// normals as custom split normals) are from Blender's own split normals of the same surface
// at 30 degrees (auto smooth), and from the face normal (for flat meshes): "NORMALS NAME CUSTOM LOOPS WORST_DEGREES
// WORST_FROM_FACE_DEGREES". Blender's surface is rebuilt with vertices joined by position,
// so that a vertex the file split for its normals counts once.
constexpr const char* kCompareNormals = R"PY(
import bpy, math, os, sys
import numpy
if not hasattr(numpy, 'bool'):
    numpy.bool = bool  # Blender 3.4's glTF importer still uses it
def angle(a, b):
    d = sum(x * y for x, y in zip(a, b)) / max(1e-30, math.sqrt(sum(x * x for x in a) * sum(y * y for y in b)))
    return math.degrees(math.acos(max(-1.0, min(1.0, d))))
for path in sys.argv[sys.argv.index('--') + 1:]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    ext = os.path.splitext(path)[1]
    if ext == '.obj':
        bpy.ops.wm.obj_import(filepath=path)
    elif ext == '.glb':
        bpy.ops.import_scene.gltf(filepath=path)
    me = [o for o in bpy.context.scene.objects if o.type == 'MESH'][0].data
    me.calc_normals_split()
    index = {}
    joined = [index.setdefault(tuple(round(c, 5) for c in v.co), len(index)) for v in me.vertices]
    points = [None] * len(index)
    for v, k in zip(me.vertices, joined):
        points[k] = tuple(v.co)
    ref = bpy.data.meshes.new('ref')
    ref.from_pydata(points, [], [tuple(joined[i] for i in p.vertices) for p in me.polygons])
    for p in ref.polygons:
        p.use_smooth = True
    ref.use_auto_smooth = True
    ref.auto_smooth_angle = math.radians(30)
    ref.calc_normals_split()
    worst = max(angle(a.normal, b.normal) for a, b in zip(me.loops, ref.loops))
    from_face = max(angle(me.loops[i].normal, p.normal) for p in me.polygons for i in p.loop_indices)
    print('NORMALS', os.path.basename(path), int(me.has_custom_normals), len(me.loops), '%.4f' % worst,
          '%.4f' % from_face)
)PY";

struct NormalsReport {
  int custom = -1;
  long loops = -1;
  double worst = 1e9, from_face = 1e9;
};
std::map<std::string, NormalsReport> parse_normals(const std::string& output) {
  return parse_reports<NormalsReport>(output, "NORMALS", [](std::istream& in, NormalsReport& r) {
    return bool(in >> r.custom >> r.loops >> r.worst >> r.from_face);
  });
}

// The writers' normals as Blender reads them: a model with smooth parts and sharp ones (a
// cube smoothed three times, one face extruded: 90-degree creases around the extrusion,
// about 11 degrees between neighbours elsewhere) within 1 degree of Blender's own split
// normals at 30 degrees in OBJ and glTF; a dodecahedron (63 degrees between neighbouring
// faces) arrives flat from glTF. (Blender 3.4's PLY importer drops a file's normals, so PLY's
// are checked by TopMod's own reader: tests/io/export_normals_test.cpp.)
TEST(BlenderFormats, NormalsAreBlendersOwnSplitNormalsAtThirtyDegrees) {
  const std::string dir = scratch_dir("blender_formats_normals");
  const std::string cli = "'" TOPMOD_BINARY_DIR "/topmod-cli' ";
  std::string args;
  for (const std::string ext : {".obj", ".glb"}) {
    const std::string out = dir + "/model" + ext;
    const CommandResult r =
        run_command(cli + "--primitive cube --op catmull-clark:levels=3 --op extrude-cubical:faces=1,length=0.5 -o " +
                    shell_quote(out));
    ASSERT_EQ(r.status, 0) << r.output;
    args.append(" ").append(shell_quote(out));
  }
  const std::string dodecahedron = dir + "/dodecahedron.glb";
  const CommandResult d = run_command(cli + "--primitive dodecahedron -o " + shell_quote(dodecahedron));
  ASSERT_EQ(d.status, 0) << d.output;
  args.append(" ").append(shell_quote(dodecahedron));
  write_file_atomically(dir + "/normals.py", kCompareNormals);
  const CommandResult r = run_blender(TOPMOD_BLENDER, dir + "/normals.py", args, dir);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto got = parse_normals(r.output);
  // 384 quads, one of them extruded: 4 side quads more, 388 quads, 1552 corners (glTF: 776
  // triangles, 2328).
  const std::map<std::string, long> loops{{"model.obj", 1552}, {"model.glb", 2328}};
  for (const auto& [name, n] : loops) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(got.count(name)) << r.output;
    EXPECT_EQ(got.at(name).custom, 1) << "Blender did not take the file's normals";
    EXPECT_EQ(got.at(name).loops, n);
    EXPECT_LE(got.at(name).worst, 1.0);
  }
  ASSERT_TRUE(got.count("dodecahedron.glb")) << r.output;
  EXPECT_LE(got.at("dodecahedron.glb").from_face, 1.0) << "the pentagons are not flat";
  EXPECT_LE(got.at("dodecahedron.glb").worst, 1.0);
}

}  // namespace
}  // namespace topmod
