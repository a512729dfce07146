#include "ops/basics.h"

#include <cmath>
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

// ---- collapse-edge -------------------------------------------------------------------------

std::string why_not_collapse_edge(const Mesh& m, EdgeId e) {
  if (!m.is_alive(e)) return "there is no edge #" + std::to_string(e.idx);
  if (m.is_self_loop(e)) return "";
  const VertexId v2 = m.edge_vertex(e, 1);
  // Re-hanging a self-loop of v2 would have to move both of its ends at once.
  for (CornerId c : m.vertex_corners(v2))
    if (m.vertex(m.next(c)) == v2) return name_of(m, v2) + " (an end of the edge) has a self-loop";
  return "";
}

bool can_collapse_edge(const Mesh& m, EdgeId e) { return why_not_collapse_edge(m, e).empty(); }

namespace {

// The collapse itself, without checks. e = (v1, v2), not a self-loop.
CollapseEdgeResult collapse_unchecked(Mesh& m, EdgeId e) {
  const VertexId v1 = m.edge_vertex(e, 0), v2 = m.edge_vertex(e, 1);
  const Vec3 mid = (m.position(v1) + m.position(v2)) * 0.5;
  const CornerId s = m.side(e, 0), t = m.side(e, 1);  // s at v1, t at v2
  // Corners that survive and end up in what were e's two faces, when those were
  // triangles (they become 2-gons).
  CornerId cand[2];
  if (m.degree(m.face(s)) == 3) cand[0] = m.prev(s);
  if (m.degree(m.face(t)) == 3) cand[1] = m.next(t);

  // Around v2, the face of t reads (x, v2, v1, ..). Cutting the triangle (x v2 v1) off
  // with an edge v1-x and deleting the old edge x-v2 moves that edge from v2 to v1;
  // the face of t then reads (x', v2, v1, ..) with the next neighbour x'. When only e
  // is left, v2 hangs off v1 and deleting e removes it.
  const CornerId c0 = t;
  while (m.valence(v2) > 1) {
    const CornerId cx = m.prev(c0), cv = m.next(c0);
    const EdgeId ei = m.edge(cx);
    if (cx == cv) {
      // The face of t is the 2-gon (v1 v2) of a parallel edge: it would shrink to a
      // loop; delete the parallel edge instead.
      m.delete_edge(ei, false);
      continue;
    }
    m.insert_edge(cv, cx);
    m.delete_edge(ei, false);
  }
  m.delete_edge(m.edge(c0), true);
  m.set_position(v1, mid);

  CollapseEdgeResult r;
  r.vertex = v1;
  for (CornerId c : cand) {
    if (c.valid() && m.is_alive(c) && m.degree(m.face(c)) == 2) {
      m.delete_edge(m.edge(c), true);
      ++r.removed_2gons;
    }
  }
  return r;
}

}  // namespace

CollapseEdgeResult collapse_edge(Mesh& m, EdgeId e) {
  const std::string why = why_not_collapse_edge(m, e);
  if (!why.empty()) refuse("collapse-edge", why);
  if (m.is_self_loop(e)) {
    CollapseEdgeResult r;
    r.vertex = m.edge_vertex(e, 0);
    m.delete_edge(e, true);
    if (!m.is_alive(r.vertex)) r.vertex = VertexId();
    return r;
  }
  return collapse_unchecked(m, e);
}

// ---- subdivide-edge -------------------------------------------------------------------------

std::vector<std::vector<VertexId>> subdivide_edges(Mesh& m, const std::vector<EdgeId>& edges,
                                                   const SubdivideEdgeParams& p) {
  const std::string op = "subdivide-edge";
  subdivide_edge_params().check(op, p);
  local::require_edges(m, edges, op);
  std::vector<std::vector<VertexId>> out;
  for (EdgeId e : edges) {
    const VertexId u = m.edge_vertex(e, 0), v = m.edge_vertex(e, 1);
    const Vec3 p1 = m.position(u), p2 = m.position(v);
    std::vector<VertexId> made;
    EdgeId cur = e;  // the piece still reaching v
    for (int i = 1; i < p.pieces; ++i) {
      const VertexId a = m.edge_vertex(cur, 0);
      auto r = split_edge(m, cur, p1 + (p2 - p1) * (double(i) / p.pieces));
      made.push_back(r.vertex);
      cur = (a == v) ? r.first : r.second;
    }
    out.push_back(std::move(made));
  }
  return out;
}

