#pragma once
// Expected shapes of the subdivision-family schemes, derived from the formulas of
// docs/operators.md section 4 as functions of the input's counts and histograms
// (never from a scheme's output).
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dlfl/stats.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

using Hist = std::map<uint32_t, size_t>;

struct Expected {
  long V = 0, E = 0, F = 0;
  Hist degrees, valences;
};

inline void add(Hist& h, uint32_t key, size_t n) {
  if (n) h[key] += n;
}
inline void add(Hist& h, const Hist& o) {
  for (auto [k, n] : o) add(h, k, n);
}
inline std::string text(const Hist& h) {
  std::string s = "{";
  for (auto [k, n] : h) s += " " + std::to_string(k) + ":" + std::to_string(n);
  return s + " }";
}

// compute_stats() of a mesh, remembered for the last mesh asked about (the iterated
// tests ask for the same big mesh's statistics several times).
inline const MeshStats& stats_of(const Mesh& m) {
  thread_local const Mesh* last = nullptr;
  thread_local size_t v = 0, e = 0, f = 0;
  thread_local MeshStats s;
  if (last != &m || v != m.num_vertices() || e != m.num_edges() || f != m.num_faces()) {
    s = compute_stats(m);
    last = &m;
    v = m.num_vertices(), e = m.num_edges(), f = m.num_faces();
  }
  return s;
}

// Checks validity, counts, histograms, and unchanged genus and components.
inline void expect_shape(const Mesh& in, const Mesh& out, const Expected& x, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_VALID(out);
  const MeshStats a = stats_of(in), b = compute_stats(out);
  EXPECT_EQ(long(b.vertices), x.V);
  EXPECT_EQ(long(b.edges), x.E);
  EXPECT_EQ(long(b.faces), x.F);
  EXPECT_EQ(b.genus, a.genus);
  EXPECT_EQ(b.components, a.components);
  EXPECT_EQ(b.face_degrees, x.degrees) << "got " << text(b.face_degrees) << " expected " << text(x.degrees);
  EXPECT_EQ(b.valences, x.valences) << "got " << text(b.valences) << " expected " << text(x.valences);
}

// Histogram {f(key): count} of a histogram.
inline Hist map_keys(const Hist& h, const std::function<uint32_t(uint32_t)>& f) {
  Hist r;
  for (auto [k, n] : h) add(r, f(k), n);
  return r;
}

}  // namespace topmod::testing
