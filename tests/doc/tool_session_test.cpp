// Every registered operator through the tool session, as a user uses it: clicks on a
// fixture mesh (a face, a corner of a face, an edge, a vertex, each found by where it is,
// as a click finds it), non-default values typed, a preview made in place that equals
// what topmod-cli makes of the same arguments, a changed value the preview follows, Esc
// back to the exact mesh, Apply as one undo step, undo and redo. The command line each
// row's clicks must echo is written by hand.
#include "doc/tool_session.h"

#include <gtest/gtest.h>

#include <set>

#include "app/operator_table.h"
#include "dlfl/geometry.h"
#include "io/mesh_io.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

const OperatorSpec& op(const std::string& name) {
  const OperatorSpec* s = operator_registry().find(name);
  if (!s) throw std::runtime_error("no operator " + name);
  return *s;
}

// What topmod-cli does with `--op LINE` on `input`.
Mesh cli_result(const Mesh& input, const std::string& line) {
  auto [name, raw] = split_op_argument(line);
  const OperatorSpec& s = op(name);
  Mesh m = input;
  run_operator(s, m, parse_params(s, m, raw));
  return m;
}

// The fixtures: the cube (face 0 on top, y = 1; face 4 in front, z = 1; face 1 at x = 1,
// face 3 at x = -1), the cube with a point-sphere at (3, 0, 0), the cube with a spike (a
// valence-1 vertex in front of the front face), the cube with a 2-gon,
// the cube with its edge 0 cut in two (a valence-2 vertex), and genus3hexa1.
Mesh fixture(const std::string& name) {
  if (name == "cube") return cube_mesh();
  if (name == "cube+point") {
    Mesh m = cube_mesh();
    m.create_vertex({3, 0, 0});
    return m;
  }
  if (name == "cube+spike") {  // a point at (0, 0, 2) joined to the front face's corner 0
    Mesh m = cube_mesh();
    const CreateVertexResult p = m.create_vertex({0, 0, 2});
    m.insert_edge(m.first_corner(p.face), m.corner_at(FaceId(4), 0));
    return m;
  }
  if (name == "digon") return digon_cube_mesh();
  if (name == "cube/2") return cli_result(cube_mesh(), "subdivide-edge:edges=0");
  if (name == "genus3") return read_mesh(asset("topmod/genus3hexa1.obj")).mesh;
  if (name == "genus3+point") {
    Mesh m = fixture("genus3");
    m.create_vertex({3, 0, 0});
    return m;
  }
  throw std::runtime_error("no fixture " + name);
}

// A click: the element nearest a point (a face by its centroid, an edge by its midpoint,
// a vertex by its position; a corner: the corner of the face nearest `at` whose vertex
// is nearest `corner`). `add`: with Shift.
struct Click {
  PickKind kind;
  Vec3 at;
  Vec3 corner{};
  bool add = false;
};
Click face_at(Vec3 p, bool add = false) { return {PickKind::Face, p, {}, add}; }
Click edge_at(Vec3 p) { return {PickKind::Edge, p}; }
Click vertex_at(Vec3 p) { return {PickKind::Vertex, p}; }
Click corner_at(Vec3 face, Vec3 vertex) { return {PickKind::Corner, face, vertex}; }

template <class Id, class Range, class Where>
Id nearest(Range range, const Vec3& p, Where where) {
  Id best;
  double d = 1e300;
  for (Id x : range)
    if (const double e = distance(where(x), p); e < d) d = e, best = x;
  return best;
}

FaceId face_near(const Mesh& m, const Vec3& p) {
  return nearest<FaceId>(m.faces(), p, [&](FaceId f) { return centroid(m, f); });
}

bool click(ToolSession& s, const Mesh& m, const Click& c) {
  switch (c.kind) {
    case PickKind::Face:
      return s.pick(face_near(m, c.at), c.add);
    case PickKind::Edge:
      return s.pick(nearest<EdgeId>(m.edges(), c.at,
                                    [&](EdgeId e) {
                                      return (m.position(m.edge_vertex(e, 0)) + m.position(m.edge_vertex(e, 1))) * 0.5;
                                    }),
                    c.add);
    case PickKind::Vertex:
      return s.pick(nearest<VertexId>(m.vertices(), c.at, [&](VertexId v) { return m.position(v); }), c.add);
    case PickKind::Corner: {
      const FaceId f = face_near(m, c.at);
      CornerId best;
      double d = 1e300;
      for (CornerId k : m.face_corners(f))
        if (const double e = distance(m.position(m.vertex(k)), c.corner); e < d) d = e, best = k;
      return s.pick(best, c.add);
    }
    case PickKind::None:
      break;
  }
  return false;
}

struct Row {
  std::string op, fixture;
  std::vector<Click> clicks;
  std::vector<std::pair<std::string, std::string>> values;  // every parameter off its default
  std::string line;                                         // what the session must echo, by hand
  std::pair<std::string, std::string> change;               // a second value: the preview follows
};

const Vec3 kFront{0, 0, 1}, kTop{0, 1, 0}, kRight{1, 0, 0}, kLeft{-1, 0, 0};

