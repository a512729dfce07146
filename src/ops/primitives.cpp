#include "ops/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"

namespace topmod {

namespace {

const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

Mesh from_lists(const std::vector<Vec3>& positions, const std::vector<std::vector<uint32_t>>& faces) {
  PolygonMeshInput in;
  in.positions = positions;
  for (const auto& f : faces) in.add_face(f.begin(), f.end());
  return build_polygon_mesh(in);
}

// For each face slot, the face's rank among live faces (what the dual's vertex is numbered).
std::vector<uint32_t> face_ranks(const Mesh& m) {
  std::vector<uint32_t> rank(m.face_capacity(), Mesh::kNone);
  uint32_t r = 0;
  for (FaceId f : m.faces()) rank[f.idx] = r++;
  return rank;
}

// The dual of a closed mesh without repeated vertices in a face, built directly from
// the face-around-vertex cycles (the "fast" dual of docs/operators.md section 0.5):
// a vertex at each face centroid, pushed onto the unit sphere, and a face per vertex.
// next_around_vertex turns counter-clockwise seen from outside, so walking it lists
// the faces around a vertex counter-clockwise, which keeps the dual outward.
Mesh dual_on_unit_sphere(const Mesh& m) {
  std::vector<uint32_t> rank = face_ranks(m);
  PolygonMeshInput in;
  in.positions.reserve(m.num_faces());
  for (FaceId f : m.faces()) in.positions.push_back(unit(centroid(m, f)));
  std::vector<uint32_t> ring;
  for (VertexId v : m.vertices()) {
    ring.clear();
    for (CornerId c : m.vertex_corners(v)) ring.push_back(rank[m.face(c).idx]);
    in.add_face(ring.begin(), ring.end());
  }
  return build_polygon_mesh(in);
}

// Cuts every edge at its thirds and every vertex off (the truncation that makes the
// soccer ball of the icosahedron). Each side c (vertex(c) -> vertex(next c)) gives the
// new vertex one third of the way along it; a face of n corners becomes a 2n-gon and
// a vertex of valence d a d-gon.
//
//        v                      *--*            (a valence-5 vertex becomes a pentagon,
//      / | \        ->        /      \           a triangle a hexagon)
//     /  |  \               *        *
Mesh truncate_at_thirds(const Mesh& m) {
  std::vector<uint32_t> id(m.corner_capacity(), Mesh::kNone);
  PolygonMeshInput in;
  for (CornerId c : m.corners()) {
    id[c.idx] = uint32_t(in.positions.size());
    const Vec3 p = m.position(m.vertex(c)), q = m.position(m.vertex(m.next(c)));
    in.positions.push_back(p + (q - p) / 3.0);
  }
  std::vector<uint32_t> poly;
  for (VertexId v : m.vertices()) {
    poly.clear();
    for (CornerId c : m.vertex_corners(v)) poly.push_back(id[c.idx]);
    in.add_face(poly.begin(), poly.end());
  }
  for (FaceId f : m.faces()) {
    poly.clear();
    for (CornerId c : m.face_corners(f)) {
      poly.push_back(id[c.idx]);
      poly.push_back(id[m.mate(c).idx]);
    }
    in.add_face(poly.begin(), poly.end());
  }
  return build_polygon_mesh(in);
}

const std::vector<Vec3>& cube_positions() {
  static const std::vector<Vec3> p{{1, 1, 1},  {1, 1, -1},  {-1, 1, -1},  {-1, 1, 1},
                                   {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}};
  return p;
}
const std::vector<std::vector<uint32_t>>& cube_faces() {
  static const std::vector<std::vector<uint32_t>> f{{0, 1, 2, 3}, {4, 5, 1, 0}, {5, 6, 2, 1},
                                                    {6, 7, 3, 2}, {7, 4, 0, 3}, {7, 6, 5, 4}};
  return f;
}

}  // namespace

// ---- the Platonic solids ----------------------------------------------------------------

Mesh make_point_sphere(const Vec3& position) {
  Mesh m;
  m.create_vertex(position);
  return m;
}

Mesh make_tetrahedron() {
  return from_lists({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
}

Mesh make_cube() { return from_lists(cube_positions(), cube_faces()); }

Mesh make_octahedron() {
  return from_lists({{0, 1, 0}, {1, 0, 0}, {0, 0, -1}, {-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                    {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 5}, {1, 5, 2}, {2, 5, 3}, {3, 5, 4}});
}

Mesh make_dodecahedron() {
  const double a = 1.0 / kPhi, b = kPhi;
  std::vector<Vec3> p = cube_positions();
  p.insert(p.end(), {{0, a, b},
                     {0, -a, b},
                     {0, a, -b},
                     {0, -a, -b},
                     {a, b, 0},
                     {-a, b, 0},
                     {a, -b, 0},
                     {-a, -b, 0},
                     {b, 0, a},
                     {b, 0, -a},
                     {-b, 0, a},
                     {-b, 0, -a}});
  return from_lists(p, {{0, 8, 9, 4, 16},
                        {0, 12, 13, 3, 8},
                        {0, 16, 17, 1, 12},
                        {1, 10, 2, 13, 12},
                        {1, 17, 5, 11, 10},
                        {2, 10, 11, 6, 19},
                        {2, 19, 18, 3, 13},
                        {3, 18, 7, 9, 8},
                        {4, 9, 7, 15, 14},
                        {4, 14, 5, 17, 16},
                        {5, 14, 15, 6, 11},
                        {6, 15, 7, 18, 19}});
}

Mesh make_icosahedron() {
  const double b = kPhi;
  return from_lists({{0, 1, b},
                     {0, -1, b},
                     {0, 1, -b},
                     {0, -1, -b},
                     {1, b, 0},
                     {-1, b, 0},
                     {1, -b, 0},
                     {-1, -b, 0},
                     {b, 0, 1},
                     {b, 0, -1},
                     {-b, 0, 1},
                     {-b, 0, -1}},
                    {{0, 1, 8},  {0, 4, 5},  {0, 5, 10}, {0, 8, 4},   {0, 10, 1}, {1, 6, 8},  {1, 7, 6},
                     {1, 10, 7}, {2, 3, 11}, {2, 4, 9},  {2, 5, 4},   {2, 9, 3},  {2, 11, 5}, {3, 6, 7},
                     {3, 7, 11}, {3, 9, 6},  {4, 8, 9},  {5, 11, 10}, {6, 9, 8},  {7, 10, 11}});
}

Mesh make_soccer_ball() { return truncate_at_thirds(make_icosahedron()); }

// ---- spherical cube ------------------------------------------------------------------------

// Every side of the cube gets an n x n grid. Grid points are named by integer lattice
// coordinates in 0..n on each axis, so the points a side shares with its neighbours
// (its border) are found by name and the result is one closed mesh. A lattice point
// q in [-1,1]^3 goes to unit(tan(q pi/4)) (componentwise): the equal-angle cube map,
// whose quads are more even than those of a plain central projection.
Mesh make_spherical_cube(const SphericalCubeParams& params) {
  spherical_cube_params().check("spherical-cube", params);
  const int n = params.n;
  using Lattice = std::array<int, 3>;
  std::map<Lattice, uint32_t> index;
  PolygonMeshInput in;
  auto vertex = [&](const Lattice& l) {
    auto [it, added] = index.try_emplace(l, uint32_t(in.positions.size()));
    if (added) {
      Vec3 q;
      for (int a = 0; a < 3; ++a) q[a] = std::tan((2.0 * l[a] / n - 1.0) * M_PI / 4.0);
      in.positions.push_back(unit(q));
    }
    return it->second;
  };
  auto corner_lattice = [&](uint32_t v) {
    const Vec3& p = cube_positions()[v];
    return Lattice{p.x > 0 ? 1 : 0, p.y > 0 ? 1 : 0, p.z > 0 ? 1 : 0};
  };
  // The cube's corners first, in the cube's order.
  for (uint32_t v = 0; v < 8; ++v) {
    Lattice l = corner_lattice(v);
    for (int& x : l) x *= n;
    vertex(l);
  }
  for (const auto& face : cube_faces()) {
    const Lattice A = corner_lattice(face[0]), B = corner_lattice(face[1]), C = corner_lattice(face[2]),
                  D = corner_lattice(face[3]);
    // Bilinear in the side's corners: s runs A -> B, t runs A -> D, so the grid's quads
    // turn the same way as the side.
    auto at = [&](int s, int t) {
      Lattice l;
      for (int a = 0; a < 3; ++a)
        l[a] = (A[a] * (n - s) * (n - t) + B[a] * s * (n - t) + C[a] * s * t + D[a] * (n - s) * t) / n;
      return vertex(l);
    };
    for (int t = 0; t < n; ++t)
      for (int s = 0; s < n; ++s) in.add_face({at(s, t), at(s + 1, t), at(s + 1, t + 1), at(s, t + 1)});
  }
  return build_polygon_mesh(in);
}

// ---- geodesic dome (Goldberg-Coxeter construction) ----------------------------------------

namespace {

// The class (h, k) within its declared ranges, and not (0, 0).
void check_geodesic_class(const std::string& op, const GeodesicParams& p) {
  geodesic_params().check(op, p);
  if (p.h + p.k < 1) throw InvalidInput(op + ": h=0, k=0 is invalid: h + k must be at least 1");
}

}  // namespace

// Each face (A, B, C) of the icosahedron is laid on the triangular lattice with A at
// the origin, B at the lattice point (h, k) and C at (h, k) turned by 60 degrees
// (Coxeter 1971, "Virus macromolecules and geodesic domes"). Lattice points use
// Eisenstein coordinates (i, j) = i e1 + j e2 with e2 = e1 turned by 60 degrees, in
// which a turn by 60 degrees is (i, j) -> (-j, i + j) and the area form is i1 j2 - j1 i2.
// A lattice point's barycentric coordinates in (A, B, C) are integers over
// T = h^2 + hk + k^2, which names every point exactly: a point on an edge of the
// icosahedron has the same name from both of its faces.
//
// Each face takes the small lattice triangles whose centroid lies inside it; a triangle
// whose centroid lies on an edge (class (h, h)) goes to the face that runs along that
// edge from its lower-numbered vertex. A corner of such a triangle may lie beyond an
// edge: it is renamed in the neighbouring face, unfolded flat beside this one (its
// third vertex D = A + B - C when the edge is AB).
Mesh make_geodesic_dome(const GeodesicParams& params) {
  check_geodesic_class("geodesic-dome", params);
  const long h = params.h, k = params.k;
  const long T = h * h + h * k + k * k;

  Mesh ico = make_icosahedron();
  std::vector<Vec3> ico_pos;
  for (VertexId v : ico.vertices()) ico_pos.push_back(unit(ico.position(v)));

  struct Lat {
    long i, j;
  };
  auto area = [](Lat a, Lat b) { return a.i * b.j - a.j * b.i; };
  const Lat LB{h, k}, LC{-k, h + k};

  // A point's name: up to three (icosahedron vertex, numerator) pairs with a positive
  // numerator, sorted by vertex; unused slots hold (-1, 0).
  using Name = std::array<long, 6>;
  std::map<Name, uint32_t> index;
  PolygonMeshInput in;
  in.positions.reserve(size_t(10 * T + 2));

  auto vertex_of = [&](std::array<std::pair<long, long>, 3> terms) {
    std::sort(terms.begin(), terms.end());
    Name name{-1, 0, -1, 0, -1, 0};
    int n = 0;
    Vec3 p;
    for (const auto& [vtx, num] : terms) {
      if (num < 0) throw std::logic_error("geodesic-dome: a lattice point fell outside its unfolded neighbour");
      if (num == 0) continue;
      name[2 * n] = vtx;
      name[2 * n + 1] = num;
      ++n;
      p += ico_pos[size_t(vtx)] * double(num);
    }
    auto [it, added] = index.try_emplace(name, uint32_t(in.positions.size()));
    if (added) in.positions.push_back(unit(p));
    return it->second;
  };

  long lo_i = std::min({0L, h, -k}) - 1, hi_i = std::max({0L, h, -k}) + 1;
  long lo_j = std::min({0L, k, h + k}) - 1, hi_j = std::max({0L, k, h + k}) + 1;

  for (FaceId f : ico.faces()) {
    const CornerId cA = ico.first_corner(f), cB = ico.next(cA), cC = ico.next(cB);
    const long A = ico.vertex(cA).idx, B = ico.vertex(cB).idx, C = ico.vertex(cC).idx;
    // The third vertex of the neighbour across each edge: the mate's face is (B, A, D).
    auto across = [&](CornerId c) { return long(ico.vertex(ico.next(ico.next(ico.mate(c)))).idx); };
    const long D_ab = across(cA), D_bc = across(cB), D_ca = across(cC);

    // Barycentric numerators (over T) of a lattice point in (A, B, C).
    struct Bary {
      long a, b, c;
    };
    auto bary = [&](Lat p) {
      long nb = area(p, LC), nc = area(LB, p);
      return Bary{T - nb - nc, nb, nc};
    };
    auto vertex_at = [&](Lat p) {
      const Bary w = bary(p);
      // Beyond an edge: rewrite C (or A, or B) through the unfolded neighbour's D.
      if (w.c < 0) return vertex_of({{{A, w.a + w.c}, {B, w.b + w.c}, {D_ab, -w.c}}});
      if (w.a < 0) return vertex_of({{{B, w.b + w.a}, {C, w.c + w.a}, {D_bc, -w.a}}});
      if (w.b < 0) return vertex_of({{{C, w.c + w.b}, {A, w.a + w.b}, {D_ca, -w.b}}});
      return vertex_of({{{A, w.a}, {B, w.b}, {C, w.c}}});
    };
    auto take = [&](Lat p0, Lat p1, Lat p2) {
      const Bary w0 = bary(p0), w1 = bary(p1), w2 = bary(p2);
      const long sa = w0.a + w1.a + w2.a, sb = w0.b + w1.b + w2.b, sc = w0.c + w1.c + w2.c;
      bool mine = sa > 0 && sb > 0 && sc > 0;
      if (sc == 0 && sa > 0 && sb > 0) mine = A < B;
      if (sa == 0 && sb > 0 && sc > 0) mine = B < C;
      if (sb == 0 && sc > 0 && sa > 0) mine = C < A;
      if (mine) in.add_face({vertex_at(p0), vertex_at(p1), vertex_at(p2)});
    };
    for (long j = lo_j; j <= hi_j; ++j)
      for (long i = lo_i; i <= hi_i; ++i) {
        take({i, j}, {i + 1, j}, {i, j + 1});          // pointing up
        take({i + 1, j}, {i + 1, j + 1}, {i, j + 1});  // pointing down
      }
  }
  return build_polygon_mesh(in);
}

Mesh make_buckminsterfullerene(const GeodesicParams& params) {
  check_geodesic_class("buckminsterfullerene", params);
  return dual_on_unit_sphere(make_geodesic_dome(params));
}

// ---- torus ----------------------------------------------------------------------------------

// docs/operators.md section 5.1: S cross-sections of m vertices around a core circle,
// consecutive sections bridged by quads, the last one closed onto the first after
// k steps of partial twist.
//
//   section i    section i+1          v(i, j+1) ---- v(i+1, j+1)
//      |             |                    |              |
//      *-------------*          quad:     |              |
//      |             |                 v(i, j) ------ v(i+1, j)
Mesh make_torus(const TorusParams& p) {
  torus_params().check("torus", p);
  // The declared range of the partial twist is that of the largest cross-section.
  check_param_range("torus", "partial-twists", p.partial_twists, 0, p.section_vertices - 1, ParamType::Int);
  const int S = p.segments, m = p.section_vertices, kp = p.partial_twists;
  const double rho = p.rotation_degrees * M_PI / 180.0;

  // The rotation about x of the section, written as section 5.1 does (y' = y cos + z sin).
  auto turn_x = [](Vec3 v, double a) {
    return Vec3{v.x, v.y * std::cos(a) + v.z * std::sin(a), -v.y * std::sin(a) + v.z * std::cos(a)};
  };
  PolygonMeshInput in;
  in.positions.reserve(size_t(S) * m);
  for (int i = 0; i < S; ++i) {
    const double psi = (p.twists + double(kp) / m) * 2.0 * M_PI * i / S;
    const double theta = 2.0 * M_PI * i / S;
    for (int j = 0; j < m; ++j) {
      const double phi = 2.0 * M_PI * j / m;
      Vec3 v{0, p.section_radius * std::cos(phi), p.section_radius * std::sin(phi)};
      v = turn_x(turn_x(v, rho), psi);
      v.z += p.radius;
      in.positions.push_back(
          {v.x * std::cos(theta) - v.z * std::sin(theta), v.y, v.x * std::sin(theta) + v.z * std::cos(theta)});
    }
  }
  auto id = [&](int i, int j) { return uint32_t(i * m + ((j % m) + m) % m); };
  // Bridge k of section i with i+1 is the quad (a_k, a_k+1, b_k+1, b_k), a_k = v(i, -k)
  // walking section i's back face, b_k = v(i+1, -k); the closing bridge starts section
  // S-1 at v(S-1, kp) so that the partial twist closes up.
  for (int i = 0; i < S; ++i) {
    const int next = (i + 1) % S, shift = i == S - 1 ? kp : 0;
    for (int k = 0; k < m; ++k) {
      const uint32_t a0 = id(i, shift - k), a1 = id(i, shift - k - 1), b1 = id(next, -k - 1), b0 = id(next, -k);
      if (p.triangulate) {
        // bridge-tri: the diagonal a_k+1 -- b_k.
        in.add_face({a0, a1, b0});
        in.add_face({a1, b1, b0});
      } else {
        in.add_face({a0, a1, b1, b0});
      }
    }
  }
  return build_polygon_mesh(in);
}

// ---- parameters ---------------------------------------------------------------------------------

const ParamSet<SphericalCubeParams>& spherical_cube_params() {
  static const auto set = ParamSet<SphericalCubeParams>().add(
      &SphericalCubeParams::n,
      integer("n", 1, 64, "quads along each side of a cube face").with_label("Quads per side"));
  return set;
}

const ParamSet<GeodesicParams>& geodesic_params() {
  static const auto set =
      ParamSet<GeodesicParams>()
          .add(&GeodesicParams::h,
               integer("h", 0, 32, "Goldberg-Coxeter class: first lattice step").with_label("Class h"))
          .add(&GeodesicParams::k,
               integer("k", 0, 32, "Goldberg-Coxeter class: second lattice step (h + k >= 1)").with_label("Class k"));
  return set;
}

const ParamSet<TorusParams>& torus_params() {
  static const auto set =
      ParamSet<TorusParams>()
          .add(&TorusParams::segments, integer("segments", 3, 100, "number of cross-sections around the core circle"))
          .add(&TorusParams::radius, number("radius", 0.01, 10, "radius of the core circle"))
          .add(&TorusParams::section_vertices,
               integer("cross-section-vertices", 3, 64, "vertices of each cross-section")
                   .with_label("Cross-section vertices"))
          .add(&TorusParams::section_radius,
               number("cross-section-radius", 0.1, 5, "radius of the cross-section").with_label("Cross-section radius"))
          .add(&TorusParams::rotation_degrees, number("rotation", 0, 360, "rotation of the cross-section, in degrees")
                                                   .with_label("Rotation (degrees)")
                                                   .with_soft_range(0, 360, 1))
          .add(&TorusParams::twists,
               integer("twists", 0, 10, "full twists of the cross-section around the core circle"))
          .add(&TorusParams::partial_twists,
               integer("partial-twists", 0, 63, "extra twist in steps of 1/m turn (0..cross-section-vertices - 1)"))
          .add(&TorusParams::triangulate, flag("triangulate", "split every quad into two triangles"));
  return set;
}

// ---- registry entries ------------------------------------------------------------------------

namespace {

// A primitive's entry: `faces` is its face count from the parsed values (the counts above).
void add_primitive(Registry& reg, OperatorName name, std::string desc, std::vector<ParamSpec> params,
                   std::function<Mesh(const ParamValues&)> make, std::function<double(const ParamValues&)> faces,
                   std::vector<std::string> aliases = {}, bool menu_twin = false) {
  OperatorSpec s = operator_spec("Primitives", std::move(name), std::move(desc), std::move(params), {});
  s.creates_mesh = true;
  s.aliases = std::move(aliases);
  s.menu_twin = menu_twin;
  s.run = [make = std::move(make)](Mesh& m, const ParamValues& v, const OperatorContext&) {
    m = make(v);
    OperatorResult r;
    r.message = std::to_string(m.num_vertices()) + " vertices, " + std::to_string(m.num_edges()) + " edges, " +
                std::to_string(m.num_faces()) + " faces";
    return r;
  };
  s.estimate_faces = [faces = std::move(faces)](const Mesh&, const ParamValues& v) { return faces(v); };
  reg.add(std::move(s));
}

// A primitive without parameters, of `faces` faces.
void add_solid(Registry& reg, OperatorName name, std::string desc, Mesh (*make)(), double faces,
               std::vector<std::string> aliases = {}) {
  add_primitive(
      reg, std::move(name), std::move(desc), {}, [make](const ParamValues&) { return make(); },
      [faces](const ParamValues&) { return faces; }, std::move(aliases));
}

// T = h^2 + hk + k^2 of the Goldberg-Coxeter class.
double lattice_triangles(const ParamValues& v) {
  const GeodesicParams p = geodesic_params().read(v);
  return double(p.h) * p.h + double(p.h) * p.k + double(p.k) * p.k;
}

}  // namespace

void register_primitive_operators(Registry& reg) {
  add_primitive(
      reg, {"point-sphere", "Point Sphere"}, "A lone vertex (a point-sphere) at x, y, z",
      {number("x", -1e300, 1e300, "x coordinate").with_default("0"),
       number("y", -1e300, 1e300, "y coordinate").with_default("0"),
       number("z", -1e300, 1e300, "z coordinate").with_default("0")},
      [](const ParamValues& v) {
        return make_point_sphere({v.get_double("x"), v.get_double("y"), v.get_double("z")});
      },
      [](const ParamValues&) { return 1.0; });
  add_solid(reg, {"tetrahedron", "Tetrahedron"}, "Regular tetrahedron inscribed in the cube (4/6/4)", make_tetrahedron,
            4);
  add_solid(reg, {"cube", "Cube"}, "Cube with corners at +-1 (8/12/6)", make_cube, 6);
  add_solid(reg, {"octahedron", "Octahedron"}, "Regular octahedron on the unit sphere (6/12/8)", make_octahedron, 8);
  add_solid(reg, {"dodecahedron", "Dodecahedron"}, "Regular dodecahedron around the cube (20/30/12)", make_dodecahedron,
            12);
  add_solid(reg, {"icosahedron", "Icosahedron"}, "Regular icosahedron of edge length 2 (12/30/20)", make_icosahedron,
            20);
  add_solid(reg, {"soccer-ball", "Soccer Ball"}, "Truncated icosahedron: 12 pentagons, 20 hexagons (60/90/32)",
            make_soccer_ball, 32, {"truncated-icosahedron"});
  add_primitive(
      reg, {"spherical-cube", "Spherical Cube"}, "Cube of n x n quads a side on the unit sphere (n=4: 98/192/96)",
      spherical_cube_params().specs(),
      [](const ParamValues& v) { return make_spherical_cube(spherical_cube_params().read(v)); },
      [](const ParamValues& v) {
        const double n = spherical_cube_params().read(v).n;
        return 6 * n * n;
      });
  add_primitive(
      reg, {"geodesic-dome", "Geodesic Dome"}, "Geodesic sphere of class (h,k) on the icosahedron ((3,3): 272/810/540)",
      geodesic_params().specs(), [](const ParamValues& v) { return make_geodesic_dome(geodesic_params().read(v)); },
      [](const ParamValues& v) { return 20 * lattice_triangles(v); });
  add_primitive(
      reg, {"buckminsterfullerene", "Buckminsterfullerene"},
      "Dual of the geodesic dome: 12 pentagons and 10T-10 hexagons ((3,3): 540/810/272)", geodesic_params().specs(),
      [](const ParamValues& v) { return make_buckminsterfullerene(geodesic_params().read(v)); },
      [](const ParamValues& v) { return 10 * lattice_triangles(v) + 2; }, {"buckyball"});
  // File > New offers create-torus's panel for both.
  add_primitive(
      reg, {"torus", "Plain Torus"}, "Torus of segments x cross-section-vertices quads, genus 1 (8 x 8: 64/128/64)",
      torus_params().specs(), [](const ParamValues& v) { return make_torus(torus_params().read(v)); },
      [](const ParamValues& v) {
        const TorusParams p = torus_params().read(v);
        return double(p.segments) * p.section_vertices * (p.triangulate ? 2 : 1);
      },
      {}, /*menu_twin=*/true);
}

}  // namespace topmod
