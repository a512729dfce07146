#include "highgenus/closest_edge.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <unordered_map>

#include "dlfl/geometry.h"
#include "ops/elementary.h"

namespace topmod {

namespace {

constexpr double kNormalTolerance = 1e-5;  // "normals within 1e-5" (5.11)

// A side of a selected face: `face` its place in the selection, `edge` its edge's slot.
struct Side {
  uint32_t face, edge;
  CornerId corner;
  Vec3 mid;
};

// The tie-break of the full sorted list: the earlier face, then the earlier of the second
// faces, then the sides' places in them. Sides are numbered in selection order (face, then
// place in the face), so the places compare as the side numbers do.
struct Candidate {
  double distance;
  uint32_t fs, ft, s, t;  // s a side of face fs, t of face ft > fs
  bool operator<(const Candidate& o) const {
    if (distance != o.distance) return distance < o.distance;
    if (fs != o.fs) return fs < o.fs;
    if (ft != o.ft) return ft < o.ft;
    return s != o.s ? s < o.s : t < o.t;
  }
};

// Cells hold at most 2^21 - 1 steps per axis (the radius is kept at least the extent / 2^20).
uint64_t cell_key(int64_t x, int64_t y, int64_t z) { return (uint64_t(x) << 42) | (uint64_t(y) << 21) | uint64_t(z); }

}  // namespace

ClosestEdgeFrame closest_edge_frame(const Mesh& m, const std::vector<FaceId>& faces) {
  ClosestEdgeFrame fr;
  for (FaceId f : faces) {
    fr.centres.push_back(centroid(m, f));
    fr.centre += fr.centres.back();
  }
  fr.centre /= double(faces.size());
  return fr;
}

Vec3 side_midpoint(const Mesh& m, CornerId c) {
  return (m.position(m.vertex(c)) + m.position(m.vertex(m.next(c)))) * 0.5;
}

bool spans_joining_quad(const Mesh& m, const ClosestEdgeFrame& frame, size_t i, CornerId ca, size_t j, CornerId cb) {
  static const double cos5 = std::cos(5.0 * M_PI / 180.0);
  const Vec3 &g = frame.centre, &ci = frame.centres[i], &cj = frame.centres[j];
  // No plane when the centre and the two centroids are on a line.
  const Vec3 np = cross(ci - g, cj - g);
  const Vec3 np_unit = length(np) > 1e-12 * (1 + dot(ci - g, ci - g)) ? unit(np) : Vec3{};
  const Vec3 a0 = m.position(m.vertex(ca)), a1 = m.position(m.vertex(m.next(ca)));
  const Vec3 b0 = m.position(m.vertex(cb)), b1 = m.position(m.vertex(m.next(cb)));
  const Vec3 A0 = lerp(a0, a1, 0.25), A1 = lerp(a0, a1, 0.75), B0 = lerp(b0, b1, 0.25), B1 = lerp(b0, b1, 0.75);
  const Vec3 na = unit(cross(A1 - A0, B1 - A0)), nb = unit(cross(B1 - B0, A1 - B0));
  if (length(na) == 0 || length(nb) == 0 || dot(na, nb) <= cos5) return false;
  return !(length(np_unit) > 0 && std::fabs(dot(unit(na + nb), np_unit)) > cos5);
}

std::vector<EdgePair> closest_edge_pairs(const Mesh& m, const std::vector<FaceId>& faces, const OperatorContext& ctx) {
  const ClosestEdgeFrame frame = closest_edge_frame(m, faces);
  std::vector<Side> sides;
  double total_length = 0;
  for (size_t i = 0; i < faces.size(); ++i)
    for (CornerId c : m.face_corners(faces[i])) {
      sides.push_back({uint32_t(i), m.edge(c).idx, c, side_midpoint(m, c)});
      total_length += distance(m.position(m.vertex(c)), m.position(m.vertex(m.next(c))));
    }
  auto bounds = [&](const std::vector<uint32_t>& of, Vec3& lo, Vec3& hi) {
    lo = hi = sides[of.front()].mid;
    for (uint32_t s : of)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], sides[s].mid[k]), hi[k] = std::max(hi[k], sides[s].mid[k]);
  };
  std::vector<uint32_t> active(sides.size());
  for (uint32_t s = 0; s < active.size(); ++s) active[s] = s;
  Vec3 lo, hi;
  bounds(active, lo, hi);
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  // The first band reaches about one edge length, where most faces find their partners.
  double radius = std::max(total_length / double(sides.size()), extent / double(1 << 20));
  if (!(radius > 0)) radius = 1;
  double below = -1;  // the previous bands took every candidate up to here
  std::vector<uint8_t> taken(m.edge_capacity(), 0);
  size_t taken_sides = 0;
  std::vector<EdgePair> out;
  std::vector<std::pair<uint64_t, uint32_t>> by_cell;
  std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> cells;  // key -> range of by_cell
  std::vector<Candidate> band;
  for (;;) {
    const size_t before = active.size();
    std::erase_if(active, [&](uint32_t s) { return taken[sides[s].edge] != 0; });
    taken_sides += before - active.size();
    if (active.size() < 2) break;
    bounds(active, lo, hi);
    // Every remaining pair lies in this band once the radius exceeds the box's diagonal.
    const bool last = radius > length(hi - lo) * (1 + 1e-6);
    // A little wider than the radius, so that rounding cannot push a pair within the radius
    // two cells apart.
    const double cell = radius * 1.001;
    auto cell_of = [&](const Vec3& p, int k) { return int64_t(std::floor((p[k] - lo[k]) / cell)) + 1; };
    by_cell.clear();
    for (uint32_t s : active)
      by_cell.push_back({cell_key(cell_of(sides[s].mid, 0), cell_of(sides[s].mid, 1), cell_of(sides[s].mid, 2)), s});
    std::sort(by_cell.begin(), by_cell.end());
    cells.clear();
    for (uint32_t k = 0; k < by_cell.size();) {
      uint32_t e = k;
      while (e < by_cell.size() && by_cell[e].first == by_cell[k].first) ++e;
      cells[by_cell[k].first] = {k, e};
      k = e;
    }
    band.clear();
    const double done = double(taken_sides) / double(sides.size());
    for (size_t n = 0; n < active.size(); ++n) {
      if (n % 1024 == 0) ctx.report(0.5 * done);
      const Side& s = sides[active[n]];
      const int64_t x = cell_of(s.mid, 0), y = cell_of(s.mid, 1), z = cell_of(s.mid, 2);
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find(cell_key(x + dx, y + dy, z + dz));
            if (it == cells.end()) continue;
            for (uint32_t k = it->second.first; k < it->second.second; ++k) {
              const uint32_t t = by_cell[k].second;
              if (sides[t].face <= s.face) continue;  // each pair once, from its earlier face
              const double d = distance(s.mid, sides[t].mid);
              if (d <= below || d > radius) continue;
              if (spans_joining_quad(m, frame, s.face, s.corner, sides[t].face, sides[t].corner))
                band.push_back({d, s.face, sides[t].face, active[n], t});
            }
          }
    }
    std::sort(band.begin(), band.end());
    for (const Candidate& c : band) {
      const uint32_t ea = sides[c.s].edge, eb = sides[c.t].edge;
      if (taken[ea] || taken[eb]) continue;
      taken[ea] = taken[eb] = 1;
      out.push_back({sides[c.s].corner, sides[c.t].corner, c.distance});
    }
    if (last) break;
    below = radius;
    radius *= 2;
  }
  return out;
}

