#include "highgenus/rind.h"

#include <algorithm>
#include <set>
#include <string>

#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "dlfl/stats.h"
#include "highgenus/detail.h"
#include "ops/elementary.h"

namespace topmod {

using highgenus_detail::CornerMeshWriter;

ShellResult make_shell(const Mesh& m) {
  ShellResult r;
  CornerMeshWriter w;
  r.vertex_of.assign(m.vertex_capacity(), VertexId());
  r.face_of.assign(m.face_capacity(), FaceId());
  std::vector<VertexId> live_vertices;
  for (VertexId v : m.vertices()) {
    r.vertex_of[v.idx] = VertexId(w.add_vertex(m.position(v)));
    live_vertices.push_back(v);
  }
  r.original_vertices = live_vertices.size();
  for (VertexId v : live_vertices) r.copy_vertex.push_back(VertexId(w.add_vertex(m.position(v))));
  const uint32_t cap = uint32_t(m.edge_capacity());
  const uint32_t base = w.new_edges(2 * cap);
  auto edge_no = [&](CornerId c, bool copy) {
    const EdgeId e = m.edge(c);
    return e.valid() ? base + (copy ? cap : 0) + e.idx : Mesh::kNone;
  };
  std::vector<FaceId> live_faces;
  for (FaceId f : m.faces()) {
    std::vector<std::pair<uint32_t, uint32_t>> cs;
    for (CornerId c : m.face_corners(f)) cs.push_back({r.vertex_of[m.vertex(c).idx].idx, edge_no(c, false)});
    r.face_of[f.idx] = FaceId(w.add_face(cs, m.material(f)));
    live_faces.push_back(f);
  }
  r.original_faces = live_faces.size();
  // The copy of corner c stands at the copy of vt(c) and runs to the copy of vt(prev c):
  // the reverse of prev(c)'s side, so it shares that edge's copy number.
  const uint32_t nv = uint32_t(r.original_vertices);
  for (FaceId f : live_faces) {
    std::vector<std::pair<uint32_t, uint32_t>> cs;
    const CornerId c0 = m.first_corner(f);
    CornerId c = c0;
    do {
      const uint32_t v = r.vertex_of[m.vertex(c).idx].idx + nv;
      cs.push_back({v, m.is_point_sphere(f) ? Mesh::kNone : edge_no(m.prev(c), true)});
      c = m.prev(c);
    } while (c != c0);
    r.copy_face.push_back(FaceId(w.add_face(cs, m.material(f))));
  }
  w.set_material_names(m.material_names());
  r.mesh = w.build();
  return r;
}

TunnelResult punch_tunnel(Mesh& m, FaceId orig, FaceId copy, bool cleanup) {
  TunnelResult r;
  const CornerId a0 = m.first_corner(orig), b0 = m.first_corner(copy);
  const std::vector<VertexId> av = face_vertices(m, orig);
  std::vector<VertexId> bv;
  for (CornerId c = b0;;) {
    bv.push_back(m.vertex(c));
    c = m.prev(c);
    if (c == b0) break;
  }
  r.faces = bridge(m, a0, b0).faces;
  if (!cleanup) return r;
  const size_t n = av.size();
  for (size_t k = 0; k < n; ++k) {
    const FaceId q = r.faces[k];
    if (!m.is_alive(q)) continue;
    CornerId side_a, side_b;  // a_k -> a_(k+1) and b_(k+1) -> b_k in the quad
    for (CornerId c : m.face_corners(q)) {
      if (m.vertex(c) == av[k] && m.vertex(m.next(c)) == av[(k + 1) % n]) side_a = c;
      if (m.vertex(c) == bv[(k + 1) % n] && m.vertex(m.next(c)) == bv[k]) side_b = c;
    }
    if (!side_a.valid() || !side_b.valid()) continue;
    const FaceId x = m.face(m.mate(side_a)), y = m.face(m.mate(side_b));
    if (x != y || x == q) continue;
    // The wall between two tunnels: delete its edges (the two it shares with this quad first).
    std::vector<EdgeId> edges{m.edge(side_a), m.edge(side_b)};
    for (CornerId c : m.face_corners(x))
      if (std::find(edges.begin(), edges.end(), m.edge(c)) == edges.end()) edges.push_back(m.edge(c));
    for (EdgeId e : edges)
      if (m.is_alive(e)) m.delete_edge(e, true);
    ++r.walls_removed;
  }
  return r;
}

double normal_offset(const Mesh& m, VertexId v, double t) {
  const Vec3 nbar = vertex_normal(m, v);
  double s = 0;
  int k = 0;
  for (CornerId c : m.vertex_corners(v)) {
    const double d = dot(nbar, corner_normal(m, c));
    if (d > 1e-6) {
      s += t / d;
      ++k;
    }
  }
  return k ? s / k : t;
}

namespace {

void check_punch_list(const char* tool, const Mesh& m, const std::vector<FaceId>& punch) {
  std::set<uint32_t> seen;
  for (FaceId f : punch) {
    highgenus_detail::check_face(tool, m, f);
    if (!seen.insert(f.idx).second)
      throw InvalidInput(std::string(tool) + ": face " + std::to_string(rank_of(m, f)) + " is listed twice");
  }
  for (FaceId f : m.faces())
    if (m.is_point_sphere(f))
      throw InvalidInput(std::string(tool) + ": the mesh has an isolated vertex; a rind needs a closed surface");
}

// The faces that punching and cleanup made and left: every live face but those of the shell
// that were not punched (punching touches only the punched faces and their tunnels). Cleanup
// deletes walls, and with them tunnel quads named earlier, whose slots the faces a later
// deletion splits off may take again; so the list keeps the order faces were named in, drops
// the dead and repeated ones and adds the split-off faces last.
std::vector<FaceId> surviving_tunnel_faces(const Mesh& m, const std::vector<uint8_t>& kept_shell_face,
                                           const std::vector<FaceId>& named) {
  auto is_tunnel = [&](FaceId f) { return f.idx >= kept_shell_face.size() || !kept_shell_face[f.idx]; };
  std::vector<uint8_t> listed(m.face_capacity(), 0);
  std::vector<FaceId> out;
  for (FaceId f : named)
    if (m.is_alive(f) && is_tunnel(f) && !listed[f.idx]) listed[f.idx] = 1, out.push_back(f);
  for (FaceId f : m.faces())
    if (is_tunnel(f) && !listed[f.idx]) listed[f.idx] = 1, out.push_back(f);
  return out;
}

template <class Move>
RindResult make_rind(const char* tool, Mesh& m, const std::vector<FaceId>& punch, bool cleanup, Move move) {
  ShellResult sh = make_shell(m);
  move(m, sh);
  RindResult r;
  r.applied = true;
  std::vector<uint8_t> kept_shell_face(sh.mesh.face_capacity(), 1);
  for (FaceId f : punch) {
    const FaceId nf = sh.face_of[f.idx];
    kept_shell_face[nf.idx] = kept_shell_face[sh.copy_face[nf.idx].idx] = 0;
  }
  for (FaceId f : punch) {
    const FaceId nf = sh.face_of[f.idx];
    auto t = punch_tunnel(sh.mesh, nf, sh.copy_face[nf.idx], cleanup);
    r.tunnel_faces.insert(r.tunnel_faces.end(), t.faces.begin(), t.faces.end());
    r.walls_removed += t.walls_removed;
  }
  if (cleanup) {
    // With every face of a component punched, cleanup removes every wall between its tunnels
    // and nothing of that component is left (the whole mesh, for a single surface).
    std::vector<uint32_t> component;
    const size_t n = label_components(m, component);
    std::vector<uint8_t> left(n, 0);
    for (VertexId v : m.vertices())
      if (sh.mesh.is_alive(sh.vertex_of[v.idx]) || sh.mesh.is_alive(sh.copy_vertex[sh.vertex_of[v.idx].idx]))
        left[component[v.idx]] = 1;
    if (std::find(left.begin(), left.end(), 0) != left.end())
      throw InvalidInput(std::string(tool) +
                         ": punching every face of a component with cleanup removes all its walls and leaves "
                         "nothing of it; leave a face of it unpunched or set cleanup=false");
    r.tunnel_faces = surviving_tunnel_faces(sh.mesh, kept_shell_face, r.tunnel_faces);
  }
  m = std::move(sh.mesh);
  return r;
}

ParamSpec cleanup() { return flag("cleanup", "remove the walls between tunnels through adjacent faces"); }

}  // namespace

const ParamSet<RindScalingParams>& rind_scaling_params() {
  static const auto set =
      ParamSet<RindScalingParams>()
          .add(&RindScalingParams::scale,
               number("scale", -1, 1, "scale of the copy (< 0: the original grows by -1/s); 0 does nothing"))
          .add(&RindScalingParams::cleanup, cleanup());
  return set;
}

const ParamSet<RindThicknessParams>& rind_thickness_params() {
  static const auto set = ParamSet<RindThicknessParams>()
                              .add(&RindThicknessParams::thickness,
                                   number("thickness", -1, 1, "thickness (> 0 inside, < 0 outside); 0 does nothing"))
                              .add(&RindThicknessParams::cleanup, cleanup());
  return set;
}

RindResult rind_scaling(Mesh& m, const std::vector<FaceId>& punch, const RindScalingParams& p) {
  const char* tool = "rind-scaling";
  rind_scaling_params().check(tool, p);
  check_punch_list(tool, m, punch);
  if (p.scale == 0) return {};
  return make_rind(tool, m, punch, p.cleanup, [&](const Mesh& old, ShellResult& sh) {
    Vec3 c;
    for (VertexId v : old.vertices()) c += old.position(v);
    c /= double(sh.original_vertices);
    for (size_t i = 0; i < sh.original_vertices; ++i) {
      if (p.scale > 0) {
        const VertexId w = sh.copy_vertex[i];
        sh.mesh.set_position(w, c + (sh.mesh.position(w) - c) * p.scale);
      } else {
        const VertexId v{uint32_t(i)};
        sh.mesh.set_position(v, c + (sh.mesh.position(v) - c) * (-1.0 / p.scale));
      }
    }
  });
}

RindResult rind_thickness(Mesh& m, const std::vector<FaceId>& punch, const RindThicknessParams& p) {
  const char* tool = "rind-thickness";
  rind_thickness_params().check(tool, p);
  check_punch_list(tool, m, punch);
  if (p.thickness == 0) return {};
  return make_rind(tool, m, punch, p.cleanup, [&](const Mesh& old, ShellResult& sh) {
    for (VertexId v : old.vertices()) {
      const VertexId nv = sh.vertex_of[v.idx];
      const Vec3 nbar = vertex_normal(old, v);
      const double tp = normal_offset(old, v, p.thickness);
      if (p.thickness > 0) {
        const VertexId w = sh.copy_vertex[nv.idx];
        sh.mesh.set_position(w, old.position(v) - nbar * tp);  // the copy's normal is -nbar
      } else {
        sh.mesh.set_position(nv, old.position(v) - nbar * tp);
      }
    }
  });
}

}  // namespace topmod
