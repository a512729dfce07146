#include "dlfl/validate.h"

#include <cmath>
#include <string>

#include "dlfl/stats.h"

namespace topmod {

std::string ValidationReport::text() const {
  std::string s;
  for (size_t i = 0; i < problems.size() && i < 20; ++i) s += problems[i] + "\n";
  if (problems.size() > 20) s += "... and " + std::to_string(problems.size() - 20) + " more\n";
  return s;
}

namespace {
struct Checker {
  ValidationReport report;
  void fail(const std::string& s) {
    if (report.problems.size() < 1000) report.problems.push_back(s);
  }
};
std::string C(uint32_t c) { return "corner " + std::to_string(c); }
std::string F(uint32_t f) { return "face " + std::to_string(f); }
std::string V(uint32_t v) { return "vertex " + std::to_string(v); }
}  // namespace

ValidationReport validate(const Mesh& m) {
  Checker k;
  constexpr uint32_t kNone = Mesh::kNone;
  const auto& cr = m.corner_records();
  const auto& fr = m.face_records();
  const auto& vc = m.vertex_corner_records();
  const uint32_t NC = uint32_t(cr.size()), NF = uint32_t(fr.size()), NV = uint32_t(vc.size());

  if (m.positions().size() != NV) k.fail("positions do not match the vertex capacity");
  if (m.has_texcoords() && m.texcoord_records().size() != NC)
    k.fail("texture coordinates do not match the corner capacity");
  if (m.has_normals() && m.normal_records().size() != NC) k.fail("normals do not match the corner capacity");
  if (!m.face_material_records().empty() && m.face_material_records().size() != NF)
    k.fail("materials do not match the face capacity");
  if (!m.face_boundary_records().empty() && m.face_boundary_records().size() != NF)
    k.fail("boundary marks do not match the face capacity");
  if (!m.face_group_records().empty() && m.face_group_records().size() != NF)
    k.fail("face groups do not match the face capacity");
  if (!m.face_smoothing_records().empty() && m.face_smoothing_records().size() != NF)
    k.fail("smoothing groups do not match the face capacity");

  // Corners: links in range and consistent.
  size_t live_corners = 0, primaries = 0;
  for (uint32_t c = 0; c < NC; ++c) {
    const auto& r = cr[c];
    if (r.face == kNone) continue;
    ++live_corners;
    if (r.vertex >= NV || vc[r.vertex] == kNone) {
      k.fail(C(c) + " refers to a dead or missing " + V(r.vertex));
      continue;
    }
    if (r.face >= NF || fr[r.face].first == kNone) {
      k.fail(C(c) + " refers to a dead or missing " + F(r.face));
      continue;
    }
    if (r.next >= NC || cr[r.next].face == kNone || r.prev >= NC || cr[r.prev].face == kNone) {
      k.fail(C(c) + " links to a dead corner");
      continue;
    }
    if (cr[r.next].prev != c) k.fail(C(c) + ": next(c).prev != c");
    if (cr[r.prev].next != c) k.fail(C(c) + ": prev(c).next != c");
    if (cr[r.next].face != r.face) k.fail(C(c) + " and its successor lie in different faces");
    if (r.mate == kNone) {
      if (r.next != c || fr[r.face].size != 1) k.fail(C(c) + " starts no edge but is not the corner of a point-sphere");
      continue;
    }
    const uint32_t mt = r.mate & Mesh::kIndexMask;
    if (mt >= NC || cr[mt].face == kNone) {
      k.fail(C(c) + " is paired with a dead corner");
      continue;
    }
    if (mt == c) {
      k.fail(C(c) + " is paired with itself");
      continue;
    }
    if (cr[mt].mate == kNone || (cr[mt].mate & Mesh::kIndexMask) != c)
      k.fail(C(c) + ": its mate is not paired back with it");
    else if (((cr[mt].mate ^ r.mate) & Mesh::kPrimaryBit) == 0)
      k.fail(C(c) + ": exactly one side of an edge must be primary");
    if (r.mate & Mesh::kPrimaryBit) ++primaries;
    // Orientability: the two sides run in opposite directions. (The mate's own links are
    // checked on its turn; one that leaves the array is not followed here.)
    if (cr[mt].next < NC && (cr[mt].vertex != cr[r.next].vertex || cr[cr[mt].next].vertex != r.vertex))
      k.fail(C(c) + " and its mate " + C(mt) + " do not run in opposite directions");
  }
  if (!k.report.ok()) return k.report;

  // Faces: cycles close and agree with their size.
  size_t live_faces = 0;
  std::vector<uint32_t> seen_in(NC, kNone);
  for (uint32_t f = 0; f < NF; ++f) {
    if (fr[f].first == kNone) continue;
    ++live_faces;
    uint32_t c = fr[f].first, n = 0;
    if (c >= NC || cr[c].face != f) {
      k.fail(F(f) + ": its first corner is not in it");
      continue;
    }
    do {
      if (seen_in[c] != kNone) {
        k.fail(F(f) + ": its cycle does not close");
        break;
      }
      seen_in[c] = f;
      if (cr[c].face != f) {
        k.fail(F(f) + " contains " + C(c) + " that names another face");
        break;
      }
      ++n;
      c = cr[c].next;
    } while (c != fr[f].first && n <= NC);
    if (n != fr[f].size)
      k.fail(F(f) + " has " + std::to_string(n) + " corners but records " + std::to_string(fr[f].size));
  }
  for (uint32_t c = 0; c < NC; ++c)
    if (cr[c].face != kNone && seen_in[c] == kNone) k.fail(C(c) + " is in no face cycle");

  // Vertices: the corners at each vertex form exactly one cycle.
  std::vector<uint32_t> count(NV, 0);
  for (uint32_t c = 0; c < NC; ++c)
    if (cr[c].face != kNone) ++count[cr[c].vertex];
  size_t live_vertices = 0;
  for (uint32_t v = 0; v < NV; ++v) {
    if (vc[v] == kNone) {
      if (count[v]) k.fail(V(v) + " is dead but has corners");
      continue;
    }
    ++live_vertices;
    uint32_t c0 = vc[v];
    if (c0 >= NC || cr[c0].face == kNone || cr[c0].vertex != v) {
      k.fail(V(v) + ": its corner is not at it");
      continue;
    }
    if (cr[c0].mate == kNone) {
      if (count[v] != 1) k.fail(V(v) + " is a point-sphere but has other corners");
      continue;
    }
    uint32_t c = c0, n = 0;
    do {
      if (cr[c].vertex != v || cr[c].mate == kNone) {
        k.fail(V(v) + ": its rotation leaves the vertex");
        n = kNone;
        break;
      }
      ++n;
      c = cr[cr[c].prev].mate & Mesh::kIndexMask;
    } while (c != c0 && n <= count[v]);
    if (n != kNone && n != count[v])
      k.fail(V(v) + " is non-manifold: its rotation visits " + std::to_string(n) + " of its " +
             std::to_string(count[v]) + " corners");
  }

  // Free lists hold only dead slots, once each.
  auto check_free = [&](const std::vector<uint32_t>& list, uint32_t cap, auto dead, const char* what) {
    std::vector<uint8_t> mark(cap, 0);
    for (uint32_t i : list) {
      if (i >= cap || !dead(i)) {
        k.fail(std::string("free list of ") + what + " holds live or missing slot " + std::to_string(i));
        continue;
      }
      if (mark[i]++) k.fail(std::string("free list of ") + what + " holds slot " + std::to_string(i) + " twice");
    }
  };
  check_free(
      m.free_corners(), NC, [&](uint32_t i) { return cr[i].face == kNone; }, "corners");
  check_free(
      m.free_faces(), NF, [&](uint32_t i) { return fr[i].first == kNone; }, "faces");
  check_free(
      m.free_vertices(), NV, [&](uint32_t i) { return vc[i] == kNone; }, "vertices");
  if (live_corners + m.free_corners().size() != NC) k.fail("dead corner slots missing from the free list");
  if (live_faces + m.free_faces().size() != NF) k.fail("dead face slots missing from the free list");
  if (live_vertices + m.free_vertices().size() != NV) k.fail("dead vertex slots missing from the free list");

  if (live_corners != m.num_corners()) k.fail("corner count is wrong");
  if (live_faces != m.num_faces()) k.fail("face count is wrong");
  if (live_vertices != m.num_vertices()) k.fail("vertex count is wrong");
  if (primaries != m.num_edges()) k.fail("edge count is wrong");

  for (uint32_t v = 0; v < NV; ++v) {
    const Vec3& p = m.positions()[v];
    if (vc[v] != kNone && !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
      k.fail(V(v) + " has a non-finite position");
  }
  if (!k.report.ok()) return k.report;

  // Euler-Poincare per component: V - E + F = 2 - 2g with integer g >= 0.
  const auto comps = component_stats(m);
  for (size_t i = 0; i < comps.size(); ++i) {
    const long chi = comps[i].euler();
    if (chi > 2 || (chi % 2) != 0)
      k.fail("component " + std::to_string(i) + " has Euler characteristic " + std::to_string(chi) +
             ", not 2 - 2g for an integer genus g >= 0");
  }
  return k.report;
}

}  // namespace topmod
