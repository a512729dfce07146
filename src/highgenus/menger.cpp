#include "highgenus/menger.h"

#include <numeric>
#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "highgenus/detail.h"
#include "ops/elementary.h"

namespace topmod {

namespace {

// Planar inset of corner c (4.25): toward both neighbours by t (absolute: along the unit
// directions; fractional: that fraction of the edge vectors); concave corners move the
// other way, winged corners perpendicular to their edge within the face.
Vec3 inset(const Mesh& m, CornerId c, double t, bool fractional, const Vec3& face_n) {
  const Vec3 p = m.position(m.vertex(c));
  const Vec3 a = m.position(m.vertex(m.prev(c))), b = m.position(m.vertex(m.next(c)));
  Vec3 d = fractional ? (a - p) + (b - p) : unit(a - p) + unit(b - p);
  const double scale = fractional ? std::max(distance(a, p), distance(b, p)) : 1.0;
  if (length(unit(a - p) + unit(b - p)) < 1e-5) {
    return p + unit(cross(corner_normal(m, c), b - p)) * (t * scale);
  }
  if (m.degree(m.face(c)) >= 3 && dot(cross(b - p, a - p), face_n) < 0) d = -d;
  return p + d * t;
}

double mean_edge_length(const Mesh& m, FaceId f) {
  double s = 0;
  int n = 0;
  for (CornerId c : m.face_corners(f)) {
    s += distance(m.position(m.vertex(c)), m.position(m.vertex(m.next(c))));
    ++n;
  }
  return n ? s / n : 0;
}

// Contracts the given edges all at once: their end vertices are identified (at the mean
// of their positions), the corners that start their sides leave their faces, faces left
// with no corner vanish. The mesh is rebuilt through the validating corner builder.
Mesh contract_edges(const Mesh& m, const std::vector<EdgeId>& edges) {
  std::vector<uint32_t> parent(m.vertex_capacity());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<uint8_t> dropped(m.corner_capacity(), 0);
  for (EdgeId e : edges) {
    parent[find(m.edge_vertex(e, 0).idx)] = find(m.edge_vertex(e, 1).idx);
    dropped[m.side(e, 0).idx] = dropped[m.side(e, 1).idx] = 1;
  }
  highgenus_detail::CornerMeshWriter w;
  std::vector<uint32_t> vnew(m.vertex_capacity(), Mesh::kNone);
  std::vector<Vec3> sum;
  std::vector<int> cnt;
  for (VertexId v : m.vertices()) {
    const uint32_t r = find(v.idx);
    if (vnew[r] == Mesh::kNone) {
      vnew[r] = w.add_vertex({});
      sum.push_back({});
      cnt.push_back(0);
    }
    sum[vnew[r]] += m.position(v);
    ++cnt[vnew[r]];
  }
  for (size_t i = 0; i < sum.size(); ++i) w.positions()[i] = sum[i] / double(cnt[i]);
  const uint32_t base = w.new_edges(uint32_t(m.edge_capacity()));
  for (FaceId f : m.faces()) {
    std::vector<std::pair<uint32_t, uint32_t>> cs;
    for (CornerId c : m.face_corners(f))
      if (!dropped[c.idx])
        cs.push_back({vnew[find(m.vertex(c).idx)], m.edge(c).valid() ? base + m.edge(c).idx : Mesh::kNone});
    if (!cs.empty()) w.add_face(cs, m.material(f));
  }
  w.set_material_names(m.material_names());
  return w.build();
}

}  // namespace

const ParamSet<MengerParams>& menger_params() {
  static const auto set =
      ParamSet<MengerParams>()
          .add(&MengerParams::thickness, number("thickness", 0.01, 1, "inset and depth"))
          .add(&MengerParams::collapse_threshold,
               number("collapse-threshold", 0, 10, "inner edges shorter than this times the thickness collapse"))
          .add(&MengerParams::fractional,
               flag("fractional", "thickness as a fraction of the edge lengths (needed to iterate)"));
  return set;
}

MengerResult menger_sponge(Mesh& m, const MengerParams& p) {
  const char* tool = "menger-sponge";
  menger_params().check(tool, p);
  if (m.empty()) throw InvalidInput("menger-sponge: the mesh is empty");
  for (FaceId f : m.faces())
    if (m.is_point_sphere(f))
      throw InvalidInput("menger-sponge: the mesh has an isolated vertex (face " + std::to_string(rank_of(m, f)) + ")");
  if (p.fractional && p.thickness >= 0.5)
    throw InvalidInput(InvalidInput::Problem::Value, tool, "thickness", number_text(p.thickness),
                       "a fractional thickness must be below 0.5");
  const double t = p.thickness;
  for (EdgeId e : m.edges()) {
    if (m.is_self_loop(e))
      throw InvalidInput("menger-sponge: edge " + std::to_string(rank_of(m, e)) + " is a self-loop");
    const double len = distance(m.position(m.edge_vertex(e, 0)), m.position(m.edge_vertex(e, 1)));
    if (!p.fractional && 2 * t >= len)
      throw InvalidInput(InvalidInput::Problem::Value, tool, "thickness", number_text(t),
                         "it is at least half of edge " + std::to_string(rank_of(m, e)) + " (length " +
                             highgenus_detail::num(len) + ")");
  }
  double mesh_edge = 0;
  for (EdgeId e : m.edges()) mesh_edge += distance(m.position(m.edge_vertex(e, 0)), m.position(m.edge_vertex(e, 1)));
  mesh_edge /= double(m.num_edges());

  std::vector<uint8_t> old_vertex(m.vertex_capacity(), 0);
  for (VertexId v : m.vertices()) old_vertex[v.idx] = 1;
  std::vector<FaceId> faces;
  for (FaceId f : m.faces()) faces.push_back(f);
  std::vector<EdgeId> edges;
  std::vector<std::pair<CornerId, CornerId>> edge_sides;
  for (EdgeId e : m.edges()) {
    edges.push_back(e);
    edge_sides.push_back({m.side(e, 0), m.side(e, 1)});
  }
  // 1. Inner shell faces (sheets facing inward, their back faces keyed by the old corner
  //    of the side they copy) and the outer inset of every face.
  std::vector<CornerId> inner_side(m.corner_capacity());
  std::vector<FaceId> outer_face, inner_face;
  for (FaceId f : faces) {
    const Vec3 n = face_normal(m, f);
    const double depth = p.fractional ? t * mean_edge_length(m, f) : t;
    std::vector<CornerId> cs;
    for (CornerId c : m.face_corners(f)) cs.push_back(c);
    const size_t k = cs.size();
    std::vector<Vec3> outer(k), inner_rev(k);
    for (size_t i = 0; i < k; ++i) outer[i] = inset(m, cs[i], t, p.fractional, n);
    for (size_t i = 0; i < k; ++i) inner_rev[i] = outer[(k - i) % k] - n * depth;
    SheetResult in = make_sheet(m, inner_rev);
    for (size_t i = 0; i < k; ++i) inner_side[cs[i].idx] = in.back_corners[(k - i) % k];
    SheetResult out = make_sheet(m, outer);
    bridge(m, cs[0], out.back_corners[0]);
    outer_face.push_back(out.front);
    inner_face.push_back(in.front);
  }
  // 2. Checkerboard outside: split each old edge near both ends, cut the old corners, and
  //    drop the edges from old vertices to the inset corners.
  std::vector<uint8_t> split_point;
  for (EdgeId e : edges) {
    const Vec3 a = m.position(m.edge_vertex(e, 0)), b = m.position(m.edge_vertex(e, 1));
    const Vec3 pa = p.fractional ? lerp(a, b, t) : a + unit(b - a) * t;
    const Vec3 pb = p.fractional ? lerp(b, a, t) : b + unit(a - b) * t;
    auto s1 = split_edge(m, e, pa);
    auto s2 = split_edge(m, s1.second, pb);
    for (VertexId v : {s1.vertex, s2.vertex}) {
      if (split_point.size() <= v.idx) split_point.resize(v.idx + 1, 0);
      split_point[v.idx] = 1;
    }
  }
  auto is_split = [&](VertexId v) { return v.idx < split_point.size() && split_point[v.idx]; };
  for (uint32_t vi = 0; vi < old_vertex.size(); ++vi)
    if (old_vertex[vi]) corner_cut(m, VertexId(vi));
  for (uint32_t vi = 0; vi < old_vertex.size(); ++vi) {
    if (!old_vertex[vi]) continue;
    std::vector<EdgeId> drop;
    for (CornerId c : m.vertex_corners(VertexId(vi)))
      if (!is_split(m.vertex(m.next(c)))) drop.push_back(m.edge(c));
    for (EdgeId e : drop)
      if (m.is_alive(e)) m.delete_edge(e, false);
  }
  // 3. Close the inner shell across every old edge.
  std::vector<EdgeId> closing;  // the edges step 4 may contract
  for (auto [c, mm] : edge_sides) {
    auto cs = connect_sides(m, inner_side[c.idx], inner_side[mm.idx]);
    closing.push_back(cs.first);
    closing.push_back(cs.second);
  }
  // 5. A tunnel from every outer inset face to its inner face (done before the contraction
  //    of step 4, which does not touch these faces, so the handles stay valid).
  MengerResult r;
  for (size_t i = 0; i < faces.size(); ++i) {
    bridge(m, m.first_corner(outer_face[i]), m.first_corner(inner_face[i]));
    ++r.tunnels;
  }
  // 4. Contract the edges step 3 made that came out too short (where the inner faces of
  //    neighbouring old faces meet, at or near one point).
  const double thr =
      (p.collapse_threshold <= 0.001 ? 0.01 : p.collapse_threshold * t) * (p.fractional ? mesh_edge : 1.0);
  std::vector<EdgeId> shorts;
  for (EdgeId e : closing) {
    if (!e.valid() || !m.is_alive(e)) continue;
    const VertexId a = m.edge_vertex(e, 0), b = m.edge_vertex(e, 1);
    if (distance(m.position(a), m.position(b)) < thr) shorts.push_back(e);
  }
  if (!shorts.empty()) {
    m = contract_edges(m, shorts);
    r.collapsed_edges = shorts.size();
  }
  return r;
}

}  // namespace topmod
