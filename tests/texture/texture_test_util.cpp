#include "texture_test_util.h"

#include <algorithm>
#include <cmath>

#include "io/mesh_io.h"
#include "remesh/subdivision.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

std::vector<NamedMesh> quad_meshes() {
  std::vector<NamedMesh> out;
  out.push_back({"cube", cube_mesh()});
  out.push_back({"torus 6x5", torus_mesh(6, 5)});
  out.push_back({"genus-3 slab", genus3_mesh()});
  out.push_back(genus3_quad_mesh());
  out.push_back({"catmull-clark(dodecahedron)", catmull_clark(read_mesh(asset("topmod/dodecahedron.obj")).mesh)});
  return out;
}

NamedMesh genus3_quad_mesh() {
  return {"catmull-clark(genus3hexa1)", catmull_clark(read_mesh(asset("topmod/genus3hexa1.obj")).mesh)};
}

std::array<int, 2> tile_of(const Mesh& m, FaceId f, int n) {
  Vec2 mean;
  for (CornerId c : m.face_corners(f)) mean += m.texcoord(c);
  mean = mean / double(m.degree(f));
  const double nn = double(n * n);
  return {int(std::floor(mean.u * nn)), int(std::floor(mean.v * nn))};
}

std::array<double, 4> sample_tile(const RgbaImage& atlas, int n, int T, std::array<int, 2> tile, Vec2 uv) {
  const double nn = double(n * n);
  const double L = T - 1;
  // Position in the tile in texels: x = 0 is texel 0, x = 1 is texel T-1.
  const double px = std::clamp((uv.u * nn - tile[0]) * L, 0.0, L);
  const double py = std::clamp((uv.v * nn - tile[1]) * L, 0.0, L);
  const int x0 = std::min(int(px), T - 2), y0 = std::min(int(py), T - 2);
  const double fx = px - x0, fy = py - y0;
  auto texel = [&](int x, int y) {
    // Tile rows count from the bottom, image rows from the top.
    return atlas.pixel(tile[0] * T + x, atlas.height - 1 - (tile[1] * T + y));
  };
  std::array<double, 4> out{};
  for (int k = 0; k < 4; ++k)
    out[k] = (1 - fy) * ((1 - fx) * texel(x0, y0)[k] + fx * texel(x0 + 1, y0)[k]) +
             fy * ((1 - fx) * texel(x0, y0 + 1)[k] + fx * texel(x0 + 1, y0 + 1)[k]);
  return out;
}

}  // namespace topmod::testing
