#include "ops/extrude.h"

#include <cmath>

#include "dlfl/geometry.h"
#include "ops/elementary.h"
#include "ops/local_common.h"

namespace topmod {

using local::name_of;
using local::refuse;

namespace {

constexpr double kDeg = M_PI / 180.0;

// Checks a selection for any extrusion: each face alive, listed once, extrudable.
void require_extrudable(const Mesh& m, const std::vector<FaceId>& faces, const std::string& op) {
  local::require_faces(m, faces, op);
  for (FaceId f : faces) {
    const std::string why = why_not_extrude(m, f);
    if (!why.empty()) refuse(op, why);
  }
}

bool negligible_scale(double s) { return std::fabs(s) < 1e-9 || std::fabs(std::fabs(s) - 1) < 1e-9; }

void scale_about_mean(std::vector<Vec3>& q, double s) {
  if (negligible_scale(s)) return;
  Vec3 c;
  for (const Vec3& x : q) c += x;
  c /= double(q.size());
  for (Vec3& x : q) x = c + (x - c) * std::fabs(s);
}

void rotate_about(std::vector<Vec3>& q, const Vec3& c, const Vec3& axis, double radians) {
  if (radians == 0) return;
  for (Vec3& x : q) x = c + rotate(x - c, axis, radians);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

struct StepResult {
  FaceId cap;
  std::vector<CornerId> cap_corners;  // corner of q_i in the cap
  std::vector<VertexId> vertices;
  std::vector<FaceId> sides;  // the bridge's faces in ring order
};

// extrude-step(f, Q): sheet S(Q), bridge (or bridge-tri) of f's first corner with the
// back face's first corner, so that corner i of f meets q_i.
StepResult extrude_step(Mesh& m, FaceId f, const std::vector<Vec3>& q, bool triangulate) {
  auto sheet = make_sheet(m, q);
  auto b = bridge(m, m.first_corner(f), sheet.back_corners[0], triangulate);
  StepResult r;
  r.cap = sheet.front;
  r.cap_corners = sheet.front_corners;
  r.vertices = sheet.vertices;
  r.sides = b.faces;
  m.set_first_corner(sheet.front_corners[0]);
  return r;
}

// Everything a step made is part of the extrusion's result.
void record(ExtrudeResult& r, const StepResult& st) {
  append(r.side_faces, st.sides);
  append(r.vertices, st.vertices);
}

// The extrusions' outer loop: `segments` steps on one face, each on the cap the one
// before left. step(cap, k, r) makes step k on `cap`, records what it made in r and
// returns the new cap, which the last step leaves as the top face.
template <class Step>
ExtrudeResult repeat_steps(FaceId f, int segments, const Step& step) {
  ExtrudeResult r;
  for (int k = 0; k < segments; ++k) f = step(f, k, r);
  r.top_face = f;
  return r;
}

std::vector<EdgeId> face_edges(const Mesh& m, FaceId f) {
  std::vector<EdgeId> e;
  for (CornerId c : m.face_corners(f)) e.push_back(m.edge(c));
  return e;
}

// Deletes the given edges (cleanup) and returns the faces that kept their ids.
std::vector<FaceId> delete_edges(Mesh& m, const std::vector<EdgeId>& edges) {
  std::vector<FaceId> kept;
  for (EdgeId e : edges) kept.push_back(m.delete_edge(e, true).face);
  return kept;
}

// sigma(t) of operators.md 5.2: 1 at the ends, `pinch` at t = kappa.
double pinch_scale(double t, const ScherkCollinsParams& sc) {
  double pinch = sc.pinch;
  if (std::fabs(pinch) < 1e-4 && std::fabs(sc.pinch_center - 0.5) < 1e-12) pinch = 1e-4;
  const double k = sc.pinch_center, beta = sc.pinch_width;
  const double u = t <= k ? std::pow(t / k, 1.0 / beta) : std::pow(1.0 - (t - k) / (1.0 - k), 1.0 / beta);
  const double w = (1 - u) * (1 - u);
  return w + (1 - w) * pinch;
}

// A linear handle (operators.md 5.2) between faces A and B of equal degree, corners
// matched by their closest pair: rings at t = i/s interpolate A (forward from a0) and
// B (backward from b0), each scaled by sigma(t) about its centroid, made sheets and
// bridged in sequence. Returns the new faces.
//
//    A ====[ring 1]====[ring 2]==== ... ====B      V += n(s-1), E += n(2s-1), F += ns-2
void linear_handle(Mesh& m, FaceId fa, FaceId fb, const ScherkCollinsParams& sc, std::vector<FaceId>& made,
                   std::vector<VertexId>& made_v) {
  CornerId a0, b0;
  double best = -1;
  for (CornerId a : m.face_corners(fa))
    for (CornerId b : m.face_corners(fb)) {
      const double d = distance(m.position(m.vertex(a)), m.position(m.vertex(b)));
      if (best < 0 || d < best) {
        best = d;
        a0 = a;
        b0 = b;
      }
    }
  const uint32_t n = m.degree(fa);
  std::vector<Vec3> P(n), Q(n);
  CornerId a = a0, b = b0;
  for (uint32_t k = 0; k < n; ++k) {
    P[k] = m.position(m.vertex(a));
    Q[k] = m.position(m.vertex(b));
    a = m.next(a);
    b = m.prev(b);
  }
  const int s = sc.hole_segments;
  CornerId cur = a0;
  for (int i = 1; i < s; ++i) {
    const double t = double(i) / s;
    std::vector<Vec3> ring(n);
    for (uint32_t k = 0; k < n; ++k) ring[k] = lerp(P[k], Q[k], t);
    scale_about_mean(ring, pinch_scale(t, sc));
    auto sheet = make_sheet(m, ring);
    append(made, bridge(m, cur, sheet.back_corners[0]).faces);
    append(made_v, sheet.vertices);
    cur = sheet.front_corners[0];
  }
  append(made, bridge(m, cur, b0).faces);
}

// operators.md 2.9 on one band of quads H_0..H_(n-1) (n even).
int scherk_collins_band(Mesh& m, const std::vector<FaceId>& band, int twist, const ScherkCollinsParams& sc,
                        ExtrudeResult& out) {
  const int n = int(band.size());
  int handles = 0;
  for (int i = sc.init_skip; i < n / 2; i += sc.skip + 1) {
    const FaceId h1 = band[((i + twist) % n + n) % n];
    const FaceId h2 = band[((n - 1 - i + sc.init_skip + twist) % n + n) % n];
    if (h1 == h2 || !m.is_alive(h1) || !m.is_alive(h2)) continue;
    linear_handle(m, h1, h2, sc, out.side_faces, out.vertices);
    ++handles;
  }
  return handles;
}

// Positions of the current face and its frame.
struct Frame {
  std::vector<Vec3> p;
  Vec3 c, n;
  double mean_edge = 0;
  // p[i + d], the index taken round the face (d >= -n).
  const Vec3& at(size_t i, long d) const { return p[(i + size_t(long(p.size()) + d)) % p.size()]; }
};
Frame frame_of(const Mesh& m, FaceId f) {
  Frame fr;
  fr.p = face_positions(m, f);
  fr.c = centroid(m, f);
  fr.n = face_normal(m, f);
  const size_t k = fr.p.size();
  for (size_t i = 0; i < k; ++i) fr.mean_edge += distance(fr.p[i], fr.p[(i + 1) % k]);
  fr.mean_edge /= double(k);
  return fr;
}

}  // namespace

std::string why_not_extrude(const Mesh& m, FaceId f) {
  if (!m.is_alive(f)) return "there is no face #" + std::to_string(f.idx);
  if (m.is_point_sphere(f)) return name_of(m, f) + " is a point-sphere, not a polygon";
  if (m.degree(f) < 3) return name_of(m, f) + " has " + std::to_string(m.degree(f)) + " corner(s); at least 3 needed";
  if (length(face_normal(m, f)) < 0.5) return name_of(m, f) + " is degenerate (it has no normal)";
  return "";
}

bool can_extrude(const Mesh& m, FaceId f) { return why_not_extrude(m, f).empty(); }

// ---- 2.1 cubical ---------------------------------------------------------------------------------

std::vector<ExtrudeResult> extrude_cubical(Mesh& m, const std::vector<FaceId>& faces, const CubicalExtrudeParams& p) {
  const std::string op = "extrude-cubical";
  cubical_extrude_params().check(op, p);
  if (p.scherk_collins) {
    if (p.triangulate) refuse(op, "scherk-collins and triangulate exclude each other");
  }
  require_extrudable(m, faces, op);
  if (p.scherk_collins)
    for (FaceId f : faces)
      if (m.degree(f) % 2)
        refuse(op, "scherk-collins needs faces of even degree; " + name_of(m, f) + " has " +
                       std::to_string(m.degree(f)) + " corners");
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces)
    out.push_back(repeat_steps(f, p.segments, [&](FaceId cap, int k, ExtrudeResult& r) {
      Frame fr = frame_of(m, cap);
      std::vector<Vec3> q = fr.p;
      scale_about_mean(q, p.scale);
      rotate_about(q, fr.c, fr.n, p.rotation_degrees * kDeg);
      for (Vec3& x : q) x += fr.n * p.length;
      auto st = extrude_step(m, cap, q, p.triangulate);
      record(r, st);
      if (p.scherk_collins) r.handles += scherk_collins_band(m, st.sides, k * p.sc.hole_twist, p.sc, r);
      return st.cap;
    }));
  return out;
}

// ---- 2.2 Doo-Sabin ---------------------------------------------------------------------------------

namespace {

std::vector<Vec3> doo_sabin_points(const Frame& fr, double length, double twist, double scale) {
  const size_t n = fr.p.size();
  std::vector<Vec3> q(n), r(n);
  for (size_t i = 0; i < n; ++i) q[i] = fr.p[i] * (1 - twist) + fr.p[(i + 1) % n] * twist + fr.n * length;
  for (size_t i = 0; i < n; ++i) {
    Vec3 s;
    for (size_t j = 0; j < n; ++j) {
      const double w =
          i == j ? 0.25 + 5.0 / (4.0 * n) : (3 + 2 * std::cos(2 * M_PI * (double(i) - double(j)) / n)) / (4.0 * n);
      s += q[j] * w;
    }
    r[i] = s;
  }
  scale_about_mean(r, scale);
  return r;
}

}  // namespace

std::vector<ExtrudeResult> extrude_doo_sabin(Mesh& m, const std::vector<FaceId>& faces,
                                             const DooSabinExtrudeParams& p) {
  const std::string op = "extrude-doo-sabin";
  doo_sabin_extrude_params().check(op, p);
  require_extrudable(m, faces, op);
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces)
    out.push_back(repeat_steps(f, p.segments, [&](FaceId cap, int, ExtrudeResult& r) {
      auto st = extrude_step(m, cap, doo_sabin_points(frame_of(m, cap), p.length, p.twist, p.scale), false);
      record(r, st);
      return st.cap;
    }));
  return out;
}

