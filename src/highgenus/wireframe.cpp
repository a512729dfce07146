#include "highgenus/wireframe.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "dlfl/builder.h"
#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "highgenus/detail.h"

namespace topmod {

using highgenus_detail::CornerMeshWriter;

namespace {

void check_closed_polygons(const char* tool, const Mesh& m) {
  if (m.empty()) throw InvalidInput(std::string(tool) + ": the mesh is empty");
  for (FaceId f : m.faces()) {
    if (m.is_point_sphere(f))
      throw InvalidInput(std::string(tool) + ": the mesh has an isolated vertex (face " +
                         std::to_string(rank_of(m, f)) + ")");
    if (m.degree(f) < 3)
      throw InvalidInput(std::string(tool) + ": face " + std::to_string(rank_of(m, f)) + " has " +
                         std::to_string(m.degree(f)) + " corners; this tool needs faces of at least 3");
  }
}

// The point of corner c at distance w/2 from both of its edges, inside the face (4.16).
Vec3 inset_point(const Mesh& m, CornerId c, double w) {
  const Vec3 p = m.position(m.vertex(c));
  const Vec3 prev = m.position(m.vertex(m.prev(c)));
  Vec3 next = m.position(m.vertex(m.next(c)));
  if (distance(prev, next) < 0.001) next = m.position(m.vertex(m.next(m.next(c))));
  const Vec3 u1 = unit(prev - p), u2 = unit(next - p);
  const double cs = dot(u1, u2);
  if (cs <= -1 + 1e-12) return p + unit(centroid(m, m.face(c)) - p) * (w / 2);
  const double x = (w / 2) / std::sqrt(std::max(1e-300, 1 - cs * cs));
  return p + (u1 + u2) * x;
}

}  // namespace

// Face-copy construction built in one pass (every new face and its edge pairing is known
// by construction): one point per old corner; a face face per old face, a quad per old
// edge, a vertex face per old vertex.
FaceCopyResult modified_corner_cutting_tagged(const Mesh& m, double width) {
  CornerMeshWriter w;
  std::vector<uint32_t> q(m.corner_capacity(), Mesh::kNone);
  for (CornerId c : m.corners()) q[c.idx] = w.add_vertex(inset_point(m, c, width));
  const uint32_t cap = uint32_t(m.corner_capacity());
  const uint32_t base = w.new_edges(2 * cap);
  auto fe = [&](CornerId c) { return base + c.idx; };          // face face side q(c) -> q(next c)
  auto conn = [&](CornerId c) { return base + cap + c.idx; };  // vertex face side q(c) -> q(next around c)
  FaceCopyResult r;
  for (FaceId f : m.faces()) {
    std::vector<std::pair<uint32_t, uint32_t>> cs;
    for (CornerId c : m.face_corners(f)) cs.push_back({q[c.idx], fe(c)});
    r.face_faces.push_back(FaceId(w.add_face(cs, m.material(f))));
  }
  for (EdgeId e : m.edges()) {
    const CornerId c = m.side(e, 0), mm = m.side(e, 1);
    w.add_face({{q[m.next(c).idx], fe(c)},
                {q[c.idx], conn(m.next(mm))},
                {q[m.next(mm).idx], fe(mm)},
                {q[mm.idx], conn(m.next(c))}},
               m.material(m.face(c)));
  }
  for (VertexId v : m.vertices()) {
    std::vector<std::pair<uint32_t, uint32_t>> cs;
    for (CornerId c : m.vertex_corners(v)) cs.push_back({q[c.idx], conn(c)});
    w.add_face(cs, m.material(m.face(m.corner(v))));
  }
  w.set_material_names(m.material_names());
  r.mesh = w.build();
  return r;
}

namespace {

// The wireframe of 5.7 is the face-copy mesh, a shell inside it and a tunnel through every
// face face. All of its connectivity is known from the input, so the result is written
// directly as faces of corners with their mates (no face copy, shell or bridge is built):
// per old corner c a point q(c) (the face-copy point) and its copy q'(c); per old edge
// (sides c0, c1) the outer quad (q(nx c0) q(c0) q(nx c1) q(c1)) and its reversed inner copy;
// per old vertex the outer node face (q(x) for x around v) and its reversed copy; per old
// corner the tunnel quad (q(c) q(nx c) q'(nx c) q'(c)).
//
//     q(nx c0) ---- q(c0)          outer beam quad, seen from outside; the tunnel quads
//        |            |            hang from its two long sides into the shell, the node
//     q(c1) ---- q(nx c1)          faces close its short ends
//
// Vertices: q(c) is the rank of c among the live corners, q'(c) that plus the corner count
// (the numbering of the face-copy mesh and of its shell).
WireframeResult wireframe_impl(Mesh& m, double width, double depth) {
  WireframeResult res{m.num_edges(), m.num_vertices()};
  const size_t cap = m.corner_capacity();
  std::vector<uint32_t> rank(cap, Mesh::kNone);
  uint32_t n = 0;
  for (CornerId c : m.corners()) rank[c.idx] = n++;
  const uint32_t E = uint32_t(m.num_edges());
  CornerMeshInput in;
  in.positions.resize(2 * size_t(n));
  for (CornerId c : m.corners()) in.positions[rank[c.idx]] = inset_point(m, c, width);
  // Each copy goes to depth t along the line where the two beam sides through it meet.
  for (CornerId c : m.corners()) {
    const Vec3 v0 = in.positions[rank[c.idx]];
    const Vec3 v1 = in.positions[rank[m.next(c).idx]], v2 = in.positions[rank[m.prev(c).idx]];
    const Vec3 v3 = in.positions[rank[m.next(m.mate(c)).idx]];
    const Vec3 v4 = in.positions[rank[m.mate(m.prev(c)).idx]];
    const Vec3 n1 = unit(cross(v1 - v0, v3 - v0)), k2 = unit(cross(n1, v1 - v0));
    const Vec3 n3 = unit(cross(v2 - v0, v4 - v0)), k4 = unit(cross(v2 - v0, n3));
    Vec3 d = unit(cross(k2, k4));
    if (length(d) == 0) d = face_normal(m, m.face(c));  // degenerate corner: straight down
    in.positions[n + rank[c.idx]] = v0 - d * depth;
  }
  // Corner slots, face after face: outer beam quads, outer node faces, inner beam quads,
  // inner node faces, tunnel quads.
  const uint32_t eq = 0, vf = 4 * E, eq2 = vf + n, vf2 = eq2 + 4 * E, tq = vf2 + n, total = tq + 4 * n;
  in.corner_vertex.resize(total);
  in.corner_mate.resize(total);
  in.face_offsets.clear();
  in.face_offsets.reserve(2 * E + 2 * m.num_vertices() + n + 1);
  std::vector<uint32_t> face_mat;
  const bool materials = m.has_materials();
  auto mate = [&](uint32_t a, uint32_t b) {
    in.corner_mate[a] = b;
    in.corner_mate[b] = a;
  };
  auto q = [&](CornerId c) { return rank[c.idx]; };
  auto q2 = [&](CornerId c) { return n + rank[c.idx]; };
  auto t = [&](CornerId c, uint32_t k) { return tq + 4 * rank[c.idx] + k; };
  // Node-face slots of each old corner (outer and inner).
  std::vector<uint32_t> node(cap), node2(cap);
  {
    uint32_t s = vf, s2 = vf2;
    for (VertexId v : m.vertices()) {
      const uint32_t d = m.valence(v);
      uint32_t i = 0;
      for (CornerId x : m.vertex_corners(v)) {
        node[x.idx] = s + i;
        node2[x.idx] = s2 + (d - i) % d;  // the reversed face starts at the same corner
        ++i;
      }
      s += d;
      s2 += d;
    }
  }
  // Outer beam quads; the mates of their sides toward the nodes and the tunnels.
  uint32_t j = 0;
  for (EdgeId e : m.edges()) {
    const CornerId c0 = m.side(e, 0), c1 = m.side(e, 1);
    const uint32_t b = eq + 4 * j;
    in.face_offsets.push_back(b);
    in.corner_vertex[b] = q(m.next(c0));
    in.corner_vertex[b + 1] = q(c0);
    in.corner_vertex[b + 2] = q(m.next(c1));
    in.corner_vertex[b + 3] = q(c1);
    mate(b, t(c0, 0));
    mate(b + 1, node[m.next(c1).idx]);
    mate(b + 2, t(c1, 0));
    mate(b + 3, node[m.next(c0).idx]);
    if (materials) face_mat.push_back(m.material(m.face(c0)));
    ++j;
  }
  for (VertexId v : m.vertices()) {
    const CornerId x0 = m.corner(v);
    in.face_offsets.push_back(node[x0.idx]);
    for (CornerId x : m.vertex_corners(v)) in.corner_vertex[node[x.idx]] = q(x);
    if (materials) face_mat.push_back(m.material(m.face(x0)));
  }
  // Inner beam quads: the outer ones reversed, on the copies.
  j = 0;
  for (EdgeId e : m.edges()) {
    const CornerId c0 = m.side(e, 0), c1 = m.side(e, 1);
    const uint32_t b = eq2 + 4 * j;
    in.face_offsets.push_back(b);
    in.corner_vertex[b] = q2(c1);
    in.corner_vertex[b + 1] = q2(m.next(c1));
    in.corner_vertex[b + 2] = q2(c0);
    in.corner_vertex[b + 3] = q2(m.next(c0));
    mate(b, t(c1, 2));
    mate(b + 1, node2[c0.idx]);
    mate(b + 2, t(c0, 2));
    mate(b + 3, node2[c1.idx]);
    if (materials) face_mat.push_back(m.material(m.face(c0)));
    ++j;
  }
  // Inner node faces: corner at q'(x) runs to q'(y) with next_around_vertex(y) = x.
  for (VertexId v : m.vertices()) {
    const CornerId x0 = m.corner(v);
    in.face_offsets.push_back(node2[x0.idx]);
    for (CornerId x : m.vertex_corners(v)) in.corner_vertex[node2[x.idx]] = q2(x);
    if (materials) face_mat.push_back(m.material(m.face(x0)));
  }
  // Tunnel quads through every old face, one per old corner.
  for (CornerId c : m.corners()) {
    const CornerId nc = m.next(c);
    const uint32_t b = t(c, 0);
    in.face_offsets.push_back(b);
    in.corner_vertex[b] = q(c);
    in.corner_vertex[b + 1] = q(nc);
    in.corner_vertex[b + 2] = q2(nc);
    in.corner_vertex[b + 3] = q2(c);
    mate(b + 1, t(nc, 3));
    if (materials) face_mat.push_back(m.material(m.face(c)));
  }
  in.face_offsets.push_back(total);
  if (materials) in.face_materials = std::move(face_mat);
  in.material_names = m.material_names();
  m = build_corner_mesh(std::move(in), /*check=*/false);
  return res;
}

}  // namespace

namespace {

ParamSpec split_valence2() {
  return flag("split-valence2", "split valence-2 vertices of the face-copy mesh")
      .with_label("Split valence-2 vertices");
}

}  // namespace

const ParamSet<WireframeParams>& wireframe_params() {
  static const auto set = ParamSet<WireframeParams>()
                              .add(&WireframeParams::thickness, number("thickness", 0, 1, "beam width and depth"))
                              .add(&WireframeParams::split_valence2, split_valence2());
  return set;
}

const ParamSet<Wireframe2Params>& wireframe2_params() {
  static const auto set = ParamSet<Wireframe2Params>()
                              .add(&Wireframe2Params::thickness, number("thickness", 0, 1, "beam depth"))
                              .add(&Wireframe2Params::width, number("width", 0, 1, "beam width"))
                              .add(&Wireframe2Params::split_valence2, split_valence2());
  return set;
}

const ParamSet<ColumnsParams>& columns_params() {
  static const auto set = ParamSet<ColumnsParams>()
                              .add(&ColumnsParams::thickness, number("thickness", 0, 1, "strut radius"))
                              .add(&ColumnsParams::segments, integer("segments", 3, 100, "sides of a strut"));
  return set;
}

WireframeResult wireframe(Mesh& m, const WireframeParams& p) {
  wireframe_params().check("wireframe", p);
  check_closed_polygons("wireframe", m);
  // The face-copy mesh built here has no valence-2 vertex (every point has valence 4), so
  // the split step of 5.7 has nothing to do; the flag is kept for the interface.
  return wireframe_impl(m, p.thickness, p.thickness);
}

WireframeResult wireframe2(Mesh& m, const Wireframe2Params& p) {
  wireframe2_params().check("wireframe2", p);
  check_closed_polygons("wireframe2", m);
  return wireframe_impl(m, p.width, p.thickness);
}

// ---- columns ----------------------------------------------------------------------

namespace {

// Quads (and, where the two sides differ in length, triangles) between two chains of
// points, a_0 = the first of A next to b_0: faces (a_i, a_i+1, b_j+1, b_j).
void strip(PolygonMeshInput& out, const std::vector<uint32_t>& A, const std::vector<uint32_t>& B) {
  size_t i = 0, j = 0;
  const size_t na = A.size() - 1, nb = B.size() - 1;
  while (i < na || j < nb) {
    // Advance the chain that is behind (by fraction of its length); both when level.
    const double fa = na ? double(i + 1) / na : 2, fb = nb ? double(j + 1) / nb : 2;
    if (i < na && j < nb && std::fabs(fa - fb) < 1e-12) {
      out.add_face({A[i], A[i + 1], B[j + 1], B[j]});
      ++i, ++j;
    } else if (j >= nb || (i < na && fa < fb)) {
      out.add_face({A[i], A[i + 1], B[j]});
      ++i;
    } else {
      out.add_face({A[i], B[j + 1], B[j]});
      ++j;
    }
  }
}

}  // namespace

// The node at each vertex is made directly as a sphere with one hole per incident edge:
// the rings' points facing each neighbouring ring are joined by a strip of quads, the top
// points (toward the surface normal) and the bottom points by two d-gon caps. This is the
// shape 5.9's convex hull yields in the ideal case; building it directly cannot fail.
//
//      top cap  R1(0) -- R2(0) -- .. -- Rd(0)
//                 |  strip  |
//      bottom   R1(h) -- R2(h) -- ..            h = m/2 (rounded down)
ColumnsResult columns(Mesh& m, const ColumnsParams& p) {
  const char* tool = "columns";
  columns_params().check(tool, p);
  if (p.thickness <= 0)
    throw InvalidInput(InvalidInput::Problem::Value, tool, "thickness", number_text(p.thickness),
                       "expected a number in (0, 1]: struts of radius 0 vanish");
  if (m.empty()) throw InvalidInput("columns: the mesh is empty");
  for (FaceId f : m.faces())
    if (m.is_point_sphere(f))
      throw InvalidInput("columns: the mesh has an isolated vertex (face " + std::to_string(rank_of(m, f)) + ")");
  for (EdgeId e : m.edges()) {
    if (m.is_self_loop(e))
      throw InvalidInput("columns: edge " + std::to_string(rank_of(m, e)) + " is a self-loop; a strut needs two ends");
    if (distance(m.position(m.edge_vertex(e, 0)), m.position(m.edge_vertex(e, 1))) <= 0)
      throw InvalidInput("columns: edge " + std::to_string(rank_of(m, e)) + " has zero length");
  }
  const double r = p.thickness;
  const int sm = p.segments;
  PolygonMeshInput out;
  std::vector<uint32_t> ring_base(m.corner_capacity(), Mesh::kNone);
  auto dir = [&](CornerId c) { return unit(m.position(m.vertex(m.next(c))) - m.position(m.vertex(c))); };
  for (VertexId v : m.vertices()) {
    std::vector<CornerId> cs;
    for (CornerId c : m.vertex_corners(v)) cs.push_back(c);
    const size_t d = cs.size();
    double L = 0;
    for (size_t i = 0; i < d; ++i)
      for (size_t j = i + 1; j < d; ++j) {
        const double cphi = std::clamp(dot(dir(cs[i]), dir(cs[j])), -1.0, 1.0), phi = std::acos(cphi);
        if (phi < 1e-6)
          throw InvalidInput("columns: two edges at vertex " + std::to_string(rank_of(m, v)) +
                             " run in the same direction");
        L = std::max(L, r / std::tan(phi / 2) + std::fabs(cphi) * r + 0.001 * r);
      }
    L += 1e-4;
    const Vec3 P = m.position(v);
    for (size_t j = 0; j < d; ++j) {
      const CornerId c = cs[j];
      const Vec3 u = dir(c);
      Vec3 w;
      if (d == 1)
        w = std::fabs(u.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      else if (d == 2)
        w = face_normal(m, m.face(c)) + face_normal(m, m.face(m.mate(c)));
      else
        w = corner_normal(m, c) + corner_normal(m, m.next(m.mate(c)));
      Vec3 wp = w - u * dot(w, u);
      if (length(wp) < 1e-9) {
        w = std::fabs(u.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        wp = w - u * dot(w, u);
      }
      wp = unit(wp);
      ring_base[c.idx] = uint32_t(out.positions.size());
      for (int k = 0; k < sm; ++k) out.positions.push_back(P + u * L + rotate(wp * r, u, 2 * M_PI * k / sm));
    }
    auto R = [&](size_t j, int k) { return ring_base[cs[j % d].idx] + uint32_t(((k % sm) + sm) % sm); };
    const int h = sm / 2;
    if (d == 1) {
      std::vector<uint32_t> cap;
      for (int k = sm - 1; k >= 0; --k) cap.push_back(R(0, k));
      out.add_face(cap.begin(), cap.end());
      continue;
    }
    for (size_t j = 0; j < d; ++j) {
      std::vector<uint32_t> A, B;
      for (int k = sm; k >= h; --k) A.push_back(R(j, k));  // ring j, the side facing ring j+1
      for (int k = 0; k <= h; ++k) B.push_back(R(j + 1, k));
      strip(out, A, B);
    }
    if (d >= 3) {
      std::vector<uint32_t> top, bottom;
      for (size_t j = 0; j < d; ++j) top.push_back(R(j, 0));
      for (size_t j = d; j-- > 0;) bottom.push_back(R(j, h));
      out.add_face(top.begin(), top.end());
      out.add_face(bottom.begin(), bottom.end());
    }
  }
  // Each strut: the two rings of an edge joined by m quads, point k of one end meeting the
  // point of the other end that makes the rings line up best.
  for (EdgeId e : m.edges()) {
    const uint32_t a = ring_base[m.side(e, 0).idx], b = ring_base[m.side(e, 1).idx];
    int best = 0;
    double best_d = 1e300;
    for (int s = 0; s < sm; ++s) {
      double sum = 0;
      for (int k = 0; k < sm; ++k) {
        const Vec3 d = out.positions[a + uint32_t(k)] - out.positions[b + uint32_t(((s - k) % sm + sm) % sm)];
        sum += dot(d, d);
      }
      if (sum < best_d) best_d = sum, best = s;
    }
    auto B = [&](int k) { return b + uint32_t(((best - k) % sm + sm) % sm); };
    for (int k = 0; k < sm; ++k) out.add_face({a + uint32_t(k), a + uint32_t((k + 1) % sm), B(k + 1), B(k)});
  }
  ColumnsResult res{m.num_edges(), m.num_vertices()};
  m = build_polygon_mesh(out);
  return res;
}

}  // namespace topmod
