// synthesize-tiles: the atlas's border property, read off the image alone.
#include "texture/synthesis.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "dlfl/errors.h"

namespace topmod {
namespace {

using Texel = std::array<uint8_t, 4>;

Texel texel(const RgbaImage& atlas, int T, int U, int W, int i, int j) {
  const uint8_t* p = atlas.pixel(U * T + i, atlas.height - 1 - (W * T + j));
  return {p[0], p[1], p[2], p[3]};
}

// The border texels of side s (0 bottom, 1 right, 2 top, 3 left) of tile (U, W), read
// walking the tile's boundary counter-clockwise (the direction of the quad's own side).
std::vector<Texel> border(const RgbaImage& atlas, int T, int U, int W, int s) {
  const int L = T - 1;
  std::vector<Texel> out;
  for (int m = 0; m <= L; ++m) {
    switch (s) {
      case 0:
        out.push_back(texel(atlas, T, U, W, m, 0));
        break;
      case 1:
        out.push_back(texel(atlas, T, U, W, L, m));
        break;
      case 2:
        out.push_back(texel(atlas, T, U, W, L - m, L));
        break;
      default:
        out.push_back(texel(atlas, T, U, W, 0, L - m));
        break;
    }
  }
  return out;
}

TEST(SynthesizeTiles, AtlasSizeIsNSquaredTiles) {
  const RgbaImage src = procedural_texture(64, 3);
  for (int n : {2, 4}) {
    const RgbaImage a = synthesize_tiles(src, {.n = n, .seed = 1, .tile_size = 16});
    EXPECT_EQ(a.width, n * n * 16);
    EXPECT_EQ(a.height, n * n * 16);
  }
  EXPECT_EQ(tile_size_for({.n = 2}), 128);
  EXPECT_EQ(tile_size_for({.n = 4}), 128);
  EXPECT_EQ(tile_size_for({.n = 6}), 113);
  EXPECT_EQ(tile_size_for({.n = 8}), 64);
}

// The property the seam-free tiling rests on: every border of colour 2k shows the same
// texels, and a border of colour 2k+1 shows them in the opposite direction.
TEST(SynthesizeTiles, BordersOfAPairAreTheSameTexelsReversed) {
  const RgbaImage src = procedural_texture(128, 9);
  for (int n : {2, 4, 6}) {
    SCOPED_TRACE("n=" + std::to_string(n));
    const int T = 20;
    const RgbaImage a = synthesize_tiles(src, {.n = n, .seed = 4, .tile_size = T});
    std::map<int, std::vector<Texel>> by_colour;
    int compared = 0;
    for (int W = 0; W < n * n; ++W)
      for (int U = 0; U < n * n; ++U) {
        const int colour[4] = {U / n, U % n, W / n, W % n};
        for (int s = 0; s < 4; ++s) {
          const auto b = border(a, T, U, W, s);
          auto [it, fresh] = by_colour.emplace(colour[s], b);
          if (!fresh) {
            EXPECT_EQ(it->second, b) << "tile (" << U << "," << W << ") side " << s << " colour " << colour[s];
            ++compared;
          }
        }
      }
    ASSERT_EQ(int(by_colour.size()), n);
    for (int k = 0; k < n / 2; ++k) {
      std::vector<Texel> reversed(by_colour[2 * k + 1].rbegin(), by_colour[2 * k + 1].rend());
      EXPECT_EQ(by_colour[2 * k], reversed) << "pair " << k;
      // Different pairs come from different parts of the source.
      if (k > 0) {
        EXPECT_NE(by_colour[2 * k], by_colour[0]);
      }
    }
    EXPECT_EQ(compared, 4 * n * n * n * n - n);
  }
}

TEST(SynthesizeTiles, TileCornersTakeTheSourcesMeanColour) {
  const RgbaImage src = procedural_texture(50, 2);
  double mean[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < src.rgba.size(); ++i) mean[i % 4] += src.rgba[i];
  for (double& m : mean) m /= double(src.rgba.size() / 4);
  const int T = 24, n = 2;
  const RgbaImage a = synthesize_tiles(src, {.n = n, .seed = 8, .tile_size = T});
  for (int W = 0; W < n * n; ++W)
    for (int U = 0; U < n * n; ++U)
      for (auto [i, j] : {std::pair{0, 0}, {T - 1, 0}, {T - 1, T - 1}, {0, T - 1}}) {
        const Texel t = texel(a, T, U, W, i, j);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(t[k], mean[k], 0.5001);
      }
}

// Orientation: colour 2k reads its patch along the source's x axis, 2k+1 against it.
// With a source whose red channel grows with x, red grows along every even-coloured
// border walked counter-clockwise and falls along every odd one (away from the
// corners, which fade to the mean).
TEST(SynthesizeTiles, EvenBordersRunAlongTheSourceOddOnesAgainstIt) {
  RgbaImage src(200, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      uint8_t* p = src.pixel(x, y);
      p[0] = uint8_t(x * 255 / 199);
      p[1] = uint8_t(y * 255 / 199);
      p[2] = 128;
      p[3] = 255;
    }
  const int T = 33, n = 4, L = T - 1;
  const RgbaImage a = synthesize_tiles(src, {.n = n, .seed = 1, .tile_size = T});
  for (int W = 0; W < n * n; ++W)
    for (int U = 0; U < n * n; ++U) {
      const int colour[4] = {U / n, U % n, W / n, W % n};
      for (int s = 0; s < 4; ++s) {
        const auto b = border(a, T, U, W, s);
        const int lo = L / 4, hi = 3 * L / 4;
        const int sign = colour[s] % 2 == 0 ? 1 : -1;
        for (int m = lo; m < hi; ++m) EXPECT_GE(sign * (int(b[m + 1][0]) - int(b[m][0])), 0);
        // Half a border spans 16 source pixels here: about 20 levels of red.
        EXPECT_GE(sign * (int(b[hi][0]) - int(b[lo][0])), 15);
        // Along a border the patch's middle line is constant in y.
        EXPECT_LE(std::abs(int(b[hi][1]) - int(b[lo][1])), 1);
      }
    }
}

TEST(SynthesizeTiles, SeedDecidesThePatches) {
  const RgbaImage src = procedural_texture(96, 5);
  const RgbaImage a = synthesize_tiles(src, {.n = 2, .seed = 1, .tile_size = 16});
  const RgbaImage b = synthesize_tiles(src, {.n = 2, .seed = 1, .tile_size = 16});
  const RgbaImage c = synthesize_tiles(src, {.n = 2, .seed = 2, .tile_size = 16});
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_NE(a.rgba, c.rgba);
}

TEST(SynthesizeTiles, TilesShowTheSourceNotAFlatColour) {
  const RgbaImage src = procedural_texture(128, 12);
  const RgbaImage a = synthesize_tiles(src, {.n = 2, .seed = 3, .tile_size = 32});
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    sum += a.rgba[i];
    sum2 += double(a.rgba[i]) * a.rgba[i];
  }
  const double count = double(a.rgba.size() / 4);
  const double var = sum2 / count - (sum / count) * (sum / count);
  EXPECT_GT(std::sqrt(var), 5.0);
}

TEST(SynthesizeTiles, RefusesBadParameters) {
  const RgbaImage src = procedural_texture(16, 1);
  for (int n : {0, 1, 3, 9, 10}) EXPECT_THROW(synthesize_tiles(src, {.n = n}), InvalidInput) << n;
  EXPECT_THROW(synthesize_tiles(src, {.n = 2, .tile_size = 4}), InvalidInput);
  EXPECT_THROW(synthesize_tiles(src, {.n = 2, .tile_size = 600}), InvalidInput);
  EXPECT_THROW(synthesize_tiles(src, {.n = 8, .tile_size = 512}), InvalidInput);  // 32768 texels wide
  EXPECT_THROW(synthesize_tiles(RgbaImage{}, {.n = 2}), InvalidInput);
  try {
    synthesize_tiles(src, {.n = 3});
    ADD_FAILURE() << "n = 3 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "synthesize-tiles: n=3 is invalid: expected an even integer in 2..8");
  }
  try {
    synthesize_tiles(src, {.n = 2, .tile_size = 4});
    ADD_FAILURE() << "a tile of 4 texels accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
    EXPECT_EQ(e.param, "tile");
    EXPECT_EQ(e.value, "4");
  }
  // 0 (automatic) and 8 are in range.
  EXPECT_NO_THROW(synthesize_tiles(src, {.n = 2, .tile_size = 8}));
  EXPECT_NO_THROW(synthesize_tiles(src, {.n = 2, .tile_size = 0}));
}

}  // namespace
}  // namespace topmod