// ---- 2.3 octahedral -----------------------------------------------------------------------------------

namespace {

// One dual-extrusion step: points over the edge midpoints, a band of triangles.
StepResult octahedral_step(Mesh& m, FaceId f, double length, double scale, double rotation) {
  Frame fr = frame_of(m, f);
  const size_t n = fr.p.size();
  std::vector<Vec3> q(n);
  for (size_t i = 0; i < n; ++i) q[i] = (fr.p[i] + fr.p[(i + 1) % n]) * 0.5 + fr.n * length;
  scale_about_mean(q, scale);
  rotate_about(q, fr.c + fr.n * length, fr.n, rotation);
  return extrude_step(m, f, q, true);
}

}  // namespace

std::vector<ExtrudeResult> extrude_octahedral(Mesh& m, const std::vector<FaceId>& faces,
                                              const OctahedralExtrudeParams& p) {
  const std::string op = "extrude-octahedral";
  octahedral_extrude_params().check(op, p);
  require_extrudable(m, faces, op);
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces)
    out.push_back(repeat_steps(f, p.segments, [&](FaceId cap, int, ExtrudeResult& r) {
      const std::vector<EdgeId> flat = face_edges(m, cap);
      auto st = octahedral_step(m, cap, p.length, p.scale, p.rotation_degrees * kDeg);
      append(r.vertices, st.vertices);
      if (p.mesh_flat_edges) {
        // Each edge triangle (p_i p_i+1 q_i) merges with the face beyond the old edge;
        // the vertex triangles (q_i-1 p_i q_i) stay.
        delete_edges(m, flat);
        for (size_t i = 1; i < st.sides.size(); i += 2) r.side_faces.push_back(st.sides[i]);
      } else {
        append(r.side_faces, st.sides);
      }
      return st.cap;
    }));
  return out;
}