std::vector<Row> rows() {
  using V = std::vector<std::pair<std::string, std::string>>;
  const V levels2{{"levels", "2"}};
  auto remesh = [&](const std::string& name, V extra = {}, std::string more = "") {
    V v = levels2;
    v.insert(v.end(), extra.begin(), extra.end());
    return Row{name, "cube", {}, v, name + ":levels=2" + more, {"levels", "1"}};
  };
  return {
      // ---- core
      {"create-vertex",
       "cube",
       {},
       {{"x", "0.5"}, {"y", "2"}, {"z", "-1"}},
       "create-vertex:x=0.5,y=2,z=-1",
       {"x", "3"}},
      {"delete-vertex", "cube+point", {vertex_at({3, 0, 0})}, {}, "delete-vertex:v=8", {}},
      {"insert-edge",
       "cube",
       {corner_at(kFront, {-1, -1, 1}), corner_at(kFront, {1, 1, 1})},
       {},
       "insert-edge:f1=4,c1=0,f2=4,c2=2",
       {}},
      {"delete-edge",
       "cube+spike",
       {edge_at({-0.5, -0.5, 1.5})},
       {{"cleanup", "false"}},
       "delete-edge:e=12,cleanup=false",
       {"cleanup", "true"}},
      // ---- primitives (they replace the mesh)
      {"point-sphere", "cube", {}, {{"x", "1"}, {"y", "2"}, {"z", "3"}}, "point-sphere:x=1,y=2,z=3", {"z", "4"}},
      {"tetrahedron", "cube", {}, {}, "tetrahedron", {}},
      {"cube", "genus3", {}, {}, "cube", {}},
      {"octahedron", "cube", {}, {}, "octahedron", {}},
      {"dodecahedron", "cube", {}, {}, "dodecahedron", {}},
      {"icosahedron", "cube", {}, {}, "icosahedron", {}},
      {"soccer-ball", "cube", {}, {}, "soccer-ball", {}},
      {"spherical-cube", "cube", {}, {{"n", "3"}}, "spherical-cube:n=3", {"n", "2"}},
      {"geodesic-dome", "cube", {}, {{"h", "2"}, {"k", "1"}}, "geodesic-dome:h=2,k=1", {"h", "1"}},
      {"buckminsterfullerene", "cube", {}, {{"h", "2"}, {"k", "1"}}, "buckminsterfullerene:h=2,k=1", {"k", "2"}},
      {"torus",
       "cube",
       {},
       {{"segments", "6"},
        {"radius", "3"},
        {"cross-section-vertices", "5"},
        {"cross-section-radius", "1"},
        {"rotation", "10"},
        {"twists", "1"},
        {"partial-twists", "2"},
        {"triangulate", "true"}},
       "torus:segments=6,radius=3,cross-section-vertices=5,cross-section-radius=1,rotation=10,twists=1,partial-twists="
       "2,"
       "triangulate=true",
       {"segments", "7"}},
      // ---- basics
      {"collapse-edge", "cube", {edge_at({1, 1, 0})}, {}, "collapse-edge:edge=0", {}},
      {"subdivide-edge", "cube", {edge_at({0, 1, -1})}, {{"n", "3"}}, "subdivide-edge:edges=1,n=3", {"n", "4"}},
      {"splice-corners",
       "cube",
       {corner_at(kRight, {1, 1, 1}), corner_at(kLeft, {-1, 1, 1})},
       {},
       "splice-corners:f1=1,c1=3,f2=3,c2=2",
       {}},
      {"connect-edges",
       "cube",
       {corner_at(kRight, {1, 1, 1}), corner_at(kLeft, {-1, 1, 1})},
       {},
       "connect-edges:f1=1,c1=3,f2=3,c2=2",
       {}},
      {"cleanup-2gons", "digon", {}, {}, "cleanup-2gons", {}},
      {"remove-valence2-vertices", "cube/2", {}, {}, "remove-valence2-vertices", {}},
      {"split-valence2-vertices",
       "cube/2",
       {},
       {{"offset", "-0.2"}},
       "split-valence2-vertices:offset=-0.2",
       {"offset", "0.3"}},
      {"subdivide-face",
       "cube",
       {face_at(kFront)},
       {{"use-quads", "false"}},
       "subdivide-face:faces=4,use-quads=false",
       {"use-quads", "true"}},
      {"triangulate-face", "cube", {face_at(kFront)}, {}, "triangulate-face:faces=4", {}},
      {"reorder-face", "cube", {corner_at(kFront, {1, 1, 1})}, {}, "reorder-face:f1=4,c1=2", {}},
      {"reverse-orientation", "cube", {}, {}, "reverse-orientation", {}},
      {"planarize", "genus3", {}, {}, "planarize", {}},
      {"spheralize", "cube", {}, {{"radius", "2"}}, "spheralize:radius=2", {"radius", "3"}},
      {"smooth", "genus3", {}, {}, "smooth", {}},
      {"transform",
       "cube",
       {face_at(kFront)},
       {{"translate", "0;0;1"}, {"rotate", "0;0;30"}, {"scale", "2"}},
       "transform:faces=4,translate=0;0;1,rotate=0;0;30,scale=2",
       {"translate", "1;0;0"}},
      // ---- extrusions
      {"extrude-cubical",
       "cube",
       {face_at(kFront)},
       {{"length", "1.5"}, {"rotation", "10"}, {"scale", "0.8"}, {"segments", "2"}, {"triangulate-new-faces", "true"}},
       "extrude-cubical:faces=4,length=1.5,rotation=10,scale=0.8,segments=2,triangulate-new-faces=true",
       {"length", "2.5"}},
      // Scherk-Collins holes and triangulated sides exclude each other: a second row.
      {"extrude-cubical",
       "cube",
       {face_at(kFront)},
       {{"segments", "2"},
        {"scherk-collins", "true"},
        {"pinch", "0.5"},
        {"pinch-center", "0.4"},
        {"pinch-width", "0.8"},
        {"hole-segments", "3"},
        {"init-skip", "0"},
        {"skip", "1"},
        {"hole-twist", "2"}},
       "extrude-cubical:faces=4,segments=2,scherk-collins=true,pinch=0.5,pinch-center=0.4,pinch-width=0.8,"
       "hole-segments=3,init-skip=0,skip=1,hole-twist=2",
       {"hole-twist", "1"}},
      {"extrude-doo-sabin",
       "cube",
       {face_at(kFront)},
       {{"length", "1.5"}, {"twist", "0.5"}, {"scale", "0.8"}, {"segments", "2"}},
       "extrude-doo-sabin:faces=4,length=1.5,twist=0.5,scale=0.8,segments=2",
       {"length", "1"}},
      {"extrude-octahedral",
       "cube",
       {face_at(kFront)},
       {{"length", "1.5"}, {"rotation", "20"}, {"scale", "0.8"}, {"segments", "2"}, {"mesh-flat-edges", "true"}},
       "extrude-octahedral:faces=4,length=1.5,rotation=20,scale=0.8,segments=2,mesh-flat-edges=true",
       {"segments", "3"}},
      {"stellate-face",
       "cube",
       {face_at(kFront)},
       {{"length", "1.5"}},
       "stellate-face:faces=4,length=1.5",
       {"length", "0.5"}},
      {"double-stellate-face",
       "cube",
       {face_at(kFront)},
       {{"length", "1.5"}},
       "double-stellate-face:faces=4,length=1.5",
       {"length", "0.5"}},
      {"extrude-dodecahedral",
       "cube",
       {face_at(kFront)},
       {{"angle", "30"},
        {"length1", "0.4"},
        {"length2", "0.9"},
        {"length3", "0.8"},
        {"segments", "2"},
        {"hexagonalize", "true"}},
       "extrude-dodecahedral:faces=4,angle=30,length1=0.4,length2=0.9,length3=0.8,segments=2,hexagonalize=true",
       {"angle", "45"}},
      {"extrude-icosahedral",
       "cube",
       {face_at(kFront)},
       {{"angle", "40"}, {"length1", "0.4"}, {"length2", "0.6"}, {"length3", "0.7"}, {"segments", "2"}},
       "extrude-icosahedral:faces=4,angle=40,length1=0.4,length2=0.6,length3=0.7,segments=2",
       {"angle", "45"}},
      {"extrude-dome",
       "cube",
       {face_at(kFront)},
       {{"height", "0.5"}, {"twist", "0.3"}, {"scale", "0.8"}},
       "extrude-dome:faces=4,height=0.5,twist=0.3,scale=0.8",
       {"height", "1.5"}},
      // ---- conical
      {"cut-edges",
       "cube",
       {edge_at({1, 1, 0})},
       {{"offset", "0.3"}, {"global", "true"}},
       "cut-edges:edges=0,offset=0.3,global=true",
       {"offset", "0.2"}},
      {"cut-vertices",
       "cube",
       {vertex_at({1, 1, 1})},
       {{"offset", "0.3"}, {"global", "true"}},
       "cut-vertices:vertices=0,offset=0.3,global=true",
       {"offset", "0.2"}},
      {"cut-faces",
       "cube",
       {face_at(kFront)},
       {{"offset", "0.3"}, {"global", "true"}},
       "cut-faces:faces=4,offset=0.3,global=true",
       {"offset", "0.2"}},
      {"convex-hull", "genus3", {}, {}, "convex-hull", {}},
      {"dual-convex-hull", "genus3", {}, {}, "dual-convex-hull", {}},
      // ---- remeshing
      remesh("dual", {{"fast", "true"}}, ",fast=true"),
      remesh("root3"),
      {"triangulate", "cube", {}, {{"levels", "2"}}, "triangulate:levels=2", {}},  // a second level changes nothing
      remesh("dual-vertex-truncation"),
      remesh("sqrt3"),
      remesh("stellate"),
      remesh("honeycomb"),
      remesh("vertex-truncation", {{"offset", "0.3"}}, ",offset=0.3"),
      remesh("linear-vertex-insertion"),
      {"catmull-clark", "genus3", {}, {{"levels", "2"}}, "catmull-clark:levels=2", {"levels", "3"}},
      remesh("doo-sabin", {{"check", "false"}}, ",check=false"),
      remesh("corner-cutting", {{"alpha", "0.6"}}, ",alpha=0.6"),
      remesh("modified-corner-cutting", {{"thickness", "0.3"}}, ",thickness=0.3"),
      remesh("simplest"),
      remesh("loop"),
      remesh("doo-sabin-bc"),
      remesh("doo-sabin-bc-new", {{"scale", "0.9"}, {"length", "0.8"}}, ",scale=0.9,length=0.8"),
      remesh("dome", {{"height", "0.5"}, {"scale", "0.9"}}, ",height=0.5,scale=0.9"),
      remesh("double-stellate", {{"offset", "0.2"}}, ",offset=0.2"),
      remesh("1264", {{"scale", "0.6"}}, ",scale=0.6"),
      remesh("dual-1264", {{"scale", "0.6"}}, ",scale=0.6"),
      remesh("stellate-edge-removal"),
      remesh("pentagonalization", {{"offset", "0.1"}}, ",offset=0.1"),
      remesh("cubic-pentagonalization", {{"offset", "0.1"}}, ",offset=0.1"),
      remesh("dual-pentagonalization", {{"offset", "0.1"}}, ",offset=0.1"),
      remesh("loop-style", {{"length", "0.8"}}, ",length=0.8"),
      remesh("dual-loop-style", {{"twist", "0.3"}, {"weight", "0.2"}}, ",twist=0.3,weight=0.2"),
      remesh("dual-loop"),
      remesh("dual-hexagon-preserving", {{"twist", "0.3"}, {"weight", "0.2"}}, ",twist=0.3,weight=0.2"),
      remesh("checkerboard", {{"thickness", "0.3"}}, ",thickness=0.3"),
      remesh("dual-checkerboard", {{"thickness", "0.3"}}, ",thickness=0.3"),
      remesh("pentagon-preserving", {{"scale", "0.6"}}, ",scale=0.6"),
      remesh("dual-pentagon-preserving", {{"scale", "0.6"}}, ",scale=0.6"),
      remesh("double-stellate-misc", {{"height", "0.3"}, {"curve", "0.2"}}, ",height=0.3,curve=0.2"),
      remesh("fractal", {{"multiplier", "1.5"}}, ",multiplier=1.5"),
      // ---- high genus
      {"create-torus",
       "cube",
       {},
       {{"segments", "6"},
        {"radius", "3"},
        {"section-vertices", "5"},
        {"section-radius", "1"},
        {"rotation", "10"},
        {"twists", "1"},
        {"partial-twists", "2"},
        {"triangulate", "true"}},
       "create-torus:segments=6,radius=3,section-vertices=5,section-radius=1,rotation=10,twists=1,partial-twists=2,"
       "triangulate=true",
       {"segments", "8"}},
      // Scherk-Collins holes and triangulation exclude each other: a second row.
      {"create-torus",
       "cube",
       {},
       {{"scherk-collins", "true"},
        {"sc-pinch", "0.5"},
        {"sc-pinch-center", "0.4"},
        {"sc-pinch-width", "0.8"},
        {"sc-segments", "3"},
        {"sc-init-skip", "0"},
        {"sc-skip", "1"},
        {"sc-hole-twist", "2"},
        {"sc-segment-skip", "1"}},
       "create-torus:scherk-collins=true,sc-pinch=0.5,sc-pinch-center=0.4,sc-pinch-width=0.8,sc-segments=3,"
       "sc-init-skip=0,sc-skip=1,sc-hole-twist=2,sc-segment-skip=1",
       {"sc-segments", "2"}},
      {"add-handle",
       "cube",
       {corner_at(kRight, {1, 1, 1}), corner_at(kLeft, {-1, 1, 1})},
       {{"segments", "4"}, {"pinch", "0.5"}, {"pinch-center", "0.4"}, {"pinch-width", "0.8"}},
       "add-handle:f1=1,c1=3,f2=3,c2=2,segments=4,pinch=0.5,pinch-center=0.4,pinch-width=0.8",
       {"segments", "6"}},
      {"add-handle-closest",
       "cube",
       {face_at(kRight), face_at(kLeft)},
       {{"segments", "4"}},
       "add-handle-closest:f1=1,f2=3,segments=4",
       {"segments", "6"}},
      {"add-handle-hermite",
       "cube",
       {corner_at(kTop, {1, 1, 1}), corner_at(kFront, {-1, 1, 1})},
       {{"segments", "6"},
        {"weight1", "2"},
        {"weight2", "3"},
        {"symmetric", "false"},
        {"extra-twists", "1"},
        {"pinch", "0.5"},
        {"pinch-center", "0.4"},
        {"bubble", "0.8"},
        {"triangulate", "true"},
        {"normal-twist", "0.2"},
        {"bend-angle", "45"},
        {"bend-direction", "0;1;0"}},
       "add-handle-hermite:f1=0,c1=0,f2=4,c2=3,segments=6,weight1=2,weight2=3,symmetric=false,extra-twists=1,pinch=0.5,"
       "pinch-center=0.4,bubble=0.8,triangulate=true,normal-twist=0.2,bend-angle=45,bend-direction=0;1;0",
       {"weight1", "1.5"}},
      // Scherk-Collins holes and triangulation exclude each other: a second row.
      {"add-handle-hermite",
       "cube",
       {corner_at(kTop, {1, 1, 1}), corner_at(kFront, {-1, 1, 1})},
       {{"segments", "6"},
        {"scherk-collins", "true"},
        {"sc-pinch", "0.5"},
        {"sc-pinch-center", "0.4"},
        {"sc-pinch-width", "0.8"},
        {"sc-segments", "3"},
        {"sc-init-skip", "0"},
        {"sc-skip", "1"},
        {"sc-hole-twist", "2"},
        {"sc-segment-skip", "1"}},
       "add-handle-hermite:f1=0,c1=0,f2=4,c2=3,segments=6,weight1=1.4,weight2=1.4,scherk-collins=true,sc-pinch=0.5,"
       "sc-pinch-center=0.4,sc-pinch-width=0.8,sc-segments=3,sc-init-skip=0,sc-skip=1,sc-hole-twist=2,"
       "sc-segment-skip=1",
       {"sc-pinch", "0.7"}},
      {"add-handle-bezier",
       "cube",
       {corner_at(kRight, {1, 1, 1}), corner_at(kLeft, {-1, 1, 1})},
       {{"segments", "6"}, {"weight1", "2"}, {"weight2", "3"}, {"bend-angle", "45"}},
       "add-handle-bezier:f1=1,c1=3,f2=3,c2=2,segments=6,weight1=2,weight2=3,bend-angle=45",
       {"weight2", "1"}},
      {"rind-scaling",
       "cube",
       {face_at(kFront)},
       {{"scale", "0.8"}, {"cleanup", "false"}},
       "rind-scaling:faces=4,scale=0.8,cleanup=false",
       {"scale", "0.7"}},
      {"rind-thickness",
       "cube",
       {face_at(kFront)},
       {{"thickness", "0.3"}, {"cleanup", "false"}},
       "rind-thickness:faces=4,thickness=0.3,cleanup=false",
       {"thickness", "0.2"}},
      {"wireframe",
       "cube",
       {},
       {{"thickness", "0.3"}, {"split-valence2", "false"}},
       "wireframe:thickness=0.3,split-valence2=false",
       {"thickness", "0.2"}},
      {"wireframe2",
       "cube",
       {},
       {{"thickness", "0.3"}, {"width", "0.2"}, {"split-valence2", "false"}},
       "wireframe2:thickness=0.3,width=0.2,split-valence2=false",
       {"width", "0.3"}},
      {"columns",
       "cube",
       {},
       {{"thickness", "0.3"}, {"segments", "5"}},
       "columns:thickness=0.3,segments=5",
       {"segments", "6"}},
      {"sierpinski", "cube", {}, {{"levels", "2"}}, "sierpinski:levels=2", {"levels", "1"}},
      {"menger-sponge",
       "cube",
       {},
       {{"thickness", "0.4"}, {"collapse-threshold", "0.1"}, {"fractional", "true"}},
       "menger-sponge:thickness=0.4,collapse-threshold=0.1,fractional=true",
       {"thickness", "0.3"}},
      {"multi-face-handle",
       "cube",
       {face_at(kTop), face_at(kRight, true), face_at(kFront, true)},
       {{"method", "closest-edge"}, {"scale", "0.8"}, {"extrude-distance", "0.3"}, {"use-max-offsets", "true"}},
       "multi-face-handle:faces=0;1;4,method=closest-edge,scale=0.8,extrude-distance=0.3,use-max-offsets=true",
       {"method", "convex-hull"}},
      // ---- texture
      {"tile-texture", "cube", {}, {{"n", "4"}, {"seed", "2"}}, "tile-texture:n=4,seed=2", {"seed", "3"}},
      {"random-texture-coordinates", "cube", {}, {{"seed", "5"}}, "random-texture-coordinates:seed=5", {"seed", "6"}},
  };
}

