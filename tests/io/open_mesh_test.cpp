// Holes stay holes: an open mesh (read from OBJ, each boundary loop closed by a boundary
// face) through every registered operator keeps its boundary loops when written and read
// back, or the operator refuses it with a clear message and leaves it as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <map>
#include <set>
#include <string>

#include "app/operator_table.h"
#include "dlfl/validate.h"
#include "io/mesh_io.h"

namespace topmod {
namespace {

// A cube of side 2 without its top face (z = 2): five quads, one square hole.
//
//        7-------6        the hole 4-5-6-7 (z = 1) is closed by the reader with
//       /|      /|        a boundary face; the writers leave it out again
//      4-------5 |
//      | 3-----|-2
//      |/      |/
//      0-------1
const char* const kOpenBox =
    "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 0 0 2\nv 2 0 2\nv 2 2 2\nv 0 2 2\n"
    "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

Mesh open_box() { return read_obj_text(kOpenBox, "open-box.obj").mesh; }

// Operators that may refuse an open mesh, each with the reason (docs/operators.md, "Open
// meshes"): the dual, every scheme made with it, and the schemes that make a face across
// each old edge (half of it would lie in the hole).
const std::set<std::string> kMayRefuse = {
    "dual",  // a hole's dual would be a vertex
    "root3",
    "1264",
    "cubic-pentagonalization",
    "dual-pentagonalization",
    "dual-loop",
    "dual-hexagon-preserving",
    "dual-checkerboard",
    "dual-pentagon-preserving",  // made with the dual
    "sqrt3",
    "dual-vertex-truncation",  // a triangle across each old edge
    "stellate-edge-removal",   // a quad across each old edge
    "rind-scaling",
    "rind-thickness",
    "wireframe",
    "wireframe2",
    "columns",
    "sierpinski",
    "menger-sponge",  // they build around every face and have no rule for a hole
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

}  // namespace
}  // namespace topmod
