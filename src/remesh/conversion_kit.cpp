#include "remesh/conversion_kit.h"

#include <cmath>

namespace topmod::conversion_kit {

void FaceCornerGeometry::compute(const DenseMesh& d, uint32_t f) {
  const uint32_t b = d.face_begin[f], n = d.degree(f);
  poly.resize(n);
  for (uint32_t k = 0; k < n; ++k) poly[k] = d.pos[d.vt[b + k]];
  polygon_corner_normals(poly, *this);
}

Vec3 FaceCornerGeometry::mean_normal() const {
  Vec3 s;
  for (const Vec3& u : normal) s += u;
  return normal.empty() ? s : s / double(normal.size());
}

void HoneycombMask::prepare(size_t n) {
  if (n == n_) return;
  n_ = n;
  cos_.resize(n);
  sin_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const double th = 2.0 * M_PI * double(j) / double(n);
    cos_[j] = std::cos(th);
    sin_[j] = std::sin(th);
  }
}

template <class T>
void HoneycombMask::apply(const std::vector<T>& m, std::vector<T>& q) {
  const size_t n = m.size();
  q.resize(n);
  if (n == 1) {
    q[0] = m[0];
    return;
  }
  prepare(n);
  const double a = 1.0 / std::sqrt(2.0) - 0.25 + 5.0 / (4.0 * double(n));
  const double k = (1.0 - a) / (3.0 * double(n) - 5.0);
  T s{}, ca{}, sb{};
  for (size_t j = 0; j < n; ++j) {
    s += m[j];
    ca += m[j] * cos_[j];
    sb += m[j] * sin_[j];
  }
  // sum_(j != i) (3 + 2cos(th_i - th_j)) m_j = 3S + 2(cos th_i A + sin th_i B) - 5 m_i.
  for (size_t i = 0; i < n; ++i)
    q[i] = m[i] * a + (s * 3.0 + ca * (2.0 * cos_[i]) + sb * (2.0 * sin_[i]) + m[i] * -5.0) * k;
}

template void HoneycombMask::apply<Vec3>(const std::vector<Vec3>&, std::vector<Vec3>&);
template void HoneycombMask::apply<Vec2>(const std::vector<Vec2>&, std::vector<Vec2>&);

}  // namespace topmod::conversion_kit