// ---- 2.4 / 2.5 stellations --------------------------------------------------------------------------

std::vector<ExtrudeResult> stellate_faces(Mesh& m, const std::vector<FaceId>& faces, const StellateFaceParams& p) {
  const std::string op = "stellate-face";
  stellate_face_params().check(op, p);
  require_extrudable(m, faces, op);
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces) {
    const Vec3 apex = centroid(m, f) + face_normal(m, f) * p.length;
    auto fr = fan(m, f, apex);
    out.push_back({FaceId(), fr.faces, {fr.apex}, 0});
  }
  return out;
}

std::vector<ExtrudeResult> double_stellate_faces(Mesh& m, const std::vector<FaceId>& faces,
                                                 const StellateFaceParams& p) {
  const std::string op = "double-stellate-face";
  stellate_face_params().check(op, p);
  require_extrudable(m, faces, op);
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces) {
    const Vec3 n = face_normal(m, f);
    auto first = fan(m, f, centroid(m, f));
    ExtrudeResult r;
    r.vertices.push_back(first.apex);
    for (FaceId t : first.faces) {
      auto second = fan(m, t, centroid(m, t));
      r.vertices.push_back(second.apex);
      append(r.side_faces, second.faces);
    }
    m.set_position(first.apex, m.position(first.apex) + n * p.length);
    out.push_back(std::move(r));
  }
  return out;
}