// The line with `key` set to `value` (the row's change).
std::string with_value(const std::string& line, const std::string& key, const std::string& value) {
  auto [name, raw] = split_op_argument(line);
  std::string out = name + ":" + key + "=" + value;
  for (const auto& [k, v] : raw)
    if (k != key) out += "," + k + "=" + v;
  return out;
}

TEST(ToolSession, TheTableCoversEveryOperatorAndEveryParameter) {
  std::map<std::string, std::set<std::string>> set;  // per operator, the keys its rows set
  for (const Row& r : rows()) {
    EXPECT_NE(operator_registry().find(r.op), nullptr) << r.op;
    for (const auto& kv : r.values) set[r.op].insert(kv.first);
  }
  for (const OperatorSpec& s : operator_registry().all()) {
    EXPECT_TRUE(set.count(s.name) || s.params.empty() ||
                std::all_of(s.params.begin(), s.params.end(),
                            [](const ParamSpec& p) { return pick_kind(p.type) != PickKind::None; }))
        << s.name << " has no row";
    for (const ParamSpec& p : s.params)
      EXPECT_TRUE(pick_kind(p.type) != PickKind::None || set[s.name].count(p.name))
          << s.name << ": " << p.name << " is never set off its default";
  }
  std::set<std::string> ops;
  for (const Row& r : rows()) ops.insert(r.op);
  EXPECT_EQ(ops.size(), operator_registry().all().size());
}