// ---- splice-corners -------------------------------------------------------------------------

std::string why_not_splice_corners(const Mesh& m, CornerId c1, CornerId c2) {
  if (!m.is_alive(c1) || !m.is_alive(c2)) return "a corner does not exist";
  if (c1 == c2) return "the two corners are the same";
  if (m.vertex(c1) == m.vertex(c2)) return "the two corners are at the same vertex (nothing to identify)";
  if (m.face(c1) == m.face(c2) && (m.next(c1) == c2 || m.next(c2) == c1))
    return "the two corners are joined by an edge of their face (use collapse-edge)";
  // The new edge is collapsed with v2 = vertex(c2) re-hung on vertex(c1).
  for (CornerId c : m.vertex_corners(m.vertex(c2)))
    if (!m.is_point_sphere(m.vertex(c2)) && m.vertex(m.next(c)) == m.vertex(c2))
      return name_of(m, m.vertex(c2)) + " has a self-loop";
  return "";
}

SpliceCornersResult splice_corners(Mesh& m, CornerId c1, CornerId c2) {
  const std::string why = why_not_splice_corners(m, c1, c2);
  if (!why.empty()) refuse("splice-corners", why);
  SpliceCornersResult r;
  r.same_face = m.face(c1) == m.face(c2);
  auto j = m.insert_edge(c1, c2);
  r.vertex = collapse_unchecked(m, j.edge).vertex;
  return r;
}

// ---- connect-edges ----------------------------------------------------------------------------

std::string why_not_connect_edges(const Mesh& m, CornerId c1, CornerId c2) {
  if (!m.is_alive(c1) || !m.is_alive(c2)) return "a corner does not exist";
  if (c1 == c2) return "both sides are the same side of one edge";
  if (!m.mate(c1).valid() || !m.mate(c2).valid()) return "a point-sphere corner starts no edge side";
  if (m.face(c1) == m.face(c2) && (m.next(c1) == c2 || m.next(c2) == c1))
    return "the two sides follow each other in their face (connecting them would make a 1-gon)";
  return "";
}

ConnectEdgesResult connect_edges(Mesh& m, CornerId c1, CornerId c2) {
  const std::string why = why_not_connect_edges(m, c1, c2);
  if (!why.empty()) refuse("connect-edges", why);
  auto r = connect_sides(m, c1, c2, false);
  return {r.first, r.second};
}

// ---- cleanup-2gons, valence-2 vertices ---------------------------------------------------------

size_t cleanup_2gons(Mesh& m) {
  std::vector<FaceId> twos;
  for (FaceId f : m.faces())
    if (m.degree(f) == 2) twos.push_back(f);
  size_t removed = 0;
  for (FaceId f : twos) {
    if (!m.is_alive(f) || m.degree(f) != 2) continue;
    m.delete_edge(m.edge(m.first_corner(f)), true);
    ++removed;
  }
  return removed;
}

size_t remove_valence2_vertices(Mesh& m) {
  std::vector<VertexId> vs;
  for (VertexId v : m.vertices())
    if (m.valence(v) == 2) vs.push_back(v);
  size_t removed = 0;
  for (VertexId v : vs) {
    if (!m.is_alive(v) || m.valence(v) != 2) continue;
    const CornerId c = m.corner(v), p = m.prev(c), q = m.next(c);
    if (m.vertex(p) == m.vertex(q)) continue;  // a 2-gon spike (or a lone loop)
    const EdgeId e1 = m.edge(c), e2 = m.edge(p);
    // (p v q ..) splits into the triangle (p v q) and (q .. p); deleting v's edges
    // merges the triangle into the face on v's other side and frees v.
    m.insert_edge(p, q);
    m.delete_edge(e1, false);
    m.delete_edge(e2, true);
    ++removed;
  }
  return removed;
}