// ---- 2.6 dodecahedral -----------------------------------------------------------------------------------

namespace {

// unit(cos a * unit(axis_in_plane) + sin a * up): a plane normal tilted by angle a.
Vec3 tilt(const Vec3& in_plane, const Vec3& up, double a) {
  return unit(unit(in_plane) * std::cos(a) + up * std::sin(a));
}

struct DodecaRings {
  std::vector<Vec3> r1, r2, r3;
};

DodecaRings dodecahedral_points(const Frame& fr, const DodecahedralExtrudeParams& p) {
  const size_t n = fr.p.size();
  const auto& b = fr.p;
  const Vec3 N = fr.n;
  const double L = fr.mean_edge, alpha = -p.angle_degrees * kDeg;
  // Tilted outward normal of edge i (b_i -> b_i+1).
  std::vector<Vec3> fe(n);
  for (size_t i = 0; i < n; ++i) fe[i] = tilt(cross(unit(fr.at(i, 1) - b[i]), N), N, alpha);
  DodecaRings r;
  r.r1.resize(n);
  r.r2.resize(n);
  r.r3.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 ep = unit(fr.at(i, -1) - b[i]), en = unit(fr.at(i, 1) - b[i]);
    const Vec3 fn = tilt(cross(en, N), N, alpha), fp = tilt(cross(N, ep), N, alpha);
    r.r1[i] = b[i] + unit(cross(fp, fn)) * (p.length1 * L);
  }
  const double cos54 = std::cos(54 * kDeg);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 u = unit(fr.at(i, 1) - b[i]);
    r.r2[i] = (r.r1[i] + r.r1[(i + 1) % n]) * 0.5 + unit(cross(fe[i], u)) * (p.length2 * L * cos54);
  }
  for (size_t i = 0; i < n; ++i) {
    // The original squares length3; kept so that its files' parameters give its shapes.
    const double h = (distance(fr.at(i, -1), b[i]) + distance(fr.at(i, 1), b[i])) / 2 * p.length3 * p.length3;
    const size_t ip = (i + n - 1) % n, in = (i + 1) % n;
    const Vec3 A = unit(cross(unit(r.r2[i] - r.r1[i]), unit(r.r2[ip] - r.r1[i])));
    const Vec3 B = unit(cross(unit(r.r2[in] - r.r1[in]), unit(r.r2[i] - r.r1[in])));
    r.r3[i] = r.r2[i] + unit(cross(A, B)) * h;
  }
  return r;
}

}  // namespace

