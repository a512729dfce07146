#pragma once
// synthesize-tiles: the tile atlas for tile-texture (texture/tile_texture.h), made from
// any source image, in the spirit of Wang tiles (Cohen, Shade, Hiller & Deussen 2003).
//
// Each colour pair k = 0..n/2-1 has an *edge patch*: a square of the source image
// (seeded position). Its middle line is the edge. A tile border of colour 2k shows the
// patch's one half, a border of colour 2k+1 the other half turned by 180 degrees --
// which is how the two sides of one edge of an oriented mesh face each other -- so
// two quads that share an edge together show the whole patch, continuous across it:
//
//     tile A, border 2k:   t ->            the border texels of A (read along A's side)
//     +--------------+                    and of B (read along B's side, the other
//     |  \  half   / |                    way) are the same source texels, so the
//     |    \ of  /   |                    atlas holds, for every t in [0,1],
//     |______\/______|  <- the edge         A(t, 0) == B(1-t, 0)
//     |      /\      |                    exactly.
//     |    / half\   |
//     |  / turned  \ |
//     +--------------+
//     tile B, border 2k+1:  <- t
//
// Inside a tile the four border triangles are blended across the tile's diagonals.
// Near the tile corners -- where quads meet around a vertex of any valence, so no
// pairing exists -- the texels fade to the source's mean colour, reached before the
// diagonal blend begins, so that along every edge the two sides still agree.
//
// The atlas: n^2 x n^2 tiles of T x T texels; tile (U, W) (column U from the left, row
// W from the bottom) covers the texture-coordinate square [U, U+1] x [W, W+1] / n^2.
// A tile's outermost texels lie *on* its borders (texel i at x = i / (T-1)), so that
// sampling each tile within its own texels reproduces the border values exactly.
#include <cstdint>

#include "image/image.h"
#include "ops/params.h"

namespace topmod {

struct SynthesizeTilesParams {
  int n = 2;          // tiling number, as for tile-texture
  uint64_t seed = 1;  // where the edge patches come from in the source
  int tile_size = 0;  // texels per tile side, 8 or more; 0: 4096 / n^2 clamped to 16..128
};

// The parameters of --synthesize-tiles (n, seed, tile), declared once (the defaults are the
// struct's): its parsing and synthesize_tiles' range checks come from them.
const ParamSet<SynthesizeTilesParams>& synthesize_tiles_params();

// Blend widths, as fractions of a tile side.
inline constexpr double kTileDiagonalBlend = 0.08;  // across a tile's diagonals (also the flat corner radius)
inline constexpr double kTileCornerFade = 0.22;     // where the corner colour has faded out

// The tile side in texels that `params` gives for n (the auto rule above).
int tile_size_for(const SynthesizeTilesParams& params);

// The atlas, (n^2 * T) texels square. InvalidInput for an n that is odd or outside
// 2..8, a tile size outside 8..512, an atlas wider than 16384 texels or an empty source.
RgbaImage synthesize_tiles(const RgbaImage& source, const SynthesizeTilesParams& params = {});

// A seeded procedural image (layered smooth noise through a stone-like palette), the
// source used when a user gives none.
RgbaImage procedural_texture(int size = 256, uint64_t seed = 1);

}  // namespace topmod