TEST(ToolSession, EveryOperatorAsAUserUsesIt) {
  for (const Row& r : rows()) {
    SCOPED_TRACE(r.op);
    const OperatorSpec& spec = op(r.op);
    const Mesh start = fixture(r.fixture);
    Document doc(start);
    doc.set_check_deltas(true);
    ToolSession s(doc, spec);
    for (const Click& c : r.clicks) ASSERT_TRUE(click(s, doc.mesh(), c));
    ASSERT_TRUE(s.picks_complete()) << s.message();
    EXPECT_EQ(s.message(), "");
    for (const auto& [k, v] : r.values) s.set_value(k, v);
    EXPECT_EQ(s.cli_arguments(), r.line);

    ASSERT_TRUE(s.update()) << s.message();
    ASSERT_TRUE(s.has_preview());
    ASSERT_VALID(doc.mesh());
    const Mesh expected = cli_result(start, r.line);
    EXPECT_TRUE(doc.mesh() == expected) << "the preview is not what the command line makes";
    EXPECT_FALSE(doc.dirty()) << "a preview is not a change of the document";
    EXPECT_EQ(doc.undo_steps(), 0u);

    if (!r.change.first.empty()) {
      s.set_value(r.change.first, r.change.second);
      EXPECT_FALSE(s.has_preview()) << "a parameter change drops the preview";
      EXPECT_TRUE(doc.mesh() == start);
      ASSERT_TRUE(s.update()) << s.message();
      const Mesh changed = cli_result(start, with_value(r.line, r.change.first, r.change.second));
      EXPECT_TRUE(doc.mesh() == changed) << "the preview does not follow " << r.change.first;
      EXPECT_FALSE(changed == expected) << "the change of " << r.change.first << " changes nothing";
    }

    // Esc: the mesh as before, byte for byte.
    s.cancel();
    EXPECT_FALSE(s.has_preview());
    EXPECT_TRUE(doc.mesh() == start);
    EXPECT_EQ(write_dlfl_text(doc.mesh()), write_dlfl_text(start));

    // Preview again, Apply, undo, redo.
    ASSERT_TRUE(s.update()) << s.message();
    const Mesh preview = doc.mesh();
    ASSERT_TRUE(s.apply()) << s.message();
    EXPECT_TRUE(doc.mesh() == preview);
    EXPECT_EQ(doc.undo_steps(), 1u);
    EXPECT_EQ(doc.undo_label(), r.op);
    EXPECT_TRUE(doc.dirty());
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.mesh() == start);
    ASSERT_TRUE(doc.redo());
    EXPECT_TRUE(doc.mesh() == preview);
    EXPECT_EQ(doc.delta_mismatches(), 0u);
  }
}

