#include "mesh_generator.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <unordered_map>

#include "dlfl/errors.h"

namespace topmod::bench {

namespace {

// The lattice points on the surface of the cube [0,n]^3, numbered slice by slice
// along z: the bottom and top slices are full (n+1)^2 grids, every slice between
// is the ring of 4n points on the square's border. Closed form, so no map is needed
// even for tens of millions of points.
class CubeLattice {
 public:
  explicit CubeLattice(uint32_t n) : n_(n) {}

  uint32_t count() const { return 2 * full() + (n_ - 1) * 4 * n_; }

  uint32_t id(uint32_t i, uint32_t j, uint32_t k) const {
    if (k == 0) return i * (n_ + 1) + j;
    if (k == n_) return full() + (n_ - 1) * 4 * n_ + i * (n_ + 1) + j;
    return full() + (k - 1) * 4 * n_ + ring(i, j);
  }

 private:
  uint32_t full() const { return (n_ + 1) * (n_ + 1); }
  // Position of a border point on the square [0,n]^2, walking its four sides in turn.
  uint32_t ring(uint32_t i, uint32_t j) const {
    if (j == 0 && i < n_) return i;
    if (i == n_ && j < n_) return n_ + j;
    if (j == n_ && i > 0) return 2 * n_ + (n_ - i);
    return 3 * n_ + (n_ - j);  // i == 0, j > 0
  }
  uint32_t n_;
};

int parse_int(const std::string& spec, size_t at, int lo, int hi) {
  int value = 0;
  const char* b = spec.data() + at;
  const char* e = spec.data() + spec.size();
  auto [p, ec] = std::from_chars(b, e, value);
  if (ec != std::errc() || p != e || b == e || value < lo || value > hi)
    throw InvalidInput("mesh spec '" + spec + "': the number must be an integer in " + std::to_string(lo) + ".." +
                       std::to_string(hi));
  return value;
}

}  // namespace

PolygonMeshInput cube_grid(int n_in) {
  if (n_in < 1 || n_in > 8192) throw InvalidInput("cube_grid: n = " + std::to_string(n_in) + " is outside 1..8192");
  const uint32_t n = uint32_t(n_in);
  const CubeLattice lattice(n);
  PolygonMeshInput m;
  m.positions.resize(lattice.count());
  const double scale = 2.0 / n;
  auto coord = [&](uint32_t x) { return scale * x - 1.0; };

  const size_t F = size_t(6) * n * n;
  m.face_vertices.reserve(4 * F);
  m.face_offsets.reserve(F + 1);
  // One side per (axis, end): the side's own axes (u, w) are chosen so that u x w
  // points out of the cube, which makes (p,q) (p+1,q) (p+1,q+1) (p,q+1) counter-clockwise.
  for (int axis = 0; axis < 3; ++axis) {
    for (uint32_t end : {n, 0u}) {
      int u = (axis + 1) % 3, w = (axis + 2) % 3;
      if (end == 0) std::swap(u, w);
      auto vertex = [&](uint32_t p, uint32_t q) {
        uint32_t c[3];
        c[axis] = end;
        c[u] = p;
        c[w] = q;
        const uint32_t id = lattice.id(c[0], c[1], c[2]);
        m.positions[id] = Vec3(coord(c[0]), coord(c[1]), coord(c[2]));
        return id;
      };
      for (uint32_t p = 0; p < n; ++p)
        for (uint32_t q = 0; q < n; ++q)
          m.add_face({vertex(p, q), vertex(p + 1, q), vertex(p + 1, q + 1), vertex(p, q + 1)});
    }
  }
  return m;
}

PolygonMeshInput icosphere(int levels) {
  if (levels < 0 || levels > 10)
    throw InvalidInput("icosphere: levels = " + std::to_string(levels) + " is outside 0..10");
  // The icosahedron: (0, +-1, +-phi) and its cyclic permutations.
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> pos;
  for (int axis = 0; axis < 3; ++axis)
    for (double a : {-1.0, 1.0})
      for (double b : {-phi, phi}) {
        Vec3 p;
        p[(axis + 1) % 3] = a;
        p[(axis + 2) % 3] = b;
        pos.push_back(unit(p));
      }
  // The 20 faces are the triples of mutually adjacent vertices (edge length 2 before
  // projection), wound outward.
  std::vector<std::array<uint32_t, 3>> tris;
  const double edge2 = 4.0 / (1.0 + phi * phi);  // squared edge length on the unit sphere
  auto adjacent = [&](uint32_t a, uint32_t b) {
    return std::abs(dot(pos[a] - pos[b], pos[a] - pos[b]) - edge2) < 1e-9;
  };
  for (uint32_t a = 0; a < 12; ++a)
    for (uint32_t b = a + 1; b < 12; ++b)
      for (uint32_t c = b + 1; c < 12; ++c) {
        if (!adjacent(a, b) || !adjacent(b, c) || !adjacent(a, c)) continue;
        if (dot(cross(pos[b] - pos[a], pos[c] - pos[a]), pos[a]) > 0)
          tris.push_back({a, b, c});
        else
          tris.push_back({a, c, b});
      }
  for (int l = 0; l < levels; ++l) {
    std::unordered_map<uint64_t, uint32_t> midpoint;
    midpoint.reserve(tris.size() * 3 / 2);
    auto mid = [&](uint32_t a, uint32_t b) {
      const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      auto [it, fresh] = midpoint.try_emplace(key, uint32_t(pos.size()));
      if (fresh) pos.push_back(unit(pos[a] + pos[b]));
      return it->second;
    };
    std::vector<std::array<uint32_t, 3>> finer;
    finer.reserve(tris.size() * 4);
    for (const auto& t : tris) {
      const uint32_t ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({ab, t[1], bc});
      finer.push_back({ca, bc, t[2]});
      finer.push_back({ab, bc, ca});
    }
    tris.swap(finer);
  }
  PolygonMeshInput m;
  m.positions = std::move(pos);
  m.face_vertices.reserve(3 * tris.size());
  m.face_offsets.reserve(tris.size() + 1);
  for (const auto& t : tris) m.add_face({t[0], t[1], t[2]});
  return m;
}

PolygonMeshInput generate_mesh(const std::string& spec) {
  if (spec == "cube") return cube_grid(1);
  if (spec.rfind("cube:", 0) == 0) return cube_grid(parse_int(spec, 5, 1, 8192));
  if (spec == "ico") return icosphere(0);
  if (spec.rfind("ico:", 0) == 0) return icosphere(parse_int(spec, 4, 0, 10));
  throw InvalidInput("unknown mesh spec '" + spec + "': expected cube, cube:N, ico or ico:L");
}

}  // namespace topmod::bench
