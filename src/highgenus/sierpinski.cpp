#include "highgenus/sierpinski.h"

#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "highgenus/detail.h"
#include "ops/elementary.h"

namespace topmod {

namespace {

size_t sierpinski_level(Mesh& m) {
  const size_t old_capacity = m.vertex_capacity();
  std::vector<uint8_t> old(m.vertex_capacity(), 0);
  for (VertexId v : m.vertices()) old[v.idx] = 1;
  // 1. Edge points.
  std::vector<EdgeId> edges;
  for (EdgeId e : m.edges())
    if (!m.is_self_loop(e)) edges.push_back(e);
  std::vector<VertexId> points;
  for (EdgeId e : edges) {
    const Vec3 mid = (m.position(m.edge_vertex(e, 0)) + m.position(m.edge_vertex(e, 1))) * 0.5;
    points.push_back(split_edge(m, e, mid).vertex);
  }
  auto is_point = [&](VertexId v) { return v.idx >= old.size() || !old[v.idx]; };
  // 2. Cut every corner of every old vertex, stepping over neighbours at the same vertex.
  for (uint32_t vi = 0; vi < old_capacity; ++vi) {
    if (!old[vi]) continue;
    const VertexId v(vi);
    std::vector<CornerId> cs;
    for (CornerId c : m.vertex_corners(v)) cs.push_back(c);
    for (CornerId c : cs) {
      CornerId p = m.prev(c), n = m.next(c);
      if (m.vertex(p) == v) p = m.prev(p);
      if (m.vertex(n) == v) n = m.next(n);
      if (p == n || m.next(n) == p || m.next(p) == n) continue;
      m.insert_edge(p, n);
    }
  }
  // 3. Glue the central faces at each edge point.
  std::vector<std::pair<CornerId, CornerId>> joins;
  for (VertexId x : points) {
    std::vector<CornerId> central;
    for (CornerId c : m.vertex_corners(x))
      if (is_point(m.vertex(m.prev(c))) && is_point(m.vertex(m.next(c))) && m.vertex(m.prev(c)) != x &&
          m.vertex(m.next(c)) != x)
        central.push_back(c);
    if (central.size() == 2) joins.push_back({central[0], central[1]});
  }
  for (auto [a, b] : joins) m.insert_edge(a, b);
  return points.size();
}

}  // namespace

const ParamSet<SierpinskiParams>& sierpinski_params() {
  static const auto set =
      ParamSet<SierpinskiParams>().add(&SierpinskiParams::levels, integer("levels", 1, 6, "levels to apply"));
  return set;
}

SierpinskiResult sierpinski(Mesh& m, const SierpinskiParams& p) {
  sierpinski_params().check("sierpinski", p);
  if (m.empty()) throw InvalidInput("sierpinski: the mesh is empty");
  for (FaceId f : m.faces())
    if (m.is_point_sphere(f))
      throw InvalidInput("sierpinski: the mesh has an isolated vertex (face " + std::to_string(rank_of(m, f)) + ")");
  SierpinskiResult r;
  for (int i = 0; i < p.levels; ++i) r.edge_points += sierpinski_level(m);
  return r;
}

}  // namespace topmod