MultiFaceHandleResult join_edge_pairs(Mesh& m, const std::vector<EdgePair>& pairs, const OperatorContext& ctx) {
  MultiFaceHandleResult r;
  // A side's corner keeps starting its side while edges are inserted elsewhere, so the
  // corners of the pairs stay valid handles of the selected faces' edges.
  std::vector<EdgeId> made;
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (k % 256 == 0) ctx.report(0.5 + 0.25 * double(k) / double(pairs.size()));
    const ConnectSidesResult cs = connect_sides(m, pairs[k].a, pairs[k].b, /*check=*/true);
    for (EdgeId e : {cs.first, cs.second})
      if (e.valid()) made.push_back(e);
    ++r.connections;
  }
  // Finally remove the new edges between coplanar faces. The faces the joins leave can be
  // long (thousands of sides on a large selection), so a face's normal is computed once and
  // kept until one of its edges is deleted.
  std::vector<Vec3> normal(m.face_capacity());
  std::vector<uint8_t> known(m.face_capacity(), 0);
  auto normal_of = [&](FaceId f) {
    if (!known[f.idx]) normal[f.idx] = face_normal(m, f), known[f.idx] = 1;
    return normal[f.idx];
  };
  for (size_t k = 0; k < made.size(); ++k) {
    if (k % 256 == 0) ctx.report(0.75 + 0.25 * double(k) / double(made.size()));
    const EdgeId e = made[k];
    if (!m.is_alive(e)) continue;
    const FaceId a = m.face(m.side(e, 0)), b = m.face(m.side(e, 1));
    if (a != b && length(normal_of(a) - normal_of(b)) < kNormalTolerance) {
      m.delete_edge(e, true);
      known[a.idx] = known[b.idx] = 0;  // one of them is gone, the other has new sides
      continue;
    }
    r.edges.push_back(e);
  }
  std::set<uint32_t> out;
  for (EdgeId e : r.edges)
    for (int s = 0; s < 2; ++s) {
      const FaceId f = m.face(m.side(e, s));
      if (m.degree(f) == 4 && out.insert(f.idx).second) r.faces.push_back(f);
    }
  return r;
}

}  // namespace topmod
