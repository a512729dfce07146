#pragma once
// Internal to src/io: what the writers share.
#include <string>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod::io_detail {

// The number a writer gives each live vertex: its rank (live vertices in storage
// order, from 0). Identity without a table when no vertex slot is dead.
class VertexNumbers {
 public:
  explicit VertexNumbers(const Mesh& m);
  uint32_t operator[](VertexId v) const { return table_.empty() ? v.idx : table_[v.idx]; }

 private:
  std::vector<uint32_t> table_;
};

// What a polygon list (OBJ, OFF) cannot carry exactly: point-spheres, 2-gons,
// self-loops, multi-edges. One warning line per kind found, naming .dlfl.
struct ExactnessReport {
  size_t point_spheres = 0, two_gons = 0, self_loops = 0, multi_edges = 0;
};
ExactnessReport exactness_report(const Mesh& m);
void add_exactness_warnings(const Mesh& m, const char* format, std::vector<std::string>& warnings);

}  // namespace topmod::io_detail
