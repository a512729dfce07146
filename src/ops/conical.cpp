#include "ops/conical.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"
#include "ops/elementary.h"
#include "ops/local_common.h"

namespace topmod {

using local::name_of;
using local::refuse;
using local::same_face_count;
using local::whole_mesh;

// ---- plane cut -------------------------------------------------------------------------------------

namespace {

struct Plane {
  Vec3 n, p0;
  double eps;
  double delta(const Vec3& p) const { return dot(n, p - p0); }
};

Plane make_plane(const Vec3& normal, const Vec3& point) { return {unit(normal), point, 1e-9 * (1 + length(point))}; }

// The cut itself. `region`: the positive vertices to cut off (the whole positive side
// when global); `edges`: every edge touching them.
PlaneCutResult cut(Mesh& m, const Plane& pl, const std::unordered_set<VertexId>& region,
                   const std::vector<EdgeId>& edges) {
  PlaneCutResult r;
  auto delta = [&](VertexId v) { return pl.delta(m.position(v)); };
  auto positive = [&](VertexId v) { return region.count(v) != 0; };
  auto on_plane = [&](VertexId v) { return !positive(v) && std::fabs(delta(v)) <= pl.eps; };

  std::unordered_set<VertexId> cutv;  // cap corners: new vertices and vertices on the plane
  std::vector<EdgeId> doomed;
  for (EdgeId e : edges) {
    const VertexId u = m.edge_vertex(e, 0), v = m.edge_vertex(e, 1);
    const bool pu = positive(u), pv = positive(v);
    if (!pu && !pv) continue;
    if (pu && pv) {
      doomed.push_back(e);
      continue;
    }
    const VertexId other = pu ? v : u;
    if (on_plane(other)) {
      cutv.insert(other);
      doomed.push_back(e);
      continue;
    }
    // A crossing edge: the new vertex on the plane, p = mid + t u.
    const Vec3 a = m.position(u), b = m.position(v);
    const Vec3 mid = (a + b) * 0.5, dir = unit(b - a);
    const double t = dot(pl.n, pl.p0 - mid) / dot(pl.n, dir);
    auto s = split_edge(m, e, mid + dir * t);
    cutv.insert(s.vertex);
    r.cut_vertices.push_back(s.vertex);
    doomed.push_back(pu ? s.first : s.second);  // first = u-w, second = w-v
  }
  // In every face, join each cap corner followed by a positive run to the cap corner
  // that ends the run: the run is cut off into its own face.
  std::vector<CornerId> enters;
  for (VertexId w : cutv)
    for (CornerId c : m.vertex_corners(w))
      if (positive(m.vertex(m.next(c)))) enters.push_back(c);
  for (CornerId c : enters) {
    CornerId x = m.next(c);
    while (!cutv.count(m.vertex(x))) x = m.next(x);
    if (x != c) m.insert_edge(c, x);
  }
  for (EdgeId e : doomed) {
    auto d = m.delete_edge(e, true);
    r.removed_vertices += size_t(d.point_spheres);
  }
  std::unordered_set<FaceId> seen;
  for (VertexId w : cutv) {
    if (!m.is_alive(w)) continue;
    for (CornerId c : m.vertex_corners(w)) {
      const FaceId f = m.face(c);
      if (!seen.insert(f).second) continue;
      bool all = true;
      for (CornerId y : m.face_corners(f)) all = all && cutv.count(m.vertex(y));
      if (all) r.caps.push_back(f);
    }
  }
  return r;
}

}  // namespace

PlaneCutResult peel(Mesh& m, const Vec3& normal, const Vec3& point) {
  if (length(normal) == 0) refuse("peel", "the cutting plane has no normal");
  const Plane pl = make_plane(normal, point);
  std::unordered_set<VertexId> region;
  for (VertexId v : m.vertices())
    if (pl.delta(m.position(v)) > pl.eps) region.insert(v);
  std::vector<EdgeId> edges;
  for (EdgeId e : m.edges()) edges.push_back(e);
  return cut(m, pl, region, edges);
}

namespace {

// The seed's positive region (depth-first through edges with both ends positive) and
// the edges touching it.
void local_region(const Mesh& m, const Plane& pl, VertexId seed, std::unordered_set<VertexId>& region,
                  std::vector<EdgeId>& edges) {
  std::vector<VertexId> stack{seed};
  region.insert(seed);
  std::unordered_set<EdgeId> seen;
  while (!stack.empty()) {
    const VertexId v = stack.back();
    stack.pop_back();
    if (m.is_point_sphere(v)) continue;
    for (CornerId c : m.vertex_corners(v)) {
      const EdgeId e = m.edge(c);
      if (seen.insert(e).second) edges.push_back(e);
      const VertexId w = m.vertex(m.next(c));
      if (!region.count(w) && pl.delta(m.position(w)) > pl.eps) {
        region.insert(w);
        stack.push_back(w);
      }
    }
  }
}

}  // namespace

PlaneCutResult local_cut(Mesh& m, const Vec3& normal, const Vec3& point, VertexId seed) {
  local::require_alive(m, seed, "local-cut");
  if (length(normal) == 0) refuse("local-cut", "the cutting plane has no normal");
  const Plane pl = make_plane(normal, point);
  if (!(pl.delta(m.position(seed)) > pl.eps))
    refuse("local-cut", name_of(m, seed) + " is not on the positive side of the plane");
  std::unordered_set<VertexId> region;
  std::vector<EdgeId> edges;
  local_region(m, pl, seed, region, edges);
  return cut(m, pl, region, edges);
}

// ---- cut-edges / cut-vertices / cut-faces ---------------------------------------------------------

namespace {

struct PlannedCut {
  Plane plane;
  VertexId seed;
};

CutResult run_cuts(Mesh& m, const std::vector<PlannedCut>& cuts, bool global) {
  CutResult r;
  for (const PlannedCut& c : cuts) {
    PlaneCutResult pr;
    if (global) {
      pr = peel(m, c.plane.n, c.plane.p0);
    } else {
      if (!m.is_alive(c.seed) || !(c.plane.delta(m.position(c.seed)) > c.plane.eps)) {
        ++r.skipped;
        continue;
      }
      std::unordered_set<VertexId> region;
      std::vector<EdgeId> edges;
      local_region(m, c.plane, c.seed, region, edges);
      pr = cut(m, c.plane, region, edges);
    }
    r.caps.insert(r.caps.end(), pr.caps.begin(), pr.caps.end());
    ++r.cuts;
  }
  // Later cuts may have merged or removed earlier caps.
  std::vector<FaceId> alive;
  for (FaceId f : r.caps)
    if (m.is_alive(f) && std::find(alive.begin(), alive.end(), f) == alive.end()) alive.push_back(f);
  r.caps = alive;
  return r;
}

// Adds the cut of element `what` by `plane` from `seed`. A plane whose seed is not
// strictly on its positive side cuts nothing off: refuse.
void plan_cut(std::vector<PlannedCut>& cuts, const std::string& op, const Mesh& m, const Plane& plane, VertexId seed,
              const std::string& what) {
  if (length(plane.n) < 0.5) refuse(op, what + " has no normal (degenerate)");
  if (!(plane.delta(m.position(seed)) > plane.eps))
    refuse(op,
           "the cutting plane of " + what + " cuts nothing off (the offset is too small or the element is concave)");
  cuts.push_back({plane, seed});
}

// The point through which an element's cutting plane passes: the mean, over the edges
// leaving the element, of the point `offset` of the way along each from the element.
struct OffsetMean {
  explicit OffsetMean(double t) : offset(t) {}
  double offset;
  Vec3 sum;
  int count = 0;
  // The edge of corner c, walked from c's vertex.
  void add(const Mesh& m, CornerId c) {
    sum += lerp(m.position(m.vertex(c)), m.position(m.vertex(m.next(c))), offset);
    ++count;
  }
  Vec3 mean() const { return sum / double(count); }
};

}  // namespace

CutResult cut_edges(Mesh& m, const std::vector<EdgeId>& edges, const CutParams& p) {
  const std::string op = "cut-edges";
  cut_params().check(op, p);
  local::require_edges(m, edges, op);
  std::vector<PlannedCut> cuts;
  for (EdgeId e : edges) {
    if (m.is_self_loop(e)) refuse(op, name_of(m, e) + " is a self-loop");
    const VertexId v1 = m.edge_vertex(e, 0), v2 = m.edge_vertex(e, 1);
    OffsetMean at(p.offset);
    for (VertexId v : {v1, v2})
      for (CornerId c : m.vertex_corners(v))
        if (m.edge(c) != e) at.add(m, c);
    if (at.count == 0) refuse(op, name_of(m, e) + " has no other edges at its ends");
    const Vec3 n = face_normal(m, m.face(m.side(e, 0))) + face_normal(m, m.face(m.side(e, 1)));
    plan_cut(cuts, op, m, make_plane(n, at.mean()), v1, name_of(m, e));
  }
  return run_cuts(m, cuts, p.global);
}

CutResult cut_vertices(Mesh& m, const std::vector<VertexId>& vertices, const CutParams& p) {
  const std::string op = "cut-vertices";
  cut_params().check(op, p);
  local::require_vertices(m, vertices, op);
  std::vector<PlannedCut> cuts;
  for (VertexId v : vertices) {
    if (m.is_point_sphere(v)) refuse(op, name_of(m, v) + " is isolated (it has no edges)");
    OffsetMean at(p.offset);
    for (CornerId c : m.vertex_corners(v)) at.add(m, c);
    plan_cut(cuts, op, m, make_plane(vertex_normal(m, v), at.mean()), v, name_of(m, v));
  }
  return run_cuts(m, cuts, p.global);
}

CutResult cut_faces(Mesh& m, const std::vector<FaceId>& faces, const CutParams& p) {
  const std::string op = "cut-faces";
  cut_params().check(op, p);
  local::require_faces(m, faces, op);
  std::vector<PlannedCut> cuts;
  for (FaceId f : faces) {
    OffsetMean at(p.offset);
    for (CornerId fc : m.face_corners(f))
      for (CornerId c : m.vertex_corners(m.vertex(fc)))
        if (m.face(c) != f && m.face(m.mate(c)) != f) at.add(m, c);  // not an edge bounding f
    if (at.count == 0) refuse(op, name_of(m, f) + " has no edges leaving it");
    const Vec3 n = face_normal(m, f);
    if (length(n) < 0.5) refuse(op, name_of(m, f) + " has no normal (degenerate)");
    Plane pl = make_plane(n, at.mean());
    VertexId seed;
    double best = 0;
    for (CornerId fc : m.face_corners(f)) {
      const double d = pl.delta(m.position(m.vertex(fc)));
      if (!seed.valid() || d > best) {
        best = d;
        seed = m.vertex(fc);
      }
    }
    plan_cut(cuts, op, m, pl, seed, name_of(m, f));
  }
  return run_cuts(m, cuts, p.global);
}

// ---- convex hull ------------------------------------------------------------------------------------

namespace {

struct HullFace {
  std::array<uint32_t, 3> v;
  Vec3 n;
  double d = 0;
  std::vector<uint32_t> outside;
  bool alive = true;
};

uint64_t key(uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; }

// The axis-aligned box of the points (at least one): {low corner, high corner}.
std::pair<Vec3, Vec3> bounds(const std::vector<Vec3>& pts) {
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& p : pts)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  return {lo, hi};
}

}  // namespace

