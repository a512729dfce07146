#pragma once
// Texture coordinates for quad meshes (operators.md section 6).
//
// tile-texture gives any quadrilateral mesh, of any genus, per-corner texture
// coordinates into one tile atlas so that the texture has no seam (Akleman et al.'s
// tiling of TopMod; the tiles are edge-coloured in the manner of Wang tiles, Cohen,
// Shade, Hiller & Deussen 2003). Every edge gets a colour pair {2k, 2k+1}; its two
// sides get the two members, one each. A quad's four side colours f0..f3 (from its
// first corner) pick the tile whose four borders carry those colours:
//
//        c3 ---- f2 ---- c2         atlas of n^2 x n^2 tiles, tile column U = n*f0 + f1,
//        |                |          row W = n*f2 + f3 (origin bottom left);
//        f3     tile     f1          corner c0..c3 at the tile's corners
//        |     (U, W)     |          (0,0) (1,0) (1,1) (0,1), scaled by 1/n^2.
//        c0 ---- f0 ---- c1
//
// The atlas made by synthesize_tiles (texture/synthesis.h) has the property that a
// border of colour 2k and a border of colour 2k+1 show the same texels, in opposite
// directions -- exactly how the two sides of one edge meet on an oriented mesh -- so
// adjacent quads always continue each other. Connectivity is not changed.
#include <cstdint>
#include <string>

#include "dlfl/errors.h"
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct TileTextureParams {
  int n = 2;          // tiling number, even (the atlas has n^2 x n^2 tiles)
  uint64_t seed = 1;  // the edge colouring is random; the same seed gives the same result
};

struct TileTextureResult {
  int n = 2;
  size_t faces = 0;  // quads textured
  size_t edges = 0;  // edges coloured
};

// Empty when the mesh can be tiled (every live face a quad), else why not: the
// first face that is not a quad, and the operators that make a quad mesh.
std::string why_not_quad_mesh(const Mesh& mesh);
inline bool can_tile_texture(const Mesh& mesh) { return why_not_quad_mesh(mesh).empty(); }

// Sets per-corner texture coordinates (enabling them). InvalidInput for an n that is
// odd or outside 2..8, a seed outside 0..2^32-1, or a mesh with a face that is not a
// quad (the mesh is then not changed).
TileTextureResult tile_texture(Mesh& mesh, const TileTextureParams& params = {});

// The colour of the side that corner c starts, read back from the texture coordinates
// tile_texture gave c's face (-1 when they are not such coordinates). For tests and
// tools that want the colouring.
int tile_side_colour(const Mesh& mesh, CornerId c, int n);

struct RandomTexcoordParams {
  uint64_t seed = 1;
};

// Each quad mapped onto the whole unit square, turned by a random multiple of 90
// degrees: corner j gets [(0,0),(1,0),(1,1),(0,1)][(s+j) mod 4], s uniform in 0..3.
// Quads only and a seed in 0..2^32-1 (InvalidInput otherwise, mesh unchanged). Returns
// the number of faces.
size_t random_texture_coordinates(Mesh& mesh, const RandomTexcoordParams& params = {});

// The parameters, declared once (the defaults are the structs'): the registry's and
// --synthesize-tiles' parameters and the functions' range checks come from them.
const ParamSet<TileTextureParams>& tile_texture_params();
const ParamSet<RandomTexcoordParams>& random_texcoord_params();
// The tiling number n (2..8) and a seed (0..2^32-1), shared with synthesize-tiles.
ParamSpec tiling_number_param();
ParamSpec seed_param(std::string help);
// Refuses an odd tiling number, for operator `op` (the range is tiling_number_param's).
void require_even_tiling_number(const std::string& op, int n);

}  // namespace topmod