std::vector<VertexId> split_valence2_vertices(Mesh& m, const SplitValence2Params& p) {
  split_valence2_params().check("split-valence2-vertices", p);
  std::vector<VertexId> vs;
  for (VertexId v : m.vertices())
    if (m.valence(v) == 2) vs.push_back(v);
  std::vector<VertexId> made;
  for (VertexId v : vs) {
    const CornerId c = m.corner(v), c2 = m.next_around_vertex(c);
    const EdgeId e1 = m.edge(c), e2 = m.edge(c2);
    if (e1 == e2) continue;  // a self-loop: no two distinct edges
    const VertexId a = m.vertex(m.next(c)), b = m.vertex(m.next(c2));
    const Vec3 o = m.position(v);
    const Vec3 u1 = unit(m.position(a) - o), u2 = unit(m.position(b) - o);
    const double l1 = distance(m.position(a), o), l2 = distance(m.position(b), o);
    auto r = split_edge(m, e2, o);
    if (p.offset > 0) {
      m.set_position(v, o + unit(u1 - u2) * p.offset);
      m.set_position(r.vertex, o + unit(u2 - u1) * p.offset);
    } else {
      m.set_position(v, o + unit(u1 - u2) * (0.1 * l1));
      m.set_position(r.vertex, o + unit(u2 - u1) * (0.1 * l2));
    }
    made.push_back(r.vertex);
  }
  return made;
}

// ---- subdivide-face ---------------------------------------------------------------------------

namespace {

// Sets every corner of v to the given attributes (those the mesh has).
void set_vertex_attributes(Mesh& m, VertexId v, const Vec2& t, const Vec3& n) {
  for (CornerId c : m.vertex_corners(v)) {
    if (m.has_texcoords()) m.set_texcoord(c, t);
    if (m.has_normals()) m.set_normal(c, n);
  }
}

}  // namespace

SubdivideFaceResult subdivide_faces(Mesh& m, const std::vector<FaceId>& faces, const SubdivideFaceParams& p) {
  const std::string op = p.use_quads ? "subdivide-face" : "triangulate-face";
  local::require_faces(m, faces, op);
  for (FaceId f : faces)
    if (m.degree(f) < 3)
      refuse(op, name_of(m, f) + " has " + std::to_string(m.degree(f)) + " corner(s); at least 3 needed");

  struct Center {
    Vec3 p;
    Vec2 t;
    Vec3 n;
  };
  std::vector<Center> centers;
  for (FaceId f : faces) {
    Center c{centroid(m, f), {}, {}};
    double k = 0;
    for (CornerId x : m.face_corners(f)) {
      c.t += m.texcoord(x);
      c.n += m.normal(x);
      k += 1;
    }
    c.t = c.t / k;
    c.n = c.n / k;
    centers.push_back(c);
  }
  SubdivideFaceResult r;
  if (!p.use_quads) {
    for (size_t i = 0; i < faces.size(); ++i) {
      auto fr = fan(m, faces[i], centers[i].p);
      set_vertex_attributes(m, fr.apex, centers[i].t, centers[i].n);
      r.centers.push_back(fr.apex);
      r.faces.insert(r.faces.end(), fr.faces.begin(), fr.faces.end());
    }
    return r;
  }
  // Every edge of the selection once (an edge between two selected faces, or used
  // twice by one face, is split once). Splitting one edge leaves the others' ids alone.
  std::vector<EdgeId> edges;
  std::unordered_set<EdgeId> seen;
  for (FaceId f : faces)
    for (CornerId c : m.face_corners(f))
      if (seen.insert(m.edge(c)).second) edges.push_back(m.edge(c));
  std::unordered_set<VertexId> mids;
  for (EdgeId e : edges) {
    const Vec3 mid = (m.position(m.edge_vertex(e, 0)) + m.position(m.edge_vertex(e, 1))) * 0.5;
    auto s = split_edge(m, e, mid);
    mids.insert(s.vertex);
    r.edge_points.push_back(s.vertex);
  }
  for (size_t i = 0; i < faces.size(); ++i) {
    const FaceId f = faces[i];
    CornerId m0 = m.first_corner(f);
    while (!mids.count(m.vertex(m0))) m0 = m.next(m0);
    auto apex = m.create_vertex(centers[i].p);
    // Hang the centre off a midpoint: (m0* c m0 o1 m1 ..); then cut the quads
    // (c, m_(i-1), o_i, m_i) off one by one.
    m.insert_edge(m0, apex.corner);
    CornerId a = apex.corner;
    while (m.degree(m.face(a)) > 4) {
      auto j = m.insert_edge(a, m.next(m.next(m.next(a))));
      r.faces.push_back(j.other_face);
      a = j.c1_copy;
    }
    r.faces.push_back(m.face(a));
    set_vertex_attributes(m, apex.vertex, centers[i].t, centers[i].n);
    r.centers.push_back(apex.vertex);
  }
  return r;
}

