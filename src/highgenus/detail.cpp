#include "highgenus/detail.h"

#include <algorithm>

#include "dlfl/geometry.h"

namespace topmod::highgenus_detail {

Vec3 Rotation::apply(const Vec3& v) const { return angle == 0 ? v : rotate(v, axis, angle); }

Rotation minimal_rotation(const Vec3& from, const Vec3& to, const Vec3& fallback_axis) {
  Rotation r;
  const Vec3 a = unit(from), b = unit(to);
  const double c = std::clamp(dot(a, b), -1.0, 1.0);
  const Vec3 x = cross(a, b);
  if (length(x) > 1e-12) {
    r.axis = unit(x);
    r.angle = std::atan2(length(x), c);
    return r;
  }
  if (c > 0) return r;  // already aligned
  Vec3 ax = fallback_axis - a * dot(fallback_axis, a);
  if (length(ax) < 1e-12) {
    ax = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    ax = ax - a * dot(ax, a);
  }
  r.axis = unit(ax);
  r.angle = M_PI;
  return r;
}

uint32_t CornerMeshWriter::add_face(const std::vector<std::pair<uint32_t, uint32_t>>& corners, uint32_t material) {
  for (auto [v, e] : corners) {
    in_.corner_vertex.push_back(v);
    edge_of_corner_.push_back(e);
  }
  in_.face_offsets.push_back(uint32_t(in_.corner_vertex.size()));
  face_material_.push_back(material);
  return uint32_t(num_faces() - 1);
}

Mesh CornerMeshWriter::build() {
  const size_t nc = in_.corner_vertex.size();
  std::vector<uint32_t> first(next_edge_, Mesh::kNone);
  in_.corner_mate.assign(nc, Mesh::kNone);
  for (uint32_t c = 0; c < nc; ++c) {
    const uint32_t e = edge_of_corner_[c];
    if (e == Mesh::kNone) continue;  // a point-sphere's corner
    if (first[e] == Mesh::kNone) {
      first[e] = c;
    } else {
      if (in_.corner_mate[first[e]] != Mesh::kNone) throw BuildError("edge used by more than two corners");
      in_.corner_mate[c] = first[e];
      in_.corner_mate[first[e]] = c;
    }
  }
  if (std::any_of(face_material_.begin(), face_material_.end(), [](uint32_t m) { return m != 0; }))
    in_.face_materials = face_material_;
  return build_corner_mesh(std::move(in_), /*check=*/true);
}

}  // namespace topmod::highgenus_detail