std::vector<ExtrudeResult> extrude_dodecahedral(Mesh& m, const std::vector<FaceId>& faces,
                                                const DodecahedralExtrudeParams& p) {
  const std::string op = "extrude-dodecahedral";
  dodecahedral_extrude_params().check(op, p);
  require_extrudable(m, faces, op);
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces) {
    ExtrudeResult result = repeat_steps(f, p.segments, [&](FaceId cap, int k, ExtrudeResult& r) {
      const std::vector<EdgeId> previous_cap = face_edges(m, cap);
      const DodecaRings rings = dodecahedral_points(frame_of(m, cap), p);
      auto s1 = extrude_step(m, cap, rings.r1, false);
      const std::vector<EdgeId> poly1 = face_edges(m, s1.cap);
      auto s2 = extrude_step(m, s1.cap, rings.r2, true);
      const std::vector<EdgeId> poly2 = face_edges(m, s2.cap);
      auto s3 = extrude_step(m, s2.cap, rings.r3, false);
      // Quad + triangle over each R1 edge: a lower pentagon; triangle + quad over
      // each R2 edge: an upper pentagon.
      append(r.side_faces, delete_edges(m, poly1));
      append(r.side_faces, delete_edges(m, poly2));
      if (p.hexagonalize && k > 0) delete_edges(m, previous_cap);
      for (auto* s : {&s1, &s2, &s3}) append(r.vertices, s->vertices);
      return s3.cap;
    });
    // Faces merged away by hexagonalize are no longer alive.
    std::vector<FaceId> alive;
    for (FaceId x : result.side_faces)
      if (m.is_alive(x)) alive.push_back(x);
    result.side_faces = alive;
    out.push_back(std::move(result));
  }
  return out;
}

// ---- 2.7 icosahedral ------------------------------------------------------------------------------------

namespace {

struct IcosaRings {
  std::vector<Vec3> m, s, t;  // s[i]: apex of the pentagon that contains b_(i+1)
};

IcosaRings icosahedral_points(const Frame& fr, const IcosahedralExtrudeParams& p) {
  const size_t n = fr.p.size();
  const auto& b = fr.p;
  const Vec3 N = fr.n;
  const double L = fr.mean_edge, alpha = -p.angle_degrees * kDeg;
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  IcosaRings r;
  r.m.resize(n);
  r.s.resize(n);
  r.t.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 u = unit(fr.at(i, 1) - b[i]);
    const Vec3 fn = tilt(cross(u, N), N, alpha);
    r.m[i] = b[i] + (fr.at(i, 1) - b[i]) * 0.5 + unit(cross(fn, u)) * (p.length1 * L * std::sqrt(3.0) / 2);
  }
  for (size_t i = 0; i < n; ++i) {
    const size_t ip = (i + n - 1) % n;
    const Vec3 ep = unit(fr.at(i, -1) - b[i]), en = unit(fr.at(i, 1) - b[i]);
    const Vec3 fn = -tilt(cross(en, N), N, alpha), fp = -tilt(cross(N, ep), N, alpha);
    const Vec3 F2 = unit(unit(cross(r.m[i] - b[i], fn)) * ca + fn * sa);
    const Vec3 P2 = unit(unit(cross(fp, r.m[ip] - b[i])) * ca + fp * sa);
    r.s[ip] = b[i] + unit(cross(P2, F2)) * (p.length2 * L);
  }
  // t_i: the faces (s_i, t_i, m_i) and (s_i-1, m_i, t_i) leave the known faces
  // (s_i, m_i, b_i+1) (normal fn) and (s_i-1, b_i, m_i) (normal fp) at the same angle,
  // hinged on their shared edges m_i-s_i (c) and m_i-s_i-1 (a). operators.md 2.7 writes
  // the hinges as x and y (the edges to b_i+1 and b_i), which tilts the faces about the
  // wrong lines: the cap then misses the regular icosahedron by a few per cent of an
  // edge. The hinges c and a give it exactly.
  for (size_t i = 0; i < n; ++i) {
    const size_t ip = (i + n - 1) % n;
    const Vec3 a = unit(r.s[ip] - r.m[i]), c = unit(r.s[i] - r.m[i]);
    const Vec3 x = unit(fr.at(i, 1) - r.m[i]), y = unit(b[i] - r.m[i]);
    const Vec3 fp = -unit(cross(a, y)), fn = -unit(cross(x, c));
    const Vec3 F2 = unit(unit(cross(c, fn)) * ca + fn * sa);
    const Vec3 P2 = unit(unit(cross(fp, a)) * ca + fp * sa);
    r.t[i] = r.m[i] + unit(cross(P2, F2)) * (p.length3 * L);
  }
  return r;
}

}  // namespace