// ---- reorder-face, reverse-orientation ------------------------------------------------------------

void reorder_face(Mesh& m, CornerId c) {
  local::require_alive(m, c, "reorder-face");
  m.set_first_corner(c);
}

void reverse_orientation(Mesh& m) {
  // Corners are numbered face by face in the rebuilt mesh. In the reversed face the
  // corner of vertex v_i runs v_i -> v_(i-1); its mate is the corner that now runs
  // v_(i-1) -> v_i, which is next(mate(prev(c))) in the old numbering.
  std::vector<uint32_t> vmap(m.vertex_capacity(), Mesh::kNone), cmap(m.corner_capacity(), Mesh::kNone);
  CornerMeshInput in;
  for (VertexId v : m.vertices()) {
    vmap[v.idx] = uint32_t(in.positions.size());
    in.positions.push_back(m.position(v));
  }
  std::vector<CornerId> order;
  order.reserve(m.num_corners());
  for (FaceId f : m.faces()) {
    const CornerId c0 = m.first_corner(f);
    CornerId c = c0;
    do {
      cmap[c.idx] = uint32_t(order.size());
      order.push_back(c);
      c = m.prev(c);
    } while (c != c0);
    in.face_offsets.push_back(uint32_t(order.size()));
    if (m.has_materials()) in.face_materials.push_back(m.material(f));
    if (m.has_boundary_marks()) in.face_boundary.push_back(m.is_boundary(f) ? 1 : 0);
  }
  for (CornerId c : order) {
    in.corner_vertex.push_back(vmap[m.vertex(c).idx]);
    in.corner_mate.push_back(m.mate(c).valid() ? cmap[m.next(m.mate(m.prev(c))).idx] : Mesh::kNone);
    if (m.has_texcoords()) in.texcoords.push_back(m.texcoord(c));
    if (m.has_normals()) in.normals.push_back(-m.normal(c));
  }
  in.material_names = m.material_names();
  m = build_corner_mesh(std::move(in), true);
}

// ---- geometry ----------------------------------------------------------------------------------

void planarize(Mesh& m) {
  std::vector<Vec3> c(m.face_capacity()), n(m.face_capacity());
  for (FaceId f : m.faces()) {
    c[f.idx] = centroid(m, f);
    n[f.idx] = face_normal(m, f);
  }
  for (VertexId v : m.vertices()) {
    Vec3 p = m.position(v);
    for (int j = 1; j <= 100; ++j) {
      const double t = 0.3 - j * 0.3 / 110;
      for (CornerId x : m.vertex_corners(v)) {
        const FaceId f = m.face(x);
        p -= n[f.idx] * (t * dot(p - c[f.idx], n[f.idx]));
      }
    }
    m.set_position(v, p);
  }
}

