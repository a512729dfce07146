#pragma once
// Helpers for the texturing tests: quad meshes of several genera, and an atlas sampler
// written from the layout of operators.md 6.1 (independent of the library's code).
#include <array>
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "image/image.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

// Closed quad meshes: the cube, a torus, the genus-3 slab, and Catmull-Clark of the
// original's genus-3 hexagon mesh and of the dodecahedron.
std::vector<NamedMesh> quad_meshes();
// A genus-3 quad mesh: Catmull-Clark of assets/topmod/genus3hexa1.obj.
NamedMesh genus3_quad_mesh();

// The tile (U, W) a quad's texture coordinates address: the cell of their mean.
std::array<int, 2> tile_of(const Mesh& m, FaceId f, int n);

// Samples the atlas as a renderer confined to one tile would: texture coordinate uv in
// tile (U, W) of an n^2 x n^2 atlas of T x T texel tiles whose outer texels lie on the
// tile borders; bilinear between the tile's texels. Returns RGBA in 0..255.
std::array<double, 4> sample_tile(const RgbaImage& atlas, int n, int T, std::array<int, 2> tile, Vec2 uv);

}  // namespace topmod::testing
