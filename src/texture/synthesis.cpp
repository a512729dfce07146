#include "texture/synthesis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "texture/random.h"
#include "texture/tile_texture.h"

namespace topmod {

using texture_detail::SeededRandom;

namespace {

struct Rgba {
  double c[4] = {0, 0, 0, 0};
};

// Bilinear sample of the source at pixel coordinates (x, y) (pixel centres at integers),
// clamped to the image.
Rgba sample(const RgbaImage& img, double x, double y) {
  x = std::clamp(x, 0.0, double(img.width - 1));
  y = std::clamp(y, 0.0, double(img.height - 1));
  const int x0 = std::min(int(x), img.width - 1), y0 = std::min(int(y), img.height - 1);
  const int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
  const double fx = x - x0, fy = y - y0;
  Rgba r;
  const uint8_t* p00 = img.pixel(x0, y0);
  const uint8_t* p10 = img.pixel(x1, y0);
  const uint8_t* p01 = img.pixel(x0, y1);
  const uint8_t* p11 = img.pixel(x1, y1);
  for (int k = 0; k < 4; ++k)
    r.c[k] = (1 - fy) * ((1 - fx) * p00[k] + fx * p10[k]) + fy * ((1 - fx) * p01[k] + fx * p11[k]);
  return r;
}

Rgba mean_colour(const RgbaImage& img) {
  Rgba m;
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    for (int k = 0; k < 4; ++k) m.c[k] += img.rgba[i + k];
  const double count = double(img.rgba.size() / 4);
  for (double& v : m.c) v /= count;
  return m;
}

// An edge patch: the source square centred at (cx, cy) with side `scale` pixels; edge
// parameter t in [0,1] runs along x, the signed distance d in [-1/2, 1/2] from the
// edge along y.
struct EdgePatch {
  double cx = 0, cy = 0;
};

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

int tile_size_for(const SynthesizeTilesParams& params) {
  if (params.tile_size != 0) return params.tile_size;
  const int nn = params.n * params.n;
  return std::clamp(4096 / std::max(nn, 1), 16, 128);
}

const ParamSet<SynthesizeTilesParams>& synthesize_tiles_params() {
  using P = SynthesizeTilesParams;
  static const auto set = ParamSet<P>()
                              .add(&P::n, tiling_number_param())
                              .add(&P::seed, seed_param("where the edge patches come from"))
                              .add(&P::tile_size, integer("tile", 0, 512, "texels per tile side (0: automatic)"));
  return set;
}

RgbaImage synthesize_tiles(const RgbaImage& source, const SynthesizeTilesParams& params) {
  const int n = params.n;
  synthesize_tiles_params().check("synthesize-tiles", params);
  require_even_tiling_number("synthesize-tiles", n);
  // 0 is automatic; a tile of fewer than 8 texels has no room for its blends.
  if (params.tile_size != 0 && params.tile_size < 8)
    throw InvalidInput(InvalidInput::Problem::Value, "synthesize-tiles", "tile", std::to_string(params.tile_size),
                       "expected 8..512 texels (or 0 for automatic)");
  if (source.empty() || source.rgba.size() != size_t(source.width) * size_t(source.height) * 4)
    throw InvalidInput("synthesize-tiles: the source image is empty");
  const int T = tile_size_for(params);
  const int nn = n * n;
  if (int64_t(nn) * T > 16384)
    throw InvalidInput("synthesize-tiles: an atlas of " + std::to_string(nn) + " x " + std::to_string(nn) +
                       " tiles of " + std::to_string(T) + " texels is " + std::to_string(nn * T) +
                       " texels wide; at most 16384 (choose a smaller tile size)");

  const int L = T - 1;  // texel index of the far border
  // Source pixels per tile side: one per texel when the source is large enough, else a
  // tile spans half the source's shorter side.
  const double scale = std::min(double(L), 0.5 * std::min(source.width, source.height));

  SeededRandom rng(params.seed);
  std::vector<EdgePatch> patches(size_t(n / 2));
  for (EdgePatch& p : patches) {
    p.cx = 0.5 * scale + rng.unit() * std::max(0.0, source.width - 1 - scale);
    p.cy = 0.5 * scale + rng.unit() * std::max(0.0, source.height - 1 - scale);
  }
  const Rgba corner_colour = mean_colour(source);

  // Distances below are in texels and built from integers, so that the two borders
  // that meet on the mesh compute bit-identical values.
  const double blend = kTileDiagonalBlend * L;
  const double fade_in = kTileDiagonalBlend * L, fade_out = kTileCornerFade * L;

  RgbaImage atlas(nn * T, nn * T);
  std::vector<Rgba> tile(size_t(T) * size_t(T));
  for (int W = 0; W < nn; ++W) {
    for (int U = 0; U < nn; ++U) {
      // Side colours: bottom f0, right f1, top f2, left f3 (tile-texture's order).
      const int flag[4] = {U / n, U % n, W / n, W % n};
      for (int j = 0; j < T; ++j) {
        for (int i = 0; i < T; ++i) {
          // Per side: the index along it (walking the quad's boundary counter-clockwise)
          // and the distance from it, in texels.
          const int along[4] = {i, j, L - i, L - j};
          const int dist[4] = {j, L - i, L - j, i};
          const int dmin = std::min(std::min(dist[0], dist[1]), std::min(dist[2], dist[3]));
          Rgba sum;
          double wsum = 0;
          for (int s = 0; s < 4; ++s) {
            const double delta = dist[s] - dmin;
            if (delta >= blend) continue;
            const double w = (1 - delta / blend) * (1 - delta / blend);
            const int k = flag[s] / 2;
            const bool turned = flag[s] % 2 == 1;
            // Colour 2k reads the patch as (t, d); colour 2k+1 as (1 - t, -d).
            const int m = turned ? L - along[s] : along[s];
            const double t = double(m) / L, d = (turned ? -dist[s] : dist[s]) / double(L);
            const Rgba c = sample(source, patches[size_t(k)].cx + scale * (t - 0.5), patches[size_t(k)].cy + scale * d);
            for (int q = 0; q < 4; ++q) sum.c[q] += w * c.c[q];
            wsum += w;
          }
          // Distance to the nearest tile corner.
          const int a = std::min(i, L - i), b = std::min(j, L - j);
          const double r = std::sqrt(double(a) * a + double(b) * b);
          const double wc = 1 - smoothstep(fade_in, fade_out, r);
          Rgba& out = tile[size_t(j) * size_t(T) + size_t(i)];
          for (int q = 0; q < 4; ++q) out.c[q] = wc * corner_colour.c[q] + (1 - wc) * sum.c[q] / wsum;
        }
      }
      // Tile row W counts from the bottom; the image's rows from the top.
      for (int j = 0; j < T; ++j) {
        uint8_t* row = atlas.pixel(U * T, atlas.height - 1 - (W * T + j));
        for (int i = 0; i < T; ++i)
          for (int q = 0; q < 4; ++q)
            row[4 * i + q] = uint8_t(std::clamp(std::lround(tile[size_t(j) * size_t(T) + size_t(i)].c[q]), 0l, 255l));
      }
    }
  }
  return atlas;
}

RgbaImage procedural_texture(int size, uint64_t seed) {
  if (size < 1 || size > 8192)
    throw InvalidInput("procedural texture size " + std::to_string(size) + " is not in 1..8192");
  SeededRandom rng(seed);
  // Value noise on a periodic lattice, four octaves.
  constexpr int kLattice = 64;
  std::vector<double> lattice(kLattice * kLattice);
  for (double& v : lattice) v = rng.unit();
  auto noise = [&](double x, double y) {
    const double fx = std::floor(x), fy = std::floor(y);
    const int x0 = int(fx), y0 = int(fy);
    const double tx = smoothstep(0, 1, x - fx), ty = smoothstep(0, 1, y - fy);
    auto at = [&](int xi, int yi) {
      return lattice[size_t(((yi % kLattice) + kLattice) % kLattice) * kLattice +
                     size_t(((xi % kLattice) + kLattice) % kLattice)];
    };
    const double a = at(x0, y0) + tx * (at(x0 + 1, y0) - at(x0, y0));
    const double b = at(x0, y0 + 1) + tx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
    return a + ty * (b - a);
  };
  RgbaImage img(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      double v = 0, amp = 0.5, freq = 8.0 / size;
      for (int o = 0; o < 4; ++o, amp *= 0.5, freq *= 2) v += amp * noise(x * freq, y * freq);
      v /= 0.9375;
      // Veins: a sharp ridge where the noise crosses one half.
      const double vein = std::exp(-std::pow((v - 0.5) * 18, 2));
      const double r = 0.55 + 0.35 * v - 0.35 * vein, g = 0.45 + 0.35 * v - 0.30 * vein,
                   bl = 0.35 + 0.30 * v - 0.2 * vein;
      uint8_t* p = img.pixel(x, y);
      p[0] = uint8_t(std::clamp(std::lround(255 * r), 0l, 255l));
      p[1] = uint8_t(std::clamp(std::lround(255 * g), 0l, 255l));
      p[2] = uint8_t(std::clamp(std::lround(255 * bl), 0l, 255l));
      p[3] = 255;
    }
  }
  return img;
}

}  // namespace topmod