void spheralize(Mesh& m, const SpheralizeParams& p) {
  spheralize_params().check("spheralize", p);
  if (m.num_vertices() == 0) return;
  Vec3 c;
  for (VertexId v : m.vertices()) c += m.position(v);
  c /= double(m.num_vertices());
  for (VertexId v : m.vertices()) m.set_position(v, c + unit(m.position(v) - c) * p.radius);
}

void smooth(Mesh& m) {
  std::vector<Vec3> c(m.face_capacity()), n(m.face_capacity());
  for (FaceId f : m.faces()) {
    c[f.idx] = centroid(m, f);
    n[f.idx] = face_normal(m, f);
  }
  std::vector<std::pair<VertexId, Vec3>> moved;
  for (VertexId v : m.vertices()) {
    if (m.is_point_sphere(v)) continue;
    Vec3 a, normal_sum;  // both reset for every vertex
    double k = 0;
    for (CornerId x : m.vertex_corners(v)) {
      a += c[m.face(x).idx];
      normal_sum += n[m.face(x).idx];
      k += 1;
    }
    a /= k;
    const Vec3 mm = unit(normal_sum);
    const Vec3 p = m.position(v), d = a - p;
    moved.push_back({v, p + d - mm * dot(d, mm)});
  }
  for (auto& [v, p] : moved) m.set_position(v, p);
}

void transform(Mesh& m, const std::vector<VertexId>& vertices, const std::vector<FaceId>& faces,
               const TransformParams& p) {
  const std::string op = "transform";
  transform_params().check(op, p);
  for (VertexId v : vertices) local::require_alive(m, v, op);
  for (FaceId f : faces) local::require_alive(m, f, op);
  std::vector<VertexId> sel;
  std::unordered_set<VertexId> seen;
  for (VertexId v : vertices)
    if (seen.insert(v).second) sel.push_back(v);
  for (FaceId f : faces)
    for (CornerId c : m.face_corners(f))
      if (seen.insert(m.vertex(c)).second) sel.push_back(m.vertex(c));
  if (vertices.empty() && faces.empty())
    for (VertexId v : m.vertices()) sel.push_back(v);
  if (sel.empty()) return;
  const Vec3 c = centroid(m, sel);
  const double k = M_PI / 180.0;
  for (VertexId v : sel) {
    Vec3 d = m.position(v) - c;
    d = {d.x * p.scale.x, d.y * p.scale.y, d.z * p.scale.z};
    d = rotate(d, {1, 0, 0}, p.rotate_degrees.x * k);
    d = rotate(d, {0, 1, 0}, p.rotate_degrees.y * k);
    d = rotate(d, {0, 0, 1}, p.rotate_degrees.z * k);
    m.set_position(v, c + d + p.translate);
  }
}

// ---- parameters ------------------------------------------------------------------------------

const ParamSet<SubdivideEdgeParams>& subdivide_edge_params() {
  static const auto set = ParamSet<SubdivideEdgeParams>().add(
      &SubdivideEdgeParams::pieces, integer("n", 2, 100, "number of pieces").with_label("Pieces"));
  return set;
}

const ParamSet<SplitValence2Params>& split_valence2_params() {
  static const auto set = ParamSet<SplitValence2Params>().add(
      &SplitValence2Params::offset,
      number("offset", -100, 100, "> 0: distance each copy moves; <= 0: a tenth of each edge")
          .with_soft_range(-1, 1, 0.01));
  return set;
}

const ParamSet<SubdivideFaceParams>& subdivide_face_params() {
  static const auto set = ParamSet<SubdivideFaceParams>().add(
      &SubdivideFaceParams::use_quads, flag("use-quads", "quads to the edge midpoints (false: triangles)"));
  return set;
}

const ParamSet<SpheralizeParams>& spheralize_params() {
  static const auto set = ParamSet<SpheralizeParams>().add(
      &SpheralizeParams::radius, number("radius", 0.001, 1000, "sphere radius").with_soft_range(0.1, 10, 0.01));
  return set;
}

