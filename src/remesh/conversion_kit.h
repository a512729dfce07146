#pragma once
// Per-face geometry shared by the conversion, preservation and miscellaneous schemes
// (conversion.h, preservation.h, misc_schemes.h), which read their input through the
// dense view of remesh/dense_mesh.h and write their output with its Output.
#include <cstdint>
#include <vector>

#include "dlfl/geometry.h"
#include "remesh/dense_mesh.h"

namespace topmod::conversion_kit {

// The corner normals of one face of the input (docs/operators.md 0.3, computed by the
// core's polygon_corner_normals): normal, concave and winged per corner, in face order,
// with reused buffers instead of one allocation per corner.
struct FaceCornerGeometry : PolygonCornerNormals {
  std::vector<Vec3> poly;  // scratch: the face's positions
  void compute(const DenseMesh& d, uint32_t f);
  // Unnormalised mean of the corner normals (the "mean of stored corner normals").
  Vec3 mean_normal() const;
};

// Honeycomb / corner-cutting mask applied to points m_0..m_(n-1) of one face:
// q_i = a m_i + sum_(j != i) (1-a)(3 + 2cos(2pi(i-j)/n))/(3n-5) m_j with
// a = 1/sqrt(2) - 1/4 + 5/(4n) (docs/operators.md 4.8). Evaluated in O(n) through
// the two discrete Fourier sums of m, with the cosines and sines of the last degree
// kept for the next face; n = 1 gives q_0 = m_0.
class HoneycombMask {
 public:
  template <class T>
  void apply(const std::vector<T>& m, std::vector<T>& q);

 private:
  void prepare(size_t n);
  size_t n_ = 0;
  std::vector<double> cos_, sin_;
};

}  // namespace topmod::conversion_kit
