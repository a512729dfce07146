#include "highgenus/handles.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "dlfl/stats.h"
#include "highgenus/detail.h"
#include "ops/elementary.h"

namespace topmod {

using highgenus_detail::check_corner;
using highgenus_detail::minimal_rotation;

double pinch_scale(double t, double pinch, double center, double width) {
  if (std::fabs(pinch) < 1e-4 && center == 0.5) pinch = 1e-4;
  double u;
  if (t <= center)
    u = std::pow(t / center, 1.0 / width);
  else
    u = std::pow(std::max(0.0, 1.0 - (t - center) / (1.0 - center)), 1.0 / width);
  const double a = (1 - u) * (1 - u);
  return a + (1 - a) * pinch;
}

namespace {

bool same_component(const Mesh& m, FaceId a, FaceId b) {
  std::vector<uint32_t> comp;
  label_components(m, comp);
  return comp[m.vertex(m.first_corner(a)).idx] == comp[m.vertex(m.first_corner(b)).idx];
}

// Checks two picked corners and equalises their faces' degrees. Refuses before changing
// anything; afterwards returns the corners at the picked vertices (a split may have
// replaced a picked corner by a copy at the same vertex).
std::pair<CornerId, CornerId> prepare_faces(Mesh& m, CornerId a0, CornerId b0, const char* tool) {
  check_corner(tool, m, a0, "the first corner");
  check_corner(tool, m, b0, "the second corner");
  const FaceId fa = m.face(a0), fb = m.face(b0);
  if (fa == fb)
    throw InvalidInput(std::string(tool) + ": both corners lie in face " + std::to_string(rank_of(m, fa)) +
                       "; a handle needs two different faces");
  if (m.degree(fa) == m.degree(fb)) return {a0, b0};
  const FaceId small = m.degree(fa) < m.degree(fb) ? fa : fb, other = small == fa ? fb : fa;
  bool splittable = false;
  for (CornerId c : m.face_corners(small)) {
    const CornerId mt = m.mate(c);
    if (!(mt.valid() && m.face(mt) == other)) splittable = true;
  }
  if (!splittable)
    throw InvalidInput(std::string(tool) + ": every edge of face " + std::to_string(rank_of(m, small)) +
                       " is shared with face " + std::to_string(rank_of(m, other)) +
                       ", so their degrees cannot be equalised");
  const VertexId va = m.vertex(a0), vb = m.vertex(b0);
  equalize_degrees(m, a0, b0);
  auto refind = [&](CornerId c, FaceId f, VertexId v) {
    if (m.is_alive(c) && m.face(c) == f) return c;
    for (CornerId x : m.face_corners(f))
      if (m.vertex(x) == v) return x;
    return CornerId();
  };
  return {refind(a0, fa, va), refind(b0, fb, vb)};
}

std::vector<Vec3> ring_positions_forward(const Mesh& m, CornerId c) {
  std::vector<Vec3> p;
  CornerId x = c;
  do {
    p.push_back(m.position(m.vertex(x)));
    x = m.next(x);
  } while (x != c);
  return p;
}
std::vector<Vec3> ring_positions_backward(const Mesh& m, CornerId c) {
  std::vector<Vec3> p;
  CornerId x = c;
  do {
    p.push_back(m.position(m.vertex(x)));
    x = m.prev(x);
  } while (x != c);
  return p;
}

Vec3 mean(const std::vector<Vec3>& p) {
  Vec3 s;
  for (const Vec3& x : p) s += x;
  return p.empty() ? s : s / double(p.size());
}

void scale_about_centroid(std::vector<Vec3>& p, double s) {
  const Vec3 c = mean(p);
  for (Vec3& x : p) x = c + (x - c) * s;
}

// The tube: a sheet per ring, then bridges A -> ring 1 -> .. -> ring s-1 -> B with the
// first corners matched throughout (so a_k, the ring points k and b_k line up).
HandleResult build_tube(Mesh& m, CornerId a0, CornerId b0, const std::vector<std::vector<Vec3>>& rings,
                        bool triangulate) {
  HandleResult r;
  r.joined_components = !same_component(m, m.face(a0), m.face(b0));
  CornerId from = a0;
  for (const auto& ring : rings) {
    SheetResult sh = make_sheet(m, ring);
    r.rings.push_back(sh.vertices);
    r.bands.push_back(bridge(m, from, sh.back_corners[0], triangulate).faces);
    from = sh.front_corners[0];
  }
  r.bands.push_back(bridge(m, from, b0, triangulate).faces);
  return r;
}

// Scherk-Collins on the bands the options select (every (segment_skip + 1)-th band).
void apply_scherk_collins(Mesh& m, HandleResult& r, const ScherkCollinsBandParams& p) {
  int twist = 0;
  for (size_t i = 0; i < r.bands.size(); ++i) {
    if (i % size_t(p.segment_skip + 1) != 0) continue;
    r.scherk_collins_holes += scherk_collins_band(m, r.bands[i], twist, p);
    twist += p.hole_twist;
  }
}

// The direction the curved handles bend toward when the faces point away from each other:
// the part of (chord midpoint - mesh centroid) perpendicular to the chord, or A's first
// edge made perpendicular to the chord.
Vec3 default_bend_direction(const Mesh& m, CornerId a0, const Vec3& c1, const Vec3& c2) {
  const Vec3 z = unit(c2 - c1);
  Vec3 mc;
  size_t n = 0;
  for (VertexId v : m.vertices()) {
    mc += m.position(v);
    ++n;
  }
  mc /= double(std::max<size_t>(n, 1));
  Vec3 d = (c1 + c2) * 0.5 - mc;
  d -= z * dot(d, z);
  if (length(d) >= 1e-6 * distance(c1, c2) && length(d) > 0) return unit(d);
  Vec3 e = m.position(m.vertex(m.next(a0))) - m.position(m.vertex(a0));
  e -= z * dot(e, z);
  if (length(e) > 0) return unit(e);
  return unit(cross(z, std::fabs(z.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
}

// End directions of the curved handles: n1 = N(A), n2 = -N(B); where one of them points
// straight back along the chord (the faces point away from each other), both face normals
// are turned by `bend` radians toward `dir`, so the curve leaves A toward dir and comes
// back into B from that side, round the outside.
void bend_if_opposed(Vec3& n1, Vec3& n2, const Vec3& z, const Vec3& dir, double bend) {
  const double eps = 1e-6;
  if (dot(n1, z) > -1 + eps && dot(n2, z) > -1 + eps) return;
  const Vec3 na = n1, nb = -n2;  // outward normals of A and B
  const Vec3 d = unit(dir);
  auto turn = [&](const Vec3& n) {
    Vec3 dp = d - n * dot(d, n);
    if (length(dp) < 1e-9) return n;
    return unit(n * std::cos(bend) + unit(dp) * std::sin(bend));
  };
  n1 = turn(na);
  n2 = -turn(nb);
}

struct HermiteSetup {
  HandleCurve curve;
  Vec3 n1_face, n2_face;  // the faces' own directions (A's normal, B's reversed normal)
  Vec3 z, fallback;
};

HermiteSetup hermite_setup(const Mesh& m, CornerId a0, CornerId b0, const HermiteHandleParams& p) {
  HermiteSetup h;
  const FaceId fa = m.face(a0), fb = m.face(b0);
  const Vec3 c1 = centroid(m, fa), c2 = centroid(m, fb);
  Vec3 n1 = face_normal(m, fa), n2 = -face_normal(m, fb);
  h.n1_face = n1;
  h.n2_face = n2;
  h.z = unit(c2 - c1);
  const Vec3 dir = p.bend_direction ? *p.bend_direction : default_bend_direction(m, a0, c1, c2);
  h.fallback = dir;
  bend_if_opposed(n1, n2, h.z, dir, p.bend_angle * M_PI / 180.0);
  // Normal twist: turn n1 and n2 in opposite senses about their common perpendicular.
  const Vec3 ax = cross(n1, n2);
  if (p.normal_twist != 0 && length(ax) > 1e-9) {
    const Vec3 a = unit(ax);
    const double g = std::acos(std::clamp(dot(n1, n2), -1.0, 1.0));
    const double rr = p.normal_twist > 0 ? g * p.normal_twist / 2 : (M_PI - g) * p.normal_twist / 2;
    n1 = rotate(n1, a, rr);
    n2 = rotate(n2, a, -rr);
  }
  const double w1 = p.weight1, w2 = p.symmetric ? p.weight1 : p.weight2;
  h.curve = {c1, c2, n1 * w1, n2 * w2};
  return h;
}

void check_hermite_params(const char* tool, const HermiteHandleParams& p) {
  hermite_handle_params().check(tool, p);
  if (p.bend_direction && length(*p.bend_direction) == 0)
    throw InvalidInput(InvalidInput::Problem::Value, tool, "bend-direction", "0;0;0", "expected a nonzero vector");
  if (p.scherk_collins && p.triangulate)
    throw InvalidInput(std::string(tool) + ": scherk-collins and triangulate exclude each other");
}

// Polar form of a centred polygon in the plane perpendicular to z (after `rot`), angles
// made increasing. Refuses a polygon that is not star-shaped about its centroid.
void polar(const std::vector<Vec3>& pts, const highgenus_detail::Rotation& rot, const Vec3& x, const Vec3& y,
           std::vector<double>& ang, std::vector<double>& dist, const char* tool, const Mesh& m, FaceId f) {
  const size_t n = pts.size();
  ang.resize(n);
  dist.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const Vec3 q = rot.apply(pts[k]);
    const double px = dot(q, x), py = dot(q, y);
    ang[k] = std::atan2(py, px);
    dist[k] = std::hypot(px, py);
  }
  for (size_t k = 1; k < n; ++k)
    while (ang[k] < ang[k - 1]) ang[k] += 2 * M_PI;
  // Star-shaped about the centroid: every step turns forward and the steps add to one turn.
  bool star = true;
  for (size_t k = 0; k < n && star; ++k) {
    const Vec3 a = rot.apply(pts[k]), b = rot.apply(pts[(k + 1) % n]);
    const Vec3 zz = cross(x, y);
    if (dot(cross(a, b), zz) <= 1e-12 * (length(a) * length(b) + 1e-300)) star = false;
  }
  if (star && ang[n - 1] - ang[0] >= 2 * M_PI - 1e-9) star = false;
  if (!star)
    throw InvalidInput(std::string(tool) + ": face " + std::to_string(rank_of(m, f)) +
                       " is not star-shaped about its centroid, so its shape cannot be interpolated");
}

// Both faces in polar form in one frame (5.4 step 2): centred, turned so that A's normal
// and B's reversed normal map to the chord direction z, angles from x = unit(P_0 + P_(n-1)).
struct HermiteShapes {
  HermiteSetup setup;
  Vec3 x, y, z;
  std::vector<double> tp, dp, tq, dq;
};

HermiteShapes hermite_shapes(const Mesh& m, CornerId a, CornerId b, const HermiteHandleParams& p, const char* tool) {
  HermiteShapes hs;
  hs.setup = hermite_setup(m, a, b, p);
  const HermiteSetup& h = hs.setup;
  std::vector<Vec3> P = ring_positions_forward(m, a), Q = ring_positions_backward(m, b);
  for (Vec3& q : P) q -= h.curve.c1;
  for (Vec3& q : Q) q -= h.curve.c2;
  // When the centroids coincide the face normal stands in for the chord.
  hs.z = length(h.curve.c2 - h.curve.c1) > 0 ? h.z : h.n1_face;
  const auto ra = minimal_rotation(h.n1_face, hs.z, h.fallback), rb = minimal_rotation(h.n2_face, hs.z, h.fallback);
  Vec3 px = ra.apply(P[0] + P.back());
  px -= hs.z * dot(px, hs.z);
  if (length(px) < 1e-12 * (length(P[0]) + 1e-300)) {
    px = ra.apply(P[0]);
    px -= hs.z * dot(px, hs.z);
  }
  hs.x = unit(px);
  hs.y = cross(hs.z, hs.x);
  polar(P, ra, hs.x, hs.y, hs.tp, hs.dp, tool, m, m.face(a));
  polar(Q, rb, hs.x, hs.y, hs.tq, hs.dq, tool, m, m.face(b));
  return hs;
}

}  // namespace

Vec3 HandleCurve::point(double t) const {
  const double s2 = t * t, s3 = s2 * t;
  return c1 * (2 * s3 - 3 * s2 + 1) + t1 * (s3 - 2 * s2 + t) + c2 * (-2 * s3 + 3 * s2) + t2 * (s3 - s2);
}

Vec3 HandleCurve::tangent(double t) const {
  const double tt = t * t;
  return c1 * (6 * tt - 6 * t) + t1 * (3 * tt - 4 * t + 1) + c2 * (-6 * tt + 6 * t) + t2 * (3 * tt - 2 * t);
}

std::pair<CornerId, CornerId> closest_corners(const Mesh& m, FaceId a, FaceId b) {
  CornerId ba, bb;
  double best = 1e300;
  for (CornerId x : m.face_corners(a))
    for (CornerId y : m.face_corners(b)) {
      const double d = distance(m.position(m.vertex(x)), m.position(m.vertex(y)));
      if (d < best) {
        best = d;
        ba = x;
        bb = y;
      }
    }
  return {ba, bb};
}

HandleResult add_handle(Mesh& m, CornerId a0, CornerId b0, const HandleParams& p) {
  const char* tool = "add-handle";
  handle_params().check(tool, p);
  auto [a, b] = prepare_faces(m, a0, b0, tool);
  const std::vector<Vec3> P = ring_positions_forward(m, a), Q = ring_positions_backward(m, b);
  std::vector<std::vector<Vec3>> rings;
  const int s = p.segments;
  for (int i = 1; i < s; ++i) {
    const double t = double(i) / s;
    std::vector<Vec3> ring(P.size());
    for (size_t k = 0; k < P.size(); ++k) ring[k] = lerp(P[k], Q[k], t);
    scale_about_centroid(ring, pinch_scale(t, p.pinch, p.pinch_center, p.pinch_width));
    rings.push_back(std::move(ring));
  }
  return build_tube(m, a, b, rings, false);
}

HandleResult add_handle_closest(Mesh& m, FaceId a, FaceId b, const ClosestHandleParams& p) {
  const char* tool = "add-handle-closest";
  highgenus_detail::check_face(tool, m, a, "the first face");
  highgenus_detail::check_face(tool, m, b, "the second face");
  if (a == b)
    throw InvalidInput(std::string(tool) + ": the two faces are the same face " + std::to_string(rank_of(m, a)));
  closest_handle_params().check(tool, p);
  auto [ca, cb] = closest_corners(m, a, b);
  HandleParams hp;
  hp.segments = p.segments;
  return add_handle(m, ca, cb, hp);
}

HandleCurve hermite_curve(const Mesh& m, CornerId a0, CornerId b0, const HermiteHandleParams& p) {
  return hermite_setup(m, a0, b0, p).curve;
}

HandleResult add_handle_hermite(Mesh& m, CornerId a0, CornerId b0, const HermiteHandleParams& p) {
  const char* tool = "add-handle-hermite";
  check_hermite_params(tool, p);
  check_corner(tool, m, a0, "the first corner");
  check_corner(tool, m, b0, "the second corner");
  const int s = p.segments;
  if (s == 1) {
    auto [a, b] = prepare_faces(m, a0, b0, tool);
    HandleResult r = build_tube(m, a, b, {}, p.triangulate);
    if (p.scherk_collins) apply_scherk_collins(m, r, p.scherk);
    return r;
  }
  // Shapes are read and checked before anything changes: equalisation only adds midpoints,
  // which keeps a star-shaped face star-shaped, but a refusal must leave the mesh as it was.
  (void)hermite_shapes(m, a0, b0, p, tool);
  auto [a, b] = prepare_faces(m, a0, b0, tool);
  HermiteShapes hs = hermite_shapes(m, a, b, p, tool);
  const HermiteSetup& h = hs.setup;
  const Vec3 x = hs.x, y = hs.y, z = hs.z;
  std::vector<double>&tp = hs.tp, &dp = hs.dp, &tq = hs.tq, &dq = hs.dq;
  const size_t n = tp.size();
  double shift = 0;
  if (tq[0] - tp[0] > M_PI) shift = -2 * M_PI;
  if (tq[0] - tp[0] < -M_PI) shift = 2 * M_PI;
  shift += 2 * M_PI * p.extra_twists;
  for (double& t : tq) t += shift;
  std::vector<std::vector<Vec3>> rings;
  for (int i = 1; i < s; ++i) {
    const double t = double(i) / s;
    std::vector<Vec3> ring(n);
    for (size_t k = 0; k < n; ++k) {
      const double th = (1 - t) * tp[k] + t * tq[k], d = (1 - t) * dp[k] + t * dq[k];
      ring[k] = x * (d * std::cos(th)) + y * (d * std::sin(th));
    }
    // Centred on the curve: the ring's centroid is the curve point.
    const Vec3 rc = mean(ring);
    const double sigma = pinch_scale(t, p.pinch, p.pinch_center, p.bubble);
    const Vec3 tan = h.curve.tangent(t);
    const auto rt = minimal_rotation(z, length(tan) > 0 ? tan : z, h.fallback);
    const Vec3 at = h.curve.point(t);
    for (Vec3& q : ring) q = at + rt.apply((q - rc) * sigma);
    rings.push_back(std::move(ring));
  }
  HandleResult r = build_tube(m, a, b, rings, p.triangulate);
  if (p.scherk_collins) apply_scherk_collins(m, r, p.scherk);
  return r;
}

HandleResult add_handle_bezier(Mesh& m, CornerId a0, CornerId b0, const BezierHandleParams& p) {
  const char* tool = "add-handle-bezier";
  bezier_handle_params().check(tool, p);
  check_corner(tool, m, a0, "the first corner");
  check_corner(tool, m, b0, "the second corner");
  const FaceId fa = m.face(a0), fb = m.face(b0);
  if (fa == fb)
    throw InvalidInput(std::string(tool) + ": both corners lie in face " + std::to_string(rank_of(m, fa)) +
                       "; a handle needs two different faces");
  if (m.degree(fa) != m.degree(fb))
    throw InvalidInput(std::string(tool) + ": faces " + std::to_string(rank_of(m, fa)) + " and " +
                       std::to_string(rank_of(m, fb)) + " have different degrees (" + std::to_string(m.degree(fa)) +
                       " and " + std::to_string(m.degree(fb)) + "); this handle needs equal degrees");
  const std::vector<Vec3> P = ring_positions_forward(m, a0), Q = ring_positions_backward(m, b0);
  const Vec3 c1 = centroid(m, fa), c2 = centroid(m, fb);
  Vec3 n1 = face_normal(m, fa), n2 = -face_normal(m, fb);
  bend_if_opposed(n1, n2, unit(c2 - c1), default_bend_direction(m, a0, c1, c2), p.bend_angle * M_PI / 180.0);
  std::vector<std::vector<Vec3>> rings;
  for (int i = 1; i < p.segments; ++i) {
    const double t = double(i) / p.segments;
    std::vector<Vec3> ring(P.size());
    for (size_t k = 0; k < P.size(); ++k) ring[k] = HandleCurve{P[k], Q[k], n1 * p.weight1, n2 * p.weight2}.point(t);
    rings.push_back(std::move(ring));
  }
  return build_tube(m, a0, b0, rings, false);
}

int scherk_collins_band(Mesh& m, const std::vector<FaceId>& band, int twist, const ScherkCollinsBandParams& p) {
  const int n = int(band.size());
  if (n % 2 != 0)
    throw InvalidInput("scherk-collins: the band has " + std::to_string(n) + " quads; the option needs an even number");
  HandleParams hp;
  hp.segments = p.hole_segments;
  hp.pinch = p.pinch;
  hp.pinch_center = p.pinch_center;
  hp.pinch_width = p.pinch_width;
  int made = 0;
  for (int i = p.init_skip; i < n / 2; i += p.skip + 1) {
    const FaceId f1 = band[size_t(((i + twist) % n + n) % n)];
    const FaceId f2 = band[size_t(((n - 1 - i + p.init_skip + twist) % n + n) % n)];
    if (f1 == f2 || !m.is_alive(f1) || !m.is_alive(f2)) continue;
    auto [c1, c2] = closest_corners(m, f1, f2);
    add_handle(m, c1, c2, hp);
    ++made;
  }
  return made;
}

// A band has a hole for i = init_skip, init_skip + skip + 1, .. below n/2; every
// (segment_skip + 1)-th band has them; a hole is a linear handle of hole_segments bands
// between two quads (F += 4 s_h - 2).
double scherk_collins_faces(int bands, uint32_t n, const ScherkCollinsBandParams& p) {
  const int half = int(n / 2);
  const int holes = half > p.init_skip ? (half - p.init_skip + p.skip) / (p.skip + 1) : 0;
  const int holed_bands = (bands + p.segment_skip) / (p.segment_skip + 1);
  return double(holed_bands) * holes * (4.0 * p.hole_segments - 2);
}

// ---- parameters ----------------------------------------------------------------------

namespace {

ParamSpec handle_segments() { return integer("segments", 1, 100, "bands of the handle"); }
ParamSpec pinch() { return number("pinch", -1, 10, "scale of the ring at the pinch centre"); }
ParamSpec pinch_center(double lo, double hi) {
  return number("pinch-center", lo, hi, "where along the handle the pinch is");
}
ParamSpec pinch_exponent(const char* name) { return number(name, 0.001, 10, "exponent of the pinch profile"); }
ParamSpec weight1() { return number("weight1", -100, 100, "tangent length at the first face").with_label("Weight 1"); }
ParamSpec weight2(const char* help) { return number("weight2", -100, 100, help).with_label("Weight 2"); }
ParamSpec bend_angle() {
  return number("bend-angle", 0.001, 89.999, "faces pointing away from each other: angle the ends bend by (degrees)")
      .with_label("Bend angle (degrees)");
}
// "sc-pinch" reads as "Scherk-Collins pinch" in a panel.
ParamSpec scherk(ParamSpec spec, const char* label) {
  return std::move(spec).with_label(std::string("Scherk-Collins ") + label);
}

}  // namespace

const ParamSet<ScherkCollinsBandParams>& scherk_collins_band_params() {
  using P = ScherkCollinsBandParams;
  static const auto set =
      ParamSet<P>()
          .add(&P::pinch, scherk(number("sc-pinch", -1, 10, "Scherk-Collins: pinch of the hole handles"), "pinch"))
          .add(&P::pinch_center,
               scherk(number("sc-pinch-center", 0.1, 1, "Scherk-Collins: pinch centre"), "pinch center"))
          .add(&P::pinch_width,
               scherk(number("sc-pinch-width", 0.001, 10, "Scherk-Collins: pinch width (exponent)"), "pinch width"))
          .add(&P::hole_segments,
               scherk(integer("sc-segments", 1, 100, "Scherk-Collins: segments of each hole handle"), "segments"))
          .add(&P::init_skip, scherk(integer("sc-init-skip", 0, 100, "Scherk-Collins: first quad paired"), "init skip"))
          .add(&P::skip, scherk(integer("sc-skip", 0, 100, "Scherk-Collins: quads skipped between holes"), "skip"))
          .add(&P::hole_twist,
               scherk(integer("sc-hole-twist", 0, 100, "Scherk-Collins: twist added from band to band"), "hole twist"))
          .add(&P::segment_skip,
               scherk(integer("sc-segment-skip", 0, 100, "Scherk-Collins: bands skipped between holed bands"),
                      "segment skip"));
  return set;
}

const ParamSet<HandleParams>& handle_params() {
  using P = HandleParams;
  static const auto set = ParamSet<P>()
                              .add(&P::segments, handle_segments())
                              .add(&P::pinch, pinch())
                              .add(&P::pinch_center, pinch_center(0.1, 1))
                              .add(&P::pinch_width, pinch_exponent("pinch-width"));
  return set;
}

const ParamSet<ClosestHandleParams>& closest_handle_params() {
  static const auto set = ParamSet<ClosestHandleParams>().add(&ClosestHandleParams::segments, handle_segments());
  return set;
}

const ParamSet<HermiteHandleParams>& hermite_handle_params() {
  using P = HermiteHandleParams;
  static const auto set = highgenus_detail::with_scherk_collins(
      ParamSet<P>()
          .add(&P::segments, handle_segments())
          .add(&P::weight1, weight1())
          .add(&P::weight2, weight2("tangent length at the second face (when not symmetric)"))
          .add(&P::symmetric, flag("symmetric", "use weight1 at both ends"))
          .add(&P::extra_twists, integer("extra-twists", 0, 100, "full turns of the correspondence"))
          .add(&P::pinch, pinch())
          .add(&P::pinch_center, pinch_center(0.001, 0.999))
          .add(&P::bubble, pinch_exponent("bubble"))
          .add(&P::triangulate, flag("triangulate", "triangulate the bands"))
          .add(&P::normal_twist,
               number("normal-twist", -1, 1, "turns the end directions toward or away from each other"))
          .add(&P::bend_angle, bend_angle()));
  return set;
}

const ParamSet<BezierHandleParams>& bezier_handle_params() {
  using P = BezierHandleParams;
  static const auto set = ParamSet<P>()
                              .add(&P::segments, handle_segments())
                              .add(&P::weight1, weight1())
                              .add(&P::weight2, weight2("tangent length at the second face"))
                              .add(&P::bend_angle, bend_angle());
  return set;
}

}  // namespace topmod