// Picks on any mesh, for the defaults: where a user clicks, on the outside. Faces: the
// one farthest out and the one farthest from it (and a third for lists); corners: the
// first corners of those; vertices: the one farthest out (an isolated one when there is
// one); edges: the one farthest out.
void generic_clicks(ToolSession& s, const Mesh& m) {
  Vec3 mid{0, 0, 0};
  for (VertexId v : m.vertices()) mid = mid + m.position(v);
  mid = mid * (1.0 / double(m.num_vertices()));
  auto farthest = [&](const Vec3& from, std::vector<FaceId> not_these) {
    FaceId best;
    double far = -1;
    for (FaceId f : m.faces())
      if (std::find(not_these.begin(), not_these.end(), f) == not_these.end())
        if (const double d = distance(centroid(m, f), from); d > far) far = d, best = f;
    return best;
  };
  const FaceId a = farthest(mid, {});
  const FaceId b = farthest(centroid(m, a), {a});
  const FaceId c = farthest(mid, {a, b});
  VertexId v;
  EdgeId e;
  double far_v = -1, far_e = -1;
  for (VertexId x : m.vertices())
    if (const double d = distance(m.position(x), mid); d > far_v) far_v = d, v = x;
  for (VertexId x : m.vertices())
    if (m.is_point_sphere(x)) v = x;  // the one an isolated-vertex tool needs
  for (EdgeId x : m.edges())
    if (const double d = distance((m.position(m.edge_vertex(x, 0)) + m.position(m.edge_vertex(x, 1))) * 0.5, mid);
        d > far_e)
      far_e = d, e = x;
  std::map<PickKind, int> used;
  for (const PickSlot& slot : s.slots()) {
    if (!slot.clicked || !slot.param->required) continue;
    const std::vector<FaceId> fs = slot.many                ? std::vector<FaceId>{a, b, c}
                                   : used[slot.kind]++ == 0 ? std::vector<FaceId>{a}
                                                            : std::vector<FaceId>{b};
    switch (slot.kind) {
      case PickKind::Face:
        for (FaceId f : fs) s.pick(f, true);
        break;
      case PickKind::Corner:
        for (FaceId f : fs) s.pick(m.first_corner(f), true);
        break;
      case PickKind::Edge:
        s.pick(e);
        break;
      case PickKind::Vertex:
        s.pick(v);
        break;
      case PickKind::None:
        break;
    }
  }
}

