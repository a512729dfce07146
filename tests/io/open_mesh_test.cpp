// Holes stay holes: an open mesh (read from OBJ, each boundary loop closed by a boundary
// face) through every registered operator keeps its boundary loops when written and read
// back, or the operator refuses it with a clear message and leaves it as it was.
#include <gtest/gtest.h>

#include <exception>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "app/operator_table.h"
#include "dlfl/validate.h"
#include "export_test_tools.h"
#include "io/mesh_io.h"

namespace topmod {
namespace {

// A cube of side 2 without its top face (z = 2): five quads, one square hole.
//
//        7-------6        the hole 4-5-6-7 (z = 2) is closed by the reader with
//       /|      /|        a boundary face; the writers leave it out again
//      4-------5 |
//      | 3-----|-2
//      |/      |/
//      0-------1
const char* const kOpenBox =
    "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 0 0 2\nv 2 0 2\nv 2 2 2\nv 0 2 2\n"
    "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

Mesh open_box() { return read_obj_text(kOpenBox, "open-box.obj").mesh; }

// Operators that refuse an open mesh, with their reasons (docs/operators.md 0.1a); each
// must refuse it, every other operator must keep the hole.
const std::set<std::string> kMayRefuse = {
    // A hole's dual would be a vertex: the dual and every scheme made with it.
    "dual",
    "root3",
    "1264",
    "cubic-pentagonalization",
    "dual-pentagonalization",
    "dual-loop",
    "dual-hexagon-preserving",
    "dual-checkerboard",
    "dual-pentagon-preserving",
    // A face across each old edge would lie half in the hole.
    "sqrt3",
    "dual-vertex-truncation",
    "stellate-edge-removal",
    // They build around every face and have no rule for a hole.
    "rind-scaling",
    "rind-thickness",
    "wireframe",
    "wireframe2",
    "columns",
    "sierpinski",
    "menger-sponge",
};

// Operators whose result is a new surface, not the input remeshed: the convex hull of the
// vertex positions is closed whatever the input (there is no hole of the input to keep).
const std::set<std::string> kNewSurface = {"convex-hull", "dual-convex-hull"};

bool joins_two_faces(const std::string& op) {
  return op == "add-handle" || op == "add-handle-hermite" || op == "add-handle-bezier" || op == "connect-edges";
}

// Parameters for an operator: its defaults, and a real (not boundary) face, edge, vertex
// or corner where an element is required. Face 0 of the open box is its bottom.
std::map<std::string, std::string> picks_for(const OperatorSpec& op) {
  // (Copied from strings, not assigned from literals: GCC 12 sees a false -Wrestrict there.)
  static const std::string kZero = "0", kOne = "1", kTwo = "2", kThreeFaces = "0;1;2", kTwoCorners = "0.0;0.2";
  std::map<std::string, std::string> raw;
  for (const ParamSpec& p : op.params) {
    if (!p.required) continue;
    switch (p.type) {
      case ParamType::Face:  // a second face (f2) is the front, face 1
        raw[p.name] = p.name.back() == '2' ? kOne : kZero;
        break;
      case ParamType::Faces:
        raw[p.name] = kThreeFaces;  // as many as a multi-face tool needs
        break;
      case ParamType::Edge:
      case ParamType::Edges:
      case ParamType::Vertex:
      case ParamType::Vertices:
        raw[p.name] = kZero;
        break;
      case ParamType::Corner:
        // The first corner: corner 0 of the bottom (face 0). The second: corner 2 of the
        // front (face 1) for a tool that joins two faces, else of the bottom again (an
        // edge between corners 0 and 2 splits it).
        raw[p.face_key] = p.face_key.back() == '2' && joins_two_faces(op.name) ? kOne : kZero;
        raw[p.name] = p.face_key.back() == '2' ? kTwo : kZero;
        break;
      case ParamType::Corners:
        raw[p.name] = kTwoCorners;
        break;
      default:
        break;
    }
  }
  return raw;
}

// Whether some vertex is used by boundary faces only (its written copy would be used by no face).
bool has_vertex_only_in_holes(const Mesh& m) {
  for (VertexId v : m.vertices()) {
    bool real = false;
    for (CornerId c : m.vertex_corners(v)) real |= !m.is_boundary(m.face(c));
    if (!real) return true;
  }
  return false;
}

size_t count_boundary_faces(const Mesh& m) {
  size_t n = 0;
  for (FaceId f : m.faces()) n += m.is_boundary(f);
  return n;
}

// OBJ writes an isolated vertex (a point-sphere) as a `v` line no face uses.
size_t point_spheres(const Mesh& m) {
  size_t n = 0;
  for (VertexId v : m.vertices()) n += m.is_point_sphere(v);
  return n;
}

// The open box with its hole filled by a real face.
Mesh closed_box() {
  Mesh m = open_box();
  m.set_boundary(FaceId(5), false);
  return m;
}

bool closed_result_reads_back(const OperatorSpec& op, const std::map<std::string, std::string>& picks) {
  Mesh m = closed_box();
  run_operator(op, m, parse_params(op, m, picks));
  try {
    read_obj_text(write_obj_text(m), "closed.obj");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

TEST(OpenMesh, TheOpenBoxHasOneHole) {
  const ReadResult r = read_obj_text(kOpenBox, "open-box.obj");
  EXPECT_EQ(r.boundary_faces, 1u);
  EXPECT_EQ(r.mesh.num_vertices(), 8u);
  EXPECT_EQ(r.mesh.num_edges(), 12u);
  EXPECT_EQ(r.mesh.num_faces(), 6u);  // five quads and the hole
  EXPECT_TRUE(r.mesh.is_boundary(FaceId(5)));
}

TEST(OpenMesh, EveryOperatorKeepsTheHoleOrRefuses) {
  for (const OperatorSpec& op : operator_registry().all()) {
    if (op.creates_mesh) continue;  // a primitive replaces the mesh: nothing of the input is left
    SCOPED_TRACE(op.name);
    Mesh mesh = open_box();
    auto picks = picks_for(op);
    if (op.name == "delete-vertex") {  // it needs an isolated vertex: give it one
      mesh.create_vertex({5, 5, 5});
      picks["v"] = "8";
    }
    const Mesh before = mesh;
    std::string refusal;
    try {
      run_operator(op, mesh, parse_params(op, mesh, picks));
    } catch (const InvalidInput& e) {
      refusal = e.what();
    } catch (const PreconditionError& e) {
      refusal = e.what();
    }
    if (!refusal.empty()) {
      EXPECT_TRUE(kMayRefuse.count(op.name)) << "refused: " << refusal;
      EXPECT_TRUE(mesh == before) << "a refusal changed the mesh";
      EXPECT_EQ(refusal.find('\n'), std::string::npos) << refusal;
      EXPECT_EQ(refusal.rfind(op.name + ": the mesh is open (1 hole); ", 0), 0u) << refusal;
      continue;
    }
    EXPECT_FALSE(kMayRefuse.count(op.name)) << "listed as refusing an open mesh, but it did not";
    const auto report = validate(mesh);
    ASSERT_TRUE(report.ok()) << report.text();
    EXPECT_FALSE(has_vertex_only_in_holes(mesh));
    if (kNewSurface.count(op.name)) {
      EXPECT_EQ(count_boundary_faces(mesh), 0u);
      continue;
    }
    std::string unreadable;
    try {
      const ReadResult back = read_obj_text(write_obj_text(mesh), "back.obj");
      EXPECT_EQ(back.boundary_faces, 1u) << "boundary loops of the written result";
      EXPECT_EQ(back.dropped_vertices, point_spheres(mesh)) << "vertices no written face uses";
    } catch (const std::exception& e) {
      unreadable = e.what();
    }
    if (!unreadable.empty()) {
      // What a polygon list cannot hold (a face along one edge twice, a multi-edge) does
      // not read back, open or not: then the same operator on the closed box must not
      // either, and the hole is counted on the mesh itself.
      EXPECT_FALSE(closed_result_reads_back(op, picks)) << "only the open result does not read back: " << unreadable;
      EXPECT_EQ(count_boundary_faces(mesh), 1u);
    }
  }
}

// ---- the core and the inheritance path --------------------------------------------------

// insert-edge across the hole (corners 0 and 2 of the boundary face) splits it: both parts
// are boundary faces, as both keep its material; deleting the edge again merges them into
// one boundary face.
TEST(OpenMesh, InsertEdgeSplittingAHoleMarksBothParts) {
  Mesh m = open_box();
  const FaceId hole(5);
  m.set_material(hole, m.add_material("rim"));
  const InsertEdgeResult r = m.insert_edge(m.corner_at(hole, 0), m.corner_at(hole, 2));
  ASSERT_TRUE(r.split);
  ASSERT_TRUE(validate(m).ok()) << validate(m).text();
  EXPECT_TRUE(m.is_boundary(r.face));
  EXPECT_TRUE(m.is_boundary(r.other_face));
  EXPECT_EQ(m.material(r.other_face), m.material(hole));
  EXPECT_EQ(count_boundary_faces(m), 2u);
  m.delete_edge(r.edge);
  ASSERT_TRUE(validate(m).ok()) << validate(m).text();
  EXPECT_EQ(count_boundary_faces(m), 1u);
  EXPECT_TRUE(m.is_boundary(hole));
}

// A merge keeps the first face's marks: the hole merged into the bottom (an edge from a
// corner of the bottom to one of the hole: a handle) is a real face, the other way round a hole.
TEST(OpenMesh, InsertEdgeMergeKeepsTheFirstFacesMark) {
  for (const bool hole_first : {false, true}) {
    Mesh m = open_box();
    const CornerId bottom = m.corner_at(FaceId(0), 0), rim = m.corner_at(FaceId(5), 0);
    const InsertEdgeResult r = hole_first ? m.insert_edge(rim, bottom) : m.insert_edge(bottom, rim);
    ASSERT_FALSE(r.split);
    ASSERT_TRUE(validate(m).ok()) << validate(m).text();
    EXPECT_EQ(m.is_boundary(r.face), hole_first);
    EXPECT_EQ(count_boundary_faces(m), hole_first ? 1u : 0u);
  }
}

// Materials and boundary marks come through the same parent: Catmull-Clark gives each of
// the bottom's 4 quads the bottom's material and leaves the hole a boundary face with
// none; the 16 quads of the walls keep the default.
TEST(OpenMesh, CatmullClarkCarriesMaterialsAndTheHoleTogether) {
  Mesh m = open_box();
  const uint32_t red = m.add_material("red");
  m.set_material(FaceId(0), red);
  const OperatorSpec& op = *operator_registry().find("catmull-clark");
  run_operator(op, m, parse_params(op, m, {}));
  size_t red_faces = 0, plain_faces = 0, holes = 0;
  for (FaceId f : m.faces()) {
    if (m.is_boundary(f)) {
      ++holes;
      EXPECT_EQ(m.material(f), 0u);
    } else if (m.material(f) == red) {
      ++red_faces;
    } else {
      ++plain_faces;
    }
  }
  EXPECT_EQ(red_faces, 4u);
  EXPECT_EQ(plain_faces, 16u);
  EXPECT_EQ(holes, 1u);
  EXPECT_EQ(m.material_names(), (std::vector<std::string>{"default", "red"}));
}

// A local tool given the hole refuses it by number, leaving the mesh as it was.
TEST(OpenMesh, ALocalToolRefusesTheHole) {
  Mesh m = open_box();
  const Mesh before = m;
  const OperatorSpec& op = *operator_registry().find("extrude-cubical");
  try {
    run_operator(op, m, parse_params(op, m, {{"faces", "5"}}));
    ADD_FAILURE() << "extruded the hole";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("face 5 is a boundary face"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(m == before);
  // faces=all extrudes the five faces of the surface, not the hole.
  run_operator(op, m, parse_params(op, m, {{"faces", "all"}}));
  EXPECT_TRUE(validate(m).ok());
  EXPECT_EQ(count_boundary_faces(m), 1u);
  EXPECT_EQ(read_obj_text(write_obj_text(m), "x.obj").boundary_faces, 1u);
}

// ---- exact counts -------------------------------------------------------------------------

struct Counts {
  size_t v, e, f, hole_corners;
};
Counts counts_after(const std::string& scheme, const Mesh& in) {
  Mesh m = in;
  const OperatorSpec& op = *operator_registry().find(scheme);
  run_operator(op, m, parse_params(op, m, {}));
  EXPECT_TRUE(validate(m).ok()) << validate(m).text();
  EXPECT_EQ(count_boundary_faces(m), 1u);
  size_t hole = 0;
  for (FaceId f : m.faces())
    if (m.is_boundary(f)) hole = m.degree(f);
  return {m.num_vertices(), m.num_edges(), m.num_faces(), hole};
}
void expect_counts(const Counts& got, const Counts& want) {
  EXPECT_EQ(got.v, want.v);
  EXPECT_EQ(got.e, want.e);
  EXPECT_EQ(got.f, want.f);
  EXPECT_EQ(got.hole_corners, want.hole_corners);
}

// A 3 x 2 grid of unit quads in z = 0 (12 vertices, 17 edges, 6 quads): one hole, its rim
// the 10 outer edges and vertices.
Mesh open_grid() {
  std::string obj;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) obj += "v " + std::to_string(x) + " " + std::to_string(y) + " 0\n";
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const int a = 1 + 4 * y + x;
      obj += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 5) + " " +
             std::to_string(a + 4) + "\n";
    }
  return read_obj_text(obj, "grid.obj").mesh;
}

// The input, boundary face included (the closed counts): open box V 8, E 12, F 6, N = 2E =
// 24 corners, its hole a quad; open grid V 12, E 17, F 7, N 34, its hole a 10-gon.
//
// Catmull-Clark: V + E + F points, 2E + N edges and N quads as on a closed mesh, then the
// hole's n quads rejoined: its face point and n spokes go, n quads become one face of 2n
// corners (its rim vertices and edge points).
//   box:  V 8+12+6-1 = 25, E 24+24-4 = 44, F 24-4+1 = 21 (20 quads and the hole of 8)
//   grid: V 12+17+7-1 = 35, E 34+34-10 = 58, F 34-10+1 = 25 (24 quads and the hole of 20)
// Loop (on any polygons: a central polygon and a corner triangle per corner): V + E points,
// 2E + N edges, F + N faces; the hole's central n-gon and n corner triangles rejoined: its
// n inner edges go.
//   box:  V 8+12 = 20, E 24+24-4 = 44, F 6+24-4 = 26 (5 quads, 20 triangles, the hole of 8)
//   grid: V 12+17 = 29, E 34+34-10 = 58, F 7+34-10 = 31 (6 quads, 24 triangles, the hole
//         of 20)
// Doo-Sabin: a point per corner, a face per face, edge and vertex, E' = (N + 4E + N)/2; the
// hole's copy is the hole (n corners), the faces of its edges and rim vertices are surface.
//   box:  V 24, E (24+48+24)/2 = 48, F 6+12+8 = 26, the hole of 4
//   grid: V 34, E (34+68+34)/2 = 68, F 7+17+12 = 36, the hole of 10; but the grid's 4
//         corners have valence 2, so their vertex faces are 2-gons, which Doo-Sabin glues
//         away (one face and one edge fewer each): E 64, F 32
// Each satisfies V - E + F = 2 (a sphere with the hole as a face).
TEST(OpenMesh, ExactCountsOfCatmullClarkLoopAndDooSabin) {
  expect_counts(counts_after("catmull-clark", open_box()), {25, 44, 21, 8});
  expect_counts(counts_after("catmull-clark", open_grid()), {35, 58, 25, 20});
  expect_counts(counts_after("loop", open_box()), {20, 44, 26, 8});
  expect_counts(counts_after("loop", open_grid()), {29, 58, 31, 20});
  expect_counts(counts_after("doo-sabin", open_box()), {24, 48, 26, 4});
  expect_counts(counts_after("doo-sabin", open_grid()), {34, 64, 32, 10});
}

// The face-copy and truncation schemes on the open box: the hole stays the one face made
// from it, the faces made from its edges and rim vertices are surface, so nothing is
// rejoined. Vertex truncation: a 2n-gon per face and a triangle per vertex (F + V = 14
// faces), the hole an 8-gon; corner cutting adds a quad per edge (F + E + V = 26), the
// hole a quad.
TEST(OpenMesh, FacesBesideTheHoleAreSurface) {
  for (const auto& [scheme, faces, hole] :
       {std::tuple{"vertex-truncation", 14u, 8u}, {"corner-cutting", 26u, 4u}, {"modified-corner-cutting", 26u, 4u}}) {
    SCOPED_TRACE(scheme);
    Mesh m = open_box();
    const OperatorSpec& op = *operator_registry().find(scheme);
    run_operator(op, m, parse_params(op, m, {}));
    ASSERT_TRUE(validate(m).ok()) << validate(m).text();
    EXPECT_EQ(m.num_faces(), faces);
    EXPECT_EQ(count_boundary_faces(m), 1u);
    for (FaceId f : m.faces()) {
      if (m.is_boundary(f)) {
        EXPECT_EQ(m.degree(f), hole);
      }
    }
  }
}

// The B-spline boundary rule on the grid's rim, by hand: the corner (0,0) moves to
// ((0,1) + 6 (0,0) + (1,0))/8 = (1/8, 1/8); the rim vertex (1,0) between (0,0) and (2,0) stays
// at (1,0); the edge point of the rim edge (0,0)-(1,0) is its midpoint (1/2, 0).
TEST(OpenMesh, CatmullClarkMovesTheRimByTheBSplineRule) {
  Mesh m = open_grid();
  const OperatorSpec& op = *operator_registry().find("catmull-clark");
  run_operator(op, m, parse_params(op, m, {}));
  auto has_point = [&](const Vec3& p) {
    for (VertexId v : m.vertices())
      if (distance(m.position(v), p) < 1e-12) return true;
    return false;
  };
  EXPECT_TRUE(has_point({0.125, 0.125, 0}));
  EXPECT_TRUE(has_point({1, 0, 0}));
  EXPECT_TRUE(has_point({0.5, 0, 0}));
  EXPECT_FALSE(has_point({0, 0, 0}));
}

// ---- Blender's Subdivision Surface ------------------------------------------------------

std::vector<Vec3> read_points(const std::string& path) {
  std::vector<Vec3> pts;
  std::ifstream in(path);
  double x, y, z;
  while (in >> x >> y >> z) pts.push_back({x, y, z});
  return pts;
}

// How many points of `a` have no point of `b` within tol (a brute-force match as sets).
size_t unmatched(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol) {
  size_t n = 0;
  for (const Vec3& p : a) {
    bool found = false;
    for (const Vec3& q : b) found = found || distance(p, q) <= tol;
    n += found ? 0 : 1;
  }
  return n;
}

// Blender makes an open grid and Suzanne, writes each as OBJ (its own vertex order, no
// triangulation, axes as in Blender), then subdivides it with a Subdivision Surface modifier
// (one level, limit surface off, boundary smooth "All": Catmull-Clark with the cubic
// B-spline boundary rule) and writes the positions, once per UV smoothing mode.
const char* const kBlenderScript = R"(import bpy, sys
out = sys.argv[sys.argv.index('--') + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
def run(name, add):
    add()
    ob = bpy.context.active_object
    bpy.ops.wm.obj_export(filepath=f"{out}/{name}.obj", export_selected_objects=True, apply_modifiers=False,
                          export_triangulated_mesh=False, export_normals=False, export_uv=False,
                          export_materials=False, forward_axis='Y', up_axis='Z')
    mod = ob.modifiers.new("subd", 'SUBSURF')
    mod.levels = 1
    mod.render_levels = 1
    mod.use_limit_surface = False
    mod.boundary_smooth = 'ALL'
    for uv in ('PRESERVE_BOUNDARIES', 'NONE'):
        mod.uv_smooth = uv
        dg = bpy.context.evaluated_depsgraph_get()
        me = ob.evaluated_get(dg).to_mesh()
        with open(f"{out}/{name}.{uv}.txt", "w") as f:
            for v in me.vertices:
                f.write("%.17g %.17g %.17g\n" % tuple(v.co))
        ob.evaluated_get(dg).to_mesh_clear()
    bpy.data.objects.remove(ob)
run("grid", lambda: bpy.ops.mesh.primitive_grid_add(x_subdivisions=4, y_subdivisions=3, size=2))
run("suzanne", lambda: bpy.ops.mesh.primitive_monkey_add())
print("BLENDER-DONE")
)";

TEST(OpenMesh, CatmullClarkMatchesBlendersSubdivisionSurface) {
  const std::string dir = testing::scratch_dir("open_mesh_blender");
  const std::string script = dir + "/subdivide.py";
  write_file_atomically(script, kBlenderScript);
  const testing::CommandResult r = testing::run_blender(TOPMOD_BLENDER, script, testing::shell_quote(dir), dir);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_NE(r.output.find("BLENDER-DONE"), std::string::npos) << r.output;
  for (const std::string name : {"grid", "suzanne"}) {
    SCOPED_TRACE(name);
    const ReadResult in = read_mesh(dir + "/" + name + ".obj");
    EXPECT_GE(in.boundary_faces, 1u);  // open: the grid's rim, Suzanne's eyes and more
    Mesh m = in.mesh;
    const OperatorSpec& op = *operator_registry().find("catmull-clark");
    run_operator(op, m, parse_params(op, m, {}));
    // Open it stays, with as many boundary loops, in the mesh and in its written OBJ.
    EXPECT_EQ(count_boundary_faces(m), in.boundary_faces);
    EXPECT_EQ(read_obj_text(write_obj_text(m), "back.obj").boundary_faces, in.boundary_faces);
    std::vector<Vec3> ours;
    for (VertexId v : m.vertices()) ours.push_back(m.position(v));
    const std::vector<Vec3> blender = read_points(dir + "/" + name + ".PRESERVE_BOUNDARIES.txt");
    // UV smoothing moves texture coordinates only.
    EXPECT_EQ(read_file(dir + "/" + name + ".PRESERVE_BOUNDARIES.txt"), read_file(dir + "/" + name + ".NONE.txt"));
    EXPECT_EQ(ours.size(), blender.size());
    EXPECT_EQ(unmatched(ours, blender, 1e-5), 0u) << "of ours, not within 1e-5 of a Blender point";
    EXPECT_EQ(unmatched(blender, ours, 1e-5), 0u) << "of Blender's, not within 1e-5 of ours";
  }
}

}  // namespace
}  // namespace topmod