std::vector<ExtrudeResult> extrude_icosahedral(Mesh& m, const std::vector<FaceId>& faces,
                                               const IcosahedralExtrudeParams& p) {
  const std::string op = "extrude-icosahedral";
  icosahedral_extrude_params().check(op, p);
  require_extrudable(m, faces, op);
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces)
    out.push_back(repeat_steps(f, p.segments, [&](FaceId cap, int, ExtrudeResult& r) {
      const IcosaRings rings = icosahedral_points(frame_of(m, cap), p);
      auto s1 = extrude_step(m, cap, rings.m, true);
      // Triangles (b_i b_i+1 m_i) stay; the triangles (m_i-1 b_i m_i) become pentagons.
      for (size_t i = 0; i < s1.sides.size(); i += 2) r.side_faces.push_back(s1.sides[i]);
      const std::vector<EdgeId> poly = face_edges(m, s1.cap);
      auto s2 = extrude_step(m, s1.cap, rings.t, false);
      // Edge m_i - m_i+1 separates (m_i b_i+1 m_i+1) from the quad (m_i m_i+1 t_i+1 t_i):
      // their union is the pentagon whose apex is s_i.
      const std::vector<FaceId> pentagons = delete_edges(m, poly);
      for (size_t i = 0; i < pentagons.size(); ++i) {
        auto fr = fan(m, pentagons[i], rings.s[i]);
        append(r.side_faces, fr.faces);
        r.vertices.push_back(fr.apex);
      }
      append(r.vertices, s1.vertices);
      append(r.vertices, s2.vertices);
      return s2.cap;
    }));
  return out;
}

// ---- 2.8 dome ------------------------------------------------------------------------------------------

std::vector<ExtrudeResult> extrude_dome(Mesh& m, const std::vector<FaceId>& faces, const DomeExtrudeParams& p) {
  const std::string op = "extrude-dome";
  dome_extrude_params().check(op, p);
  require_extrudable(m, faces, op);
  static const double kLength[5] = {0.3, 0.18, 0.10, 0.05, 0.025};
  static const double kScale[5] = {1.7, 1.6, 1.4, 1.2, 1.1};
  std::vector<ExtrudeResult> out;
  for (FaceId f : faces) {
    ExtrudeResult result = repeat_steps(f, 5, [&](FaceId cap, int k, ExtrudeResult& r) {
      auto q = doo_sabin_points(frame_of(m, cap), kLength[k] * p.height, p.twist / 5, kScale[k] * p.scale);
      auto st = extrude_step(m, cap, q, false);
      record(r, st);
      return st.cap;
    });
    // The last cap is fanned to a low apex: a dome has no top face.
    const FaceId top = result.top_face;
    result.top_face = FaceId();
    auto fr = fan(m, top, centroid(m, top) + face_normal(m, top) * (0.01 * p.height));
    append(result.side_faces, fr.faces);
    result.vertices.push_back(fr.apex);
    out.push_back(std::move(result));
  }
  return out;
}

// ---- registry --------------------------------------------------------------------------------------------

namespace {

OperatorResult collect(const std::vector<ExtrudeResult>& rs) {
  OperatorResult res;
  int handles = 0;
  for (const auto& r : rs) {
    if (r.top_face.valid()) res.faces.push_back(r.top_face);
    res.vertices.insert(res.vertices.end(), r.vertices.begin(), r.vertices.end());
    handles += r.handles;
  }
  if (handles) res.message = std::to_string(handles) + " Scherk-Collins hole(s) added";
  return res;
}

}  // namespace

// ---- parameters ---------------------------------------------------------------------------------------