TEST(ToolSession, DefaultsAfterThePicksSucceedForEveryTool) {
  for (const char* base : {"cube", "genus3"}) {
    for (const OperatorSpec& spec : operator_registry().all()) {
      SCOPED_TRACE(std::string(base) + " " + spec.name);
      const bool point = spec.name == "delete-vertex";
      Document doc(fixture(std::string(base) + (point ? "+point" : "")));
      ToolSession s(doc, spec);
      generic_clicks(s, doc.mesh());
      ASSERT_TRUE(s.picks_complete()) << s.message();
      // The texture tools need a mesh of quads: on genus3hexa1's hexagons they refuse, and
      // say what to do.
      const bool quads_only = spec.name == "tile-texture" || spec.name == "random-texture-coordinates";
      if (std::string(base) == "genus3" && quads_only) {
        EXPECT_FALSE(s.update());
        EXPECT_NE(s.message().find("apply catmull-clark"), std::string::npos) << s.message();
        continue;
      }
      // The multi-face handle's convex-hull method finds no hull face opposite any three
      // faces of genus3hexa1, whatever the distance (the operator's limit, left as it is;
      // its closest-edge method joins them).
      if (std::string(base) == "genus3" && spec.name == "multi-face-handle") {
        EXPECT_FALSE(s.update());
        s.set_value("method", "closest-edge");
      }
      EXPECT_TRUE(s.update()) << s.cli_arguments() << ": " << s.message();
      EXPECT_FALSE(s.message_is_error()) << s.message();
      if (s.has_preview()) {
        EXPECT_VALID(doc.mesh());
      }
    }
  }
}