std::vector<std::array<uint32_t, 3>> convex_hull_triangles(const std::vector<Vec3>& pts) {
  const std::string op = "convex-hull";
  const size_t np = pts.size();
  if (np < 4) refuse(op, "needs at least 4 points (the mesh has " + std::to_string(np) + ")");
  const auto [lo, hi] = bounds(pts);
  const double scale = std::max(length(hi - lo), 1e-300);
  const double eps = 1e-10 * scale;

  // The initial tetrahedron: the extremes along the widest axis, the point farthest
  // from their line, the point farthest from their plane.
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
  uint32_t i0 = 0, i1 = 0;
  for (uint32_t i = 0; i < np; ++i) {
    if (pts[i][axis] < pts[i0][axis]) i0 = i;
    if (pts[i][axis] > pts[i1][axis]) i1 = i;
  }
  if (distance(pts[i0], pts[i1]) <= eps) refuse(op, "all points coincide");
  const Vec3 dir = unit(pts[i1] - pts[i0]);
  uint32_t i2 = i0;
  double best = -1;
  for (uint32_t i = 0; i < np; ++i) {
    const double d = length(cross(pts[i] - pts[i0], dir));
    if (d > best) best = d, i2 = i;
  }
  if (best <= eps) refuse(op, "all points lie on a line");
  const Vec3 pn = unit(cross(pts[i1] - pts[i0], pts[i2] - pts[i0]));
  uint32_t i3 = i0;
  best = -1;
  for (uint32_t i = 0; i < np; ++i) {
    const double d = std::fabs(dot(pts[i] - pts[i0], pn));
    if (d > best) best = d, i3 = i;
  }
  if (best <= eps) refuse(op, "all points lie in one plane");
  if (dot(pts[i3] - pts[i0], pn) > 0) std::swap(i1, i2);  // (i0 i1 i2) faces away from i3

  std::vector<HullFace> faces;
  std::unordered_map<uint64_t, uint32_t> edge_face;  // directed edge -> its face
  auto add_face = [&](uint32_t a, uint32_t b, uint32_t c) {
    HullFace f;
    f.v = {a, b, c};
    f.n = unit(cross(pts[b] - pts[a], pts[c] - pts[a]));
    f.d = dot(f.n, pts[a]);
    faces.push_back(std::move(f));
    const uint32_t id = uint32_t(faces.size() - 1);
    edge_face[key(a, b)] = id;
    edge_face[key(b, c)] = id;
    edge_face[key(c, a)] = id;
    return id;
  };
  auto dist = [&](const HullFace& f, uint32_t p) { return dot(f.n, pts[p]) - f.d; };
  std::vector<uint32_t> open;  // faces that may have outside points
  for (auto [a, b, c] : {std::array<uint32_t, 3>{i0, i1, i2}, {i0, i3, i1}, {i1, i3, i2}, {i2, i3, i0}})
    open.push_back(add_face(a, b, c));
  for (uint32_t i = 0; i < np; ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    for (uint32_t f = 0; f < 4; ++f)
      if (dist(faces[f], i) > eps) {
        faces[f].outside.push_back(i);
        break;
      }
  }

  std::vector<uint32_t> visible, stack;
  std::vector<char> mark;
  while (!open.empty()) {
    const uint32_t f0 = open.back();
    open.pop_back();
    if (!faces[f0].alive || faces[f0].outside.empty()) continue;
    // The farthest outside point of f0 is certainly a hull vertex.
    uint32_t apex = faces[f0].outside[0];
    double far = dist(faces[f0], apex);
    for (uint32_t p : faces[f0].outside)
      if (dist(faces[f0], p) > far) far = dist(faces[f0], p), apex = p;
    // Faces visible from the apex, found through neighbours.
    visible.clear();
    mark.assign(faces.size(), 0);
    stack.assign(1, f0);
    mark[f0] = 1;
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      visible.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = faces[f].v[k], b = faces[f].v[(k + 1) % 3];
        auto it = edge_face.find(key(b, a));
        if (it == edge_face.end()) continue;
        const uint32_t g = it->second;
        if (!mark[g] && faces[g].alive && dist(faces[g], apex) > eps) {
          mark[g] = 1;
          stack.push_back(g);
        }
      }
    }
    // The horizon: edges of visible faces whose neighbour is not visible.
    std::vector<std::pair<uint32_t, uint32_t>> horizon;
    for (uint32_t f : visible)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = faces[f].v[k], b = faces[f].v[(k + 1) % 3];
        auto it = edge_face.find(key(b, a));
        if (it == edge_face.end() || !mark[it->second]) horizon.push_back({a, b});
      }
    std::vector<uint32_t> orphans;
    for (uint32_t f : visible) {
      faces[f].alive = false;
      for (uint32_t p : faces[f].outside)
        if (p != apex) orphans.push_back(p);
      faces[f].outside.clear();
      for (int k = 0; k < 3; ++k) {
        auto it = edge_face.find(key(faces[f].v[k], faces[f].v[(k + 1) % 3]));
        if (it != edge_face.end() && it->second == f) edge_face.erase(it);
      }
    }
    std::vector<uint32_t> made;
    for (auto [a, b] : horizon) made.push_back(add_face(a, b, apex));
    for (uint32_t p : orphans)
      for (uint32_t f : made)
        if (dist(faces[f], p) > eps) {
          faces[f].outside.push_back(p);
          break;
        }
    for (uint32_t f : made)
      if (!faces[f].outside.empty()) open.push_back(f);
  }
  std::vector<std::array<uint32_t, 3>> out;
  for (const HullFace& f : faces)
    if (f.alive) out.push_back(f.v);
  return out;
}