namespace {

// The distance, rotation, scale and steps of the prism-like extrusions (operators.md 2.1, 2.3).
template <class P>
ParamSet<P> prism_params() {
  return ParamSet<P>()
      .add(&P::length, number("length", -100, 100, "distance along the face normal").with_soft_range(-5, 5, 0.01))
      .add(&P::rotation_degrees,
           number("rotation", 0, 360, "rotation about the normal, degrees").with_label("Rotation (degrees)"))
      .add(&P::scale, number("scale", 0, 10, "scale of the new cap").with_soft_range(0, 3, 0.01))
      .add(&P::segments, integer("segments", 1, 50, "number of repeated steps"));
}

// The tilt and lengths of the polyhedral extrusions (operators.md 2.6, 2.7).
template <class P>
ParamSet<P> polyhedral_params(const char* length3_help) {
  return ParamSet<P>()
      .add(&P::angle_degrees, number("angle", 0, 180, "tilt angle, degrees").with_label("Angle (degrees)"))
      .add(&P::length1,
           number("length1", 0, 100, "first length (relative to the mean edge)").with_soft_range(0, 3, 0.01))
      .add(&P::length2, number("length2", 0, 100, "second length").with_soft_range(0, 3, 0.01))
      .add(&P::length3, number("length3", 0, 100, length3_help).with_soft_range(0, 3, 0.01))
      .add(&P::segments, integer("segments", 1, 50, "number of repeated steps"));
}

const ParamSet<ScherkCollinsParams>& scherk_collins_params() {
  static const auto set =
      ParamSet<ScherkCollinsParams>()
          .add(&ScherkCollinsParams::pinch, number("pinch", -1, 10, "Scherk-Collins: hole scale at the pinch centre"))
          .add(&ScherkCollinsParams::pinch_center,
               number("pinch-center", 0.1, 1, "Scherk-Collins: where along a hole the pinch is"))
          .add(&ScherkCollinsParams::pinch_width, number("pinch-width", 0.001, 10, "Scherk-Collins: pinch exponent"))
          .add(&ScherkCollinsParams::hole_segments,
               integer("hole-segments", 1, 100, "Scherk-Collins: segments of each hole handle"))
          .add(&ScherkCollinsParams::init_skip, integer("init-skip", 0, 100, "Scherk-Collins: first quad paired"))
          .add(&ScherkCollinsParams::skip, integer("skip", 0, 100, "Scherk-Collins: quads skipped between pairs"))
          .add(&ScherkCollinsParams::hole_twist,
               integer("hole-twist", 0, 100, "Scherk-Collins: ring shift added per following band"));
  return set;
}

}  // namespace

const ParamSet<CubicalExtrudeParams>& cubical_extrude_params() {
  static const auto set = prism_params<CubicalExtrudeParams>()
                              .add(&CubicalExtrudeParams::triangulate,
                                   flag("triangulate-new-faces", "split each side quad into two triangles"))
                              .add(&CubicalExtrudeParams::scherk_collins,
                                   flag("scherk-collins", "join opposite side quads by saddle holes (even degree)"))
                              .add(&CubicalExtrudeParams::sc, scherk_collins_params());
  return set;
}

const ParamSet<DooSabinExtrudeParams>& doo_sabin_extrude_params() {
  static const auto set =
      ParamSet<DooSabinExtrudeParams>()
          .add(&DooSabinExtrudeParams::length,
               number("length", -100, 100, "distance along the face normal").with_soft_range(-5, 5, 0.01))
          .add(&DooSabinExtrudeParams::twist, number("twist", -5, 5, "twist toward the next corner"))
          .add(&DooSabinExtrudeParams::scale,
               number("scale", 0, 10, "scale of the new cap").with_soft_range(0, 3, 0.01))
          .add(&DooSabinExtrudeParams::segments, integer("segments", 1, 50, "number of repeated steps"));
  return set;
}

const ParamSet<OctahedralExtrudeParams>& octahedral_extrude_params() {
  static const auto set = prism_params<OctahedralExtrudeParams>().add(
      &OctahedralExtrudeParams::mesh_flat_edges,
      flag("mesh-flat-edges", "merge each edge triangle with the face beyond"));
  return set;
}

const ParamSet<StellateFaceParams>& stellate_face_params() {
  static const auto set = ParamSet<StellateFaceParams>().add(
      &StellateFaceParams::length,
      number("length", -100, 100, "distance along the face normal").with_soft_range(-5, 5, 0.01));
  return set;
}

const ParamSet<DodecahedralExtrudeParams>& dodecahedral_extrude_params() {
  static const auto set = polyhedral_params<DodecahedralExtrudeParams>("third length (used squared)")
                              .add(&DodecahedralExtrudeParams::hexagonalize,
                                   flag("hexagonalize", "merge consecutive rings (segments >= 2)"));
  return set;
}

