#include "highgenus/torus.h"

#include <cmath>
#include <string>

#include "dlfl/errors.h"
#include "highgenus/detail.h"
#include "ops/elementary.h"

namespace topmod {

const ParamSet<CreateTorusParams>& create_torus_params() {
  using P = CreateTorusParams;
  static const auto set = highgenus_detail::with_scherk_collins(
      ParamSet<P>()
          .add(&P::segments, integer("segments", 3, 100, "cross-sections round the core circle"))
          .add(&P::radius, number("radius", 0.01, 10, "radius of the core circle"))
          .add(&P::section_vertices, integer("section-vertices", 3, 64, "vertices of each cross-section"))
          .add(&P::section_radius, number("section-radius", 0.1, 5, "radius of the cross-section"))
          .add(&P::rotation_degrees,
               number("rotation", 0, 360, "rotation of the cross-section (degrees)").with_label("Rotation (degrees)"))
          .add(&P::twists, integer("twists", 0, 10, "full twists"))
          .add(&P::partial_twists, integer("partial-twists", 0, 63, "partial twists in steps of 1/m turn (0..m-1)"))
          .add(&P::triangulate, flag("triangulate", "split every quad into two triangles")));
  return set;
}

CreateTorusResult create_torus(const CreateTorusParams& p) {
  const char* tool = "create-torus";
  create_torus_params().check(tool, p);
  // 0..63 is the declared range; a torus of m sections takes 0..m-1.
  check_param_range(tool, "partial-twists", p.partial_twists, 0, p.section_vertices - 1, ParamType::Int);
  if (p.scherk_collins) {
    if (p.triangulate) throw InvalidInput("create-torus: triangulate and scherk-collins exclude each other");
    if (p.section_vertices % 2 != 0)
      throw InvalidInput("create-torus: scherk-collins needs an even number of section vertices (got " +
                         std::to_string(p.section_vertices) + ")");
  }
  const int S = p.segments, m = p.section_vertices, k = p.partial_twists;
  const double rho = p.rotation_degrees * M_PI / 180.0;
  CreateTorusResult r;
  Mesh& mesh = r.mesh;
  std::vector<SheetResult> sheets;
  for (int i = 0; i < S; ++i) {
    const double psi = (p.twists + double(k) / m) * 2 * M_PI * i / S;
    const double theta = 2 * M_PI * i / S;
    std::vector<Vec3> pts;
    for (int j = 0; j < m; ++j) {
      const double phi = 2 * M_PI * j / m + rho;
      double y = p.section_radius * std::cos(phi), z = p.section_radius * std::sin(phi);
      // The twist about x, then out to the core circle and round it about y.
      const double y1 = y * std::cos(psi) + z * std::sin(psi), z1 = -y * std::sin(psi) + z * std::cos(psi);
      const double x2 = 0, z2 = z1 + p.radius;
      pts.push_back({x2 * std::cos(theta) - z2 * std::sin(theta), y1, x2 * std::sin(theta) + z2 * std::cos(theta)});
    }
    sheets.push_back(make_sheet(mesh, pts));
  }
  int twist = 0;
  for (int i = 0; i < S; ++i) {
    CornerId a = sheets[size_t(i)].back_corners[0];
    if (i == S - 1)
      for (int s = 0; s < m - k; ++s) a = mesh.next(a);
    auto band = bridge(mesh, a, sheets[size_t((i + 1) % S)].front_corners[0], p.triangulate).faces;
    r.bands.push_back(band);
  }
  if (p.scherk_collins) {
    for (int i = 0; i < S; ++i) {
      if (i % (p.scherk.segment_skip + 1) != 0) continue;
      r.scherk_collins_holes += scherk_collins_band(mesh, r.bands[size_t(i)], twist, p.scherk);
      twist += p.scherk.hole_twist;
    }
  }
  return r;
}

}  // namespace topmod
