#include "texture/tile_texture.h"

#include <array>
#include <cmath>
#include <vector>

#include "texture/random.h"

namespace topmod {

using texture_detail::SeededRandom;

namespace {

// The tile corners (ou, ov) of c0..c3, and the unit square's corners for random
// texture coordinates: the same counter-clockwise square.
constexpr std::array<Vec2, 4> kSquare{Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}};

// Boundary faces (holes of an open mesh, closed by the reader) are not drawn or
// written, so they need no tile; every other face must be a quad.
bool textured(const Mesh& m, FaceId f) { return !m.is_boundary(f); }

void check_quads(const Mesh& mesh, const char* op) {
  const std::string why = why_not_quad_mesh(mesh);
  if (!why.empty()) throw InvalidInput(std::string(op) + ": " + why);
}

}  // namespace

std::string why_not_quad_mesh(const Mesh& mesh) {
  if (mesh.empty()) return "the mesh is empty: it has no quads to texture";
  for (FaceId f : mesh.faces()) {
    if (!textured(mesh, f) || mesh.degree(f) == 4) continue;
    const uint32_t d = mesh.degree(f);
    return "needs a mesh of quads only, but face " + std::to_string(rank_of(mesh, f)) + " has " + std::to_string(d) +
           (d == 1 ? " corner" : " corners") +
           "; apply catmull-clark or linear-vertex-insertion first (they make every face a quad)";
  }
  return "";
}

namespace {
constexpr const char* kSeedHelp = "seed of the random choices (the same seed, the same result)";
}  // namespace

ParamSpec tiling_number_param() { return integer("n", 2, 8, "tiling number: even, 2..8").with_label("Tiling number"); }

ParamSpec seed_param(std::string help) { return integer("seed", 0, 4294967295, std::move(help)); }

void require_even_tiling_number(const std::string& op, int n) {
  if (n % 2 != 0)
    throw InvalidInput(InvalidInput::Problem::Value, op, "n", std::to_string(n), "expected an even integer in 2..8");
}

const ParamSet<TileTextureParams>& tile_texture_params() {
  static const auto set = ParamSet<TileTextureParams>()
                              .add(&TileTextureParams::n, tiling_number_param())
                              .add(&TileTextureParams::seed, seed_param(kSeedHelp));
  return set;
}

const ParamSet<RandomTexcoordParams>& random_texcoord_params() {
  static const auto set = ParamSet<RandomTexcoordParams>().add(&RandomTexcoordParams::seed, seed_param(kSeedHelp));
  return set;
}

TileTextureResult tile_texture(Mesh& mesh, const TileTextureParams& params) {
  const int n = params.n;
  tile_texture_params().check("tile-texture", params);
  require_even_tiling_number("tile-texture", n);
  check_quads(mesh, "tile-texture");

  // 1. Edge colouring: a pair {2k, 2k+1} per edge, its members given to the two sides
  //    in a random order. Drawn in edge storage order, k then b, so a seed fixes it.
  SeededRandom rng(params.seed);
  std::vector<uint8_t> colour(mesh.corner_capacity(), 0);
  TileTextureResult result;
  result.n = n;
  for (EdgeId e : mesh.edges()) {
    const uint32_t k = rng.below(uint32_t(n / 2));
    const uint32_t b = rng.below(2);
    colour[mesh.side(e, 0).idx] = uint8_t(2 * k + b);
    colour[mesh.side(e, 1).idx] = uint8_t(2 * k + 1 - b);
    ++result.edges;
  }

  // 2. Each quad takes the tile addressed by its four side colours.
  mesh.enable_texcoords();
  const double cell = 1.0 / double(n * n);
  for (FaceId f : mesh.faces()) {
    if (!textured(mesh, f)) continue;
    std::array<CornerId, 4> c;
    c[0] = mesh.first_corner(f);
    for (int j = 1; j < 4; ++j) c[j] = mesh.next(c[j - 1]);
    const int U = n * colour[c[0].idx] + colour[c[1].idx];
    const int W = n * colour[c[2].idx] + colour[c[3].idx];
    for (int j = 0; j < 4; ++j) mesh.set_texcoord(c[j], Vec2((U + kSquare[j].u) * cell, (W + kSquare[j].v) * cell));
    ++result.faces;
  }
  return result;
}

int tile_side_colour(const Mesh& mesh, CornerId c, int n) {
  if (!mesh.has_texcoords() || n < 2) return -1;
  const FaceId f = mesh.face(c);
  if (mesh.degree(f) != 4) return -1;
  const double nn = double(n * n);
  const Vec2 t0 = mesh.texcoord(mesh.first_corner(f));
  const double U = std::round(t0.u * nn), W = std::round(t0.v * nn);
  if (U < 0 || U >= nn || W < 0 || W >= nn) return -1;
  // The four corners must sit on the tile's corners, in order.
  int index = -1, j = 0;
  for (CornerId k : mesh.face_corners(f)) {
    const Vec2 t = mesh.texcoord(k);
    if (std::abs(t.u * nn - (U + kSquare[j].u)) > 1e-6 || std::abs(t.v * nn - (W + kSquare[j].v)) > 1e-6) return -1;
    if (k == c) index = j;
    ++j;
  }
  const int iu = int(U), iw = int(W);
  const int flags[4] = {iu / n, iu % n, iw / n, iw % n};
  return index < 0 ? -1 : flags[index];
}

size_t random_texture_coordinates(Mesh& mesh, const RandomTexcoordParams& params) {
  random_texcoord_params().check("random-texture-coordinates", params);
  check_quads(mesh, "random-texture-coordinates");
  SeededRandom rng(params.seed);
  mesh.enable_texcoords();
  size_t faces = 0;
  for (FaceId f : mesh.faces()) {
    if (!textured(mesh, f)) continue;
    const uint32_t s = rng.below(4);
    uint32_t j = 0;
    for (CornerId c : mesh.face_corners(f)) mesh.set_texcoord(c, kSquare[(s + j++) % 4]);
    ++faces;
  }
  return faces;
}

}  // namespace topmod