// ---- the cases the modeler got wrong ---------------------------------------------------------

TEST(ToolSession, RindScalingFromOneClickedFacePunchesOneTunnel) {
  Document doc(cube_mesh());
  ToolSession s(doc, op("rind-scaling"));
  ASSERT_TRUE(s.pick(face_near(doc.mesh(), kFront)));
  EXPECT_EQ(s.cli_arguments(), "rind-scaling:faces=4");
  ASSERT_TRUE(s.update()) << s.message();
  EXPECT_EQ(s.message(), "1 tunnel(s), genus 0");
  // One shell inside the other, joined through one tunnel: a sphere, not an empty mesh.
  EXPECT_EQ(counts(doc.mesh()), (Counts{16, 28, 14, 1, 0}));
  EXPECT_TRUE(doc.mesh() == cli_result(cube_mesh(), "rind-scaling:faces=4"));
}

TEST(ToolSession, AddHandleClosestFromTwoClickedFacesAddsGenusOne) {
  Document doc(cube_mesh());
  ToolSession s(doc, op("add-handle-closest"));
  EXPECT_EQ(s.message(), "click the first face");
  ASSERT_TRUE(s.pick(face_near(doc.mesh(), kRight)));
  EXPECT_EQ(s.message(), "click the second face");
  ASSERT_TRUE(s.pick(face_near(doc.mesh(), kLeft)));
  EXPECT_EQ(s.message(), "");
  EXPECT_EQ(s.cli_arguments(), "add-handle-closest:f1=1,f2=3");
  ASSERT_TRUE(s.update()) << s.message();
  EXPECT_EQ(counts(doc.mesh()).genus, 1);
  ASSERT_TRUE(s.apply());
  EXPECT_EQ(counts(doc.mesh()).genus, 1);
  EXPECT_EQ(s.message(), "click the first face") << "a tool of single picks starts again";
}

TEST(ToolSession, HermiteWithItsDefaultsBuildsTheHandle) {
  // Opposite faces: the case the original refuses; the bend direction is computed
  // (operators.md 5.4), not 0 0 0, and the weights fit the model.
  Document doc(cube_mesh());
  ToolSession s(doc, op("add-handle-hermite"));
  ASSERT_TRUE(s.pick(doc.mesh().first_corner(face_near(doc.mesh(), kRight))));
  ASSERT_TRUE(s.pick(doc.mesh().first_corner(face_near(doc.mesh(), kLeft))));
  EXPECT_EQ(s.value("bend-direction"), "");
  EXPECT_EQ(s.value("weight1"), "2") << "the faces' distance apart, not 25";
  EXPECT_EQ(s.suggested().count("weight1"), 1u);
  ASSERT_TRUE(s.update()) << s.message();
  EXPECT_EQ(counts(doc.mesh()), (Counts{44, 88, 44, 1, 1}));
  // The handle stays near the cube (25 made it tens of units long).
  double reach = 0;
  for (VertexId v : doc.mesh().vertices()) reach = std::max(reach, length(doc.mesh().position(v)));
  EXPECT_LT(reach, 4.0);
  // A typed weight is the user's.
  s.set_value("weight1", "3");
  EXPECT_EQ(s.suggested().count("weight1"), 0u);
  EXPECT_EQ(s.value("weight1"), "3");
}

TEST(ToolSession, OpeningKeepsAFittingSelection) {
  Document doc(cube_mesh());
  Selection sel;
  sel.faces = {FaceId(1), FaceId(3), FaceId(4)};
  doc.set_selection(sel);
  {
    ToolSession s(doc, op("add-handle-closest"));  // two faces of the three
    EXPECT_TRUE(s.picks_complete());
    EXPECT_EQ(s.cli_arguments(), "add-handle-closest:f1=1,f2=3");
  }
  doc.set_selection(sel);
  {
    ToolSession s(doc, op("extrude-cubical"));  // all three
    EXPECT_EQ(s.cli_arguments(), "extrude-cubical:faces=1;3;4");
  }
  {
    ToolSession s(doc, op("insert-edge"));  // faces do not fit: corner mode, no picks
    EXPECT_EQ(doc.selection().mode, SelectionMode::Corners);
    EXPECT_TRUE(doc.selection().empty());
    EXPECT_EQ(s.message(), "click the first corner");
    EXPECT_EQ(s.pick_kind(), PickKind::Corner);
  }
}

TEST(ToolSession, MessagesAreClearedWhenNoLongerTrue) {
  Document doc(cube_mesh());
  ToolSession s(doc, op("extrude-cubical"));
  EXPECT_EQ(s.message(), "click one or more faces: the faces to extrude (or all)");
  s.pick(face_near(doc.mesh(), kFront));
  s.set_value("length", "500");  // out of range: refused in the panel's words
  EXPECT_FALSE(s.update());
  EXPECT_TRUE(s.message_is_error());
  EXPECT_EQ(s.message(), "Length: 500 is not valid: expected a number in [-100, 100]");
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  s.set_value("length", "1");
  EXPECT_EQ(s.message(), "") << "the old error stays beside a working preview";
  EXPECT_TRUE(s.update());
  EXPECT_FALSE(s.message_is_error());
}