const ParamSet<TransformParams>& transform_params() {
  static const auto set =
      ParamSet<TransformParams>()
          .add(&TransformParams::translate,
               vec3("translate", -1e6, 1e6, "translation x;y;z").with_soft_range(-10, 10, 0.01))
          .add(&TransformParams::rotate_degrees,
               vec3("rotate", -360, 360, "rotation in degrees about x, then y, then z")
                   .with_label("Rotate (degrees)")
                   .with_soft_range(-180, 180, 1))
          .add(&TransformParams::scale, vec3("scale", 0.001, 1000, "scale about the centroid: s or x;y;z")
                                            .with_scalar()
                                            .with_soft_range(0.01, 5, 0.01));
  return set;
}

// ---- registry -----------------------------------------------------------------------------------

namespace {

OperatorResult made_vertices(std::vector<VertexId> vertices) {
  OperatorResult res;
  res.vertices = std::move(vertices);
  return res;
}

OperatorResult subdivided(const SubdivideFaceResult& r) {
  OperatorResult res;
  res.faces = r.faces;
  res.vertices = r.centers;
  return res;
}

// operators.md 1.15: a face of n corners becomes n faces, as quads or as triangles.
double faces_after_subdivision(const Mesh& m, const ParamValues& v) {
  double faces = double(m.num_faces());
  for (FaceId f : v.get_faces("faces")) faces += m.degree(f) - 1.0;
  return faces;
}

// operators.md 1.5: the edge's triangles become 2-gons and are removed; a self-loop is
// deleted, merging its two faces or splitting its one.
double faces_after_collapse(const Mesh& m, const ParamValues& v) {
  const EdgeId e = v.get_edge("edge");
  const FaceId a = m.face(m.side(e, 0)), b = m.face(m.side(e, 1));
  double faces = double(m.num_faces());
  if (m.is_self_loop(e)) return faces + (a == b ? 1 : -1);
  if (m.degree(a) == 3) faces -= 1;
  if (b != a && m.degree(b) == 3) faces -= 1;
  return faces;
}

double faces_after_cleanup(const Mesh& m, const ParamValues&) {
  double faces = double(m.num_faces());
  for (FaceId f : m.faces())
    if (m.degree(f) == 2) faces -= 1;
  return faces;
}

}  // namespace