const ParamSet<IcosahedralExtrudeParams>& icosahedral_extrude_params() {
  static const auto set = polyhedral_params<IcosahedralExtrudeParams>("third length");
  return set;
}

const ParamSet<DomeExtrudeParams>& dome_extrude_params() {
  static const auto set =
      ParamSet<DomeExtrudeParams>()
          .add(&DomeExtrudeParams::height, number("height", -10, 100, "dome height").with_soft_range(-3, 3, 0.01))
          .add(&DomeExtrudeParams::twist, number("twist", -1, 1, "total twist"))
          .add(&DomeExtrudeParams::scale, number("scale", 0, 10, "scale of the new cap").with_soft_range(0, 3, 0.01));
  return set;
}

// ---- registry --------------------------------------------------------------------------------------------

void register_extrusion_operators(Registry& reg) {
  // Each extrusion takes the faces to extrude, then the options of its struct; `per_step`
  // is the faces each extruded face of degree n adds per segment (the counts of
  // operators.md 2.x), for the result-size estimate.
  auto add = [&]<class P>(OperatorName name, std::string desc, const ParamSet<P>& options,
                          std::vector<ExtrudeResult> (*extrude)(Mesh&, const std::vector<FaceId>&, const P&),
                          auto per_face) {
    OperatorSpec s = operator_spec("Extrusion", std::move(name), std::move(desc),
                                   joined({faces("faces", "the faces to extrude (or all)")}, options.specs()),
                                   [&options, extrude](Mesh& m, const ParamValues& v, const OperatorContext&) {
                                     return collect(extrude(m, v.get_faces("faces"), options.read(v)));
                                   });
    s.estimate_faces = [&options, per_face](const Mesh& m, const ParamValues& v) {
      const P p = options.read(v);
      double added = 0;
      for (FaceId f : v.get_faces("faces")) added += per_face(m.degree(f), p);
      return double(m.num_faces()) + added;
    };
    reg.add(std::move(s));
  };
  add({"extrude-cubical", "Cubical Extrusion"},
      "Extrude faces into prisms (optionally triangulated, or with Scherk-Collins holes)", cubical_extrude_params(),
      &extrude_cubical,
      [](uint32_t n, const CubicalExtrudeParams& p) { return double(p.segments) * n * (p.triangulate ? 2.0 : 1.0); });
  add({"extrude-doo-sabin", "Doo-Sabin Extrusion"},
      "Extrude faces with the Doo-Sabin mask (rounded, optionally twisted)", doo_sabin_extrude_params(),
      &extrude_doo_sabin, [](uint32_t n, const DooSabinExtrudeParams& p) { return double(p.segments) * 2.0 * n; });
  add({"extrude-octahedral", "Octahedral Extrusion"},
      "Dual extrusion: a band of triangles to points over the edge midpoints", octahedral_extrude_params(),
      &extrude_octahedral, [](uint32_t n, const OctahedralExtrudeParams& p) { return double(p.segments) * 2.0 * n; });
  add({"stellate-face", "Stellate Face"}, "Fan faces to an apex above their centroids", stellate_face_params(),
      &stellate_faces, [](uint32_t n, const StellateFaceParams&) { return double(n) - 1; });
  add({"double-stellate-face", "Double Stellate Face"},
      "Stellate faces, stellate the triangles again, lift the first apex", stellate_face_params(),
      &double_stellate_faces, [](uint32_t n, const StellateFaceParams&) { return 3.0 * n - 1; });
  add({"extrude-dodecahedral", "Dodecahedral Extrusion"}, "Grow a dodecahedron's worth of pentagons on faces",
      dodecahedral_extrude_params(), &extrude_dodecahedral,
      [](uint32_t n, const DodecahedralExtrudeParams& p) { return double(p.segments) * 2.0 * n; });
  add({"extrude-icosahedral", "Icosahedral Extrusion"}, "Grow an icosahedron's worth of triangles on faces",
      icosahedral_extrude_params(), &extrude_icosahedral,
      [](uint32_t n, const IcosahedralExtrudeParams& p) { return double(p.segments) * 6.0 * n; });
  add({"extrude-dome", "Dome Extrusion"}, "Five Doo-Sabin steps and a low apex: a dome on faces", dome_extrude_params(),
      &extrude_dome, [](uint32_t n, const DomeExtrudeParams&) { return 6.0 * n - 1; });
}

}  // namespace topmod