Mesh convex_hull_mesh(const std::vector<Vec3>& points) {
  PolygonMeshInput in;
  in.positions = points;
  for (const auto& t : convex_hull_triangles(points)) in.add_face({t[0], t[1], t[2]});
  BuildOptions o;
  o.drop_unused_vertices = true;
  return build_polygon_mesh(in, o);
}

namespace {
std::vector<Vec3> vertex_positions(const Mesh& m) {
  std::vector<Vec3> p;
  for (VertexId v : m.vertices()) p.push_back(m.position(v));
  return p;
}

Mesh box_mesh(const Vec3& c, double h) {
  PolygonMeshInput in;
  for (int i = 0; i < 8; ++i) in.positions.push_back(c + Vec3{(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h});
  // Counter-clockwise from outside.
  in.add_face({0, 2, 3, 1});  // z-
  in.add_face({4, 5, 7, 6});  // z+
  in.add_face({0, 1, 5, 4});  // y-
  in.add_face({2, 6, 7, 3});  // y+
  in.add_face({0, 4, 6, 2});  // x-
  in.add_face({1, 3, 7, 5});  // x+
  return build_polygon_mesh(in);
}
}  // namespace

void convex_hull(Mesh& m) { m = convex_hull_mesh(vertex_positions(m)); }

void dual_convex_hull(Mesh& m) {
  const std::vector<Vec3> pts = vertex_positions(m);
  if (pts.size() < 4)
    refuse("dual-convex-hull", "needs at least 4 points (the mesh has " + std::to_string(pts.size()) + ")");
  const Mesh hull = convex_hull_mesh(pts);
  std::vector<std::pair<Vec3, Vec3>> planes;  // normal, point
  for (VertexId w : hull.vertices()) planes.push_back({vertex_normal(hull, w), hull.position(w)});
  const auto [lo, hi] = bounds(pts);
  const Vec3 c = (lo + hi) * 0.5;
  double h = 0;
  for (int i = 0; i < 3; ++i) h = std::max(h, (hi[i] - lo[i]) * 0.5);
  h *= 2;
  Mesh result;
  for (int attempt = 0; attempt < 30; ++attempt, h *= 2) {
    result = box_mesh(c, h);
    for (auto& [n, p] : planes) peel(result, n, p);
    bool touches_box = false;
    for (VertexId v : result.vertices()) {
      const Vec3 d = result.position(v) - c;
      if (std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)}) >= h * (1 - 1e-9)) touches_box = true;
    }
    if (!touches_box) break;
  }
  m = std::move(result);
}