void register_basic_operators(Registry& reg) {
  auto add = [&](OperatorName name, std::string desc, std::vector<ParamSpec> params, OperatorRun run,
                 ResultEstimate estimate = same_face_count) {
    OperatorSpec s = operator_spec("Basics", std::move(name), std::move(desc), std::move(params), std::move(run));
    s.estimate_faces = std::move(estimate);
    reg.add(std::move(s));
  };
  add(
      {"collapse-edge", "Collapse Edge"}, "Collapse an edge to its midpoint (triangles next to it vanish)",
      {edge("edge", "the edge to collapse")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        auto r = collapse_edge(m, v.get_edge("edge"));
        OperatorResult res;
        if (r.vertex.valid()) res.vertices = {r.vertex};
        return res;
      },
      faces_after_collapse);
  add({"subdivide-edge", "Subdivide Edge"}, "Split edges into n equal pieces (edges=all: every edge)",
      joined({edges("edges", "the edges to subdivide (or all)")}, subdivide_edge_params().specs()),
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        std::vector<VertexId> made;
        for (auto& l : subdivide_edges(m, v.get_edges("edges"), subdivide_edge_params().read(v)))
          made.insert(made.end(), l.begin(), l.end());
        return made_vertices(std::move(made));
      });
  // operators.md 1.7: corners of two faces merge them, corners of one face split it.
  add(
      {"splice-corners", "Splice Corners"},
      "Identify the vertices of two corners (different faces: a handle; same face: a pinch)",
      {corner("c1", "f1", "first corner: corner c1 of face f1"),
       corner("c2", "f2", "second corner: corner c2 of face f2")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return made_vertices({splice_corners(m, v.get_corner("c1").corner, v.get_corner("c2").corner).vertex});
      },
      [](const Mesh& m, const ParamValues& v) {
        return double(m.num_faces()) + (v.get_corner("c1").face == v.get_corner("c2").face ? 1 : -1);
      });
  add({"connect-edges", "Connect Edges"},
      "Connect two edge sides with a quad (sides picked as corners: corner c starts its side)",
      {corner("c1", "f1", "first side: the side started by corner c1 of face f1"),
       corner("c2", "f2", "second side: the side started by corner c2 of face f2")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        auto r = connect_edges(m, v.get_corner("c1").corner, v.get_corner("c2").corner);
        OperatorResult res;
        res.edges = {r.first, r.second};
        return res;
      });
  add(
      {"cleanup-2gons", "Cleanup 2-gons"}, "Remove every 2-gon (delete one of its edges)", {},
      [](Mesh& m, const ParamValues&, const OperatorContext&) {
        OperatorResult res;
        res.message = std::to_string(cleanup_2gons(m)) + " 2-gon(s) removed";
        return res;
      },
      faces_after_cleanup);
  add({"remove-valence2-vertices", "Remove Valence-2 Vertices"}, "Remove every valence-2 vertex, joining its two edges",
      {}, [](Mesh& m, const ParamValues&, const OperatorContext&) {
        OperatorResult res;
        res.message = std::to_string(remove_valence2_vertices(m)) + " vertex(es) removed";
        return res;
      });
  add({"split-valence2-vertices", "Split Valence-2 Vertices"}, "Split every valence-2 vertex in two along its edges",
      split_valence2_params().specs(), [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return made_vertices(split_valence2_vertices(m, split_valence2_params().read(v)));
      });
  add(
      {"subdivide-face", "Subdivide Face"},
      "Subdivide faces around their centroids (quads to edge midpoints, or triangles)",
      joined({faces("faces", "the faces (or all)")}, subdivide_face_params().specs()),
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return subdivided(subdivide_faces(m, v.get_faces("faces"), subdivide_face_params().read(v)));
      },
      faces_after_subdivision);
  add(
      {"triangulate-face", "Triangulate Face"}, "Fan faces into triangles around their centroids",
      {faces("faces", "the faces (or all)")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return subdivided(subdivide_faces(m, v.get_faces("faces"), {.use_quads = false}));
      },
      faces_after_subdivision);
  add({"reorder-face", "Reorder Face"}, "Make a corner the first corner of its face",
      {corner("c1", "f1", "the corner c1 of face f1 that becomes first")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        auto pick = v.get_corner("c1");
        reorder_face(m, pick.corner);
        OperatorResult res;
        res.faces = {pick.face};
        return res;
      });
  add({"reverse-orientation", "Reverse Orientation"},
      "Reverse every face's orientation (normals flip; geometry unchanged)", {}, whole_mesh(reverse_orientation));
  add({"planarize", "Planarize All Faces"}, "Move vertices toward the planes of their faces", {},
      whole_mesh(planarize));
  add({"spheralize", "Make Object Spherical"}, "Project every vertex on a sphere around the vertex centroid",
      spheralize_params().specs(), [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        spheralize(m, spheralize_params().read(v));
        return OperatorResult{};
      });
  add({"smooth", "Make Object Smooth"}, "One tangential relaxation pass toward the adjacent face centroids", {},
      whole_mesh(smooth));
  add({"transform", "Transform"},
      "Translate, rotate (degrees, x then y then z) and scale a selection about its centroid",
      joined({vertices("vertices", "vertices to move (default: the whole mesh)").optional(),
              faces("faces", "faces whose vertices move (default: the whole mesh)").optional()},
             transform_params().specs()),
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        transform(m, v.get_vertices("vertices"), v.get_faces("faces"), transform_params().read(v));
        return OperatorResult{};
      });
}

}  // namespace topmod