TEST(ToolSession, ATypedValueThatIsNotANumberIsRefusedWithTheLabel) {
  Document doc(cube_mesh());
  ToolSession s(doc, op("catmull-clark"));
  s.set_value("levels", "two");
  EXPECT_FALSE(s.update());
  EXPECT_EQ(s.message(), "Levels: two is not valid: expected an integer");
  EXPECT_TRUE(doc.mesh() == cube_mesh());
}

TEST(ToolSession, ClosingWithoutApplyLeavesTheDocumentAsItWas) {
  Document doc(cube_mesh());
  {
    ToolSession s(doc, op("catmull-clark"));
    ASSERT_TRUE(s.update());
    EXPECT_EQ(doc.mesh().num_faces(), 24u);
  }
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  EXPECT_FALSE(doc.can_undo());
  EXPECT_FALSE(doc.dirty());
}

TEST(ToolSession, SavingDuringAPreviewWritesTheDocumentWithoutIt) {
  const std::string path = std::string(TOPMOD_BINARY_DIR) + "/tool_session_save.dlfl";
  Document doc(cube_mesh());
  ToolSession s(doc, op("catmull-clark"));
  ASSERT_TRUE(s.update());
  doc.save(path);
  EXPECT_EQ(read_mesh(path).mesh.num_faces(), 6u);
  EXPECT_FALSE(doc.dirty());
  std::remove(path.c_str());
}

TEST(ToolSession, PicksAreHandlesAndTheLineEchoesRanks) {
  // A mesh whose slots are not its ranks: face slot 0 freed by a deleted edge.
  Mesh m = cube_mesh();
  m.delete_edge(EdgeId(0));
  ASSERT_FALSE(m.is_alive(FaceId(0)) && m.is_alive(FaceId(1)));
  Document doc(m);
  ToolSession s(doc, op("extrude-cubical"));
  const FaceId front = face_near(doc.mesh(), kFront);
  ASSERT_TRUE(s.pick(front));
  EXPECT_EQ(doc.selection().faces, std::vector<FaceId>{front});
  EXPECT_EQ(s.cli_arguments(), "extrude-cubical:faces=" + std::to_string(rank_of(m, front)));
  EXPECT_NE(rank_of(m, front), front.idx);
  ASSERT_TRUE(s.update());
  EXPECT_TRUE(doc.mesh() == cli_result(m, s.cli_arguments()));
}

TEST(ToolSession, AClickAfterTheLastPickStartsThePicksAgain) {
  Document doc(cube_mesh());
  ToolSession s(doc, op("insert-edge"));
  const Mesh& m = doc.mesh();
  const FaceId front = face_near(m, kFront), top = face_near(m, kTop);
  s.pick(m.corner_at(front, 0));
  s.pick(m.corner_at(front, 2));
  ASSERT_TRUE(s.update());
  s.pick(m.corner_at(top, 1));  // drops the preview, starts again
  EXPECT_FALSE(s.has_preview());
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  EXPECT_EQ(s.message(), "click the second corner");
  EXPECT_EQ(s.cli_arguments(), "insert-edge:f1=0,c1=1");
}

TEST(ToolSession, VertexDragIsOnePreviewAndOneStep) {
  Document doc(cube_mesh());
  const VertexId v(0);
  {
    VertexDrag d(doc, {v});
    for (int i = 1; i <= 5; ++i) d.move({0.1 * i, 0, 0});
    EXPECT_EQ(doc.mesh().position(v), (Vec3{1.5, 1, 1}));
    EXPECT_EQ(doc.undo_steps(), 0u);
    EXPECT_TRUE(d.finish());
  }
  EXPECT_EQ(doc.undo_steps(), 1u);
  EXPECT_EQ(doc.undo_label(), "move vertices");
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  {
    VertexDrag d(doc, {v});
    d.move({0, 1, 0});
  }  // not finished: back where it was
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  EXPECT_EQ(doc.undo_steps(), 0u);
}

TEST(ToolSession, DeleteGoesThroughTheRegistry) {
  Document doc(cube_mesh());
  Selection sel;
  sel.mode = SelectionMode::Edges;
  sel.edges = {EdgeId(0), EdgeId(4)};  // two edges of face 1
  doc.set_selection(sel);
  EXPECT_EQ(delete_selected(doc, operator_registry()), 2u);
  Mesh expected = cube_mesh();
  run_operator(op("delete-edge"), expected, parse_params(op("delete-edge"), expected, {{"e", "0"}}));
  // Edge 4's rank after the first deletion is 3 (edge 0 is gone).
  run_operator(op("delete-edge"), expected, parse_params(op("delete-edge"), expected, {{"e", "3"}}));
  EXPECT_TRUE(doc.mesh() == expected);
  EXPECT_EQ(doc.undo_label(), "delete");
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == cube_mesh());

  sel.mode = SelectionMode::Vertices;
  sel.edges.clear();
  sel.vertices = {VertexId(0)};
  doc.set_selection(sel);
  try {
    delete_selected(doc, operator_registry());
    ADD_FAILURE() << "a vertex with edges was deleted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.op, "delete-vertex");
  }
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  EXPECT_EQ(doc.undo_steps(), 0u);
}

}  // namespace
}  // namespace topmod::testing