// ---- parameters and registry ---------------------------------------------------------------------

const ParamSet<CutParams>& cut_params() {
  static const auto set =
      ParamSet<CutParams>()
          .add(&CutParams::offset, number("offset", 0, 2, "fraction along the edges where the plane passes"))
          .add(&CutParams::global, flag("global", "cut the whole mesh by each plane, not only the element's region"));
  return set;
}

void register_conical_operators(Registry& reg) {
  auto add = [&](OperatorName name, std::string desc, std::vector<ParamSpec> params, OperatorRun run,
                 ResultEstimate estimate) {
    OperatorSpec s = operator_spec("Conical", std::move(name), std::move(desc), std::move(params), std::move(run));
    s.estimate_faces = std::move(estimate);
    reg.add(std::move(s));
  };
  auto result = [](const CutResult& r) {
    OperatorResult res;
    res.faces = r.caps;
    res.message = std::to_string(r.cuts) + " cut(s)" + (r.skipped ? ", " + std::to_string(r.skipped) + " skipped" : "");
    return res;
  };
  // Each cut of an edge or a vertex adds its cap; a face's cut takes the face off with the
  // slab and leaves the cap in its place. Cuts that overlap make fewer (a cut whose seed an
  // earlier one took off is skipped).
  add(
      {"cut-edges", "Cut by Edge"}, "Chamfer edges by planes",
      joined({edges("edges", "the edges (or all)")}, cut_params().specs()),
      [=](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return result(cut_edges(m, v.get_edges("edges"), cut_params().read(v)));
      },
      [](const Mesh& m, const ParamValues& v) { return double(m.num_faces() + v.get_edges("edges").size()); });
  add(
      {"cut-vertices", "Cut by Vertex"}, "Truncate vertices by planes",
      joined({vertices("vertices", "the vertices (or all)")}, cut_params().specs()),
      [=](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return result(cut_vertices(m, v.get_vertices("vertices"), cut_params().read(v)));
      },
      [](const Mesh& m, const ParamValues& v) { return double(m.num_faces() + v.get_vertices("vertices").size()); });
  add(
      {"cut-faces", "Cut by Face"}, "Cut a slab off faces by planes parallel to them",
      joined({faces("faces", "the faces (or all)")}, cut_params().specs()),
      [=](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return result(cut_faces(m, v.get_faces("faces"), cut_params().read(v)));
      },
      same_face_count);
  // A hull of V points in convex position has 2V - 4 triangles; the tangent planes of the
  // dual hull bound one face per hull vertex.
  add({"convex-hull", "Convex Hull"}, "Replace the mesh by the convex hull of its vertices (triangles)", {},
      whole_mesh(convex_hull),
      [](const Mesh& m, const ParamValues&) { return std::max(0.0, 2.0 * double(m.num_vertices()) - 4); });
  add({"dual-convex-hull", "Dual Convex Hull"},
      "Replace the mesh by the polytope of the tangent planes at its hull's vertices", {}, whole_mesh(dual_convex_hull),
      [](const Mesh& m, const ParamValues&) { return double(m.num_vertices()); });
}

}  // namespace topmod
