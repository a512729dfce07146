#include "texture/texture_operators.h"

#include <string>

#include "texture/tile_texture.h"

namespace topmod {

namespace {

ParamSpec seed_param() {
  return int_param("seed", "seed of the random choices (the same seed, the same result)", "1", 0, 4294967295.0);
}

}  // namespace

void register_texture_operators(Registry& reg) {
  {
    OperatorSpec s;
    s.name = "tile-texture";
    s.category = "Texture";
    s.description = "seamless texture coordinates into an n^2 x n^2 tile atlas (quad meshes)";
    s.params = {int_param("n", "tiling number: even, 2..8", "2", 2, 8), seed_param()};
    s.run = [](Mesh& m, const ParamValues& v, const OperatorContext&) {
      TileTextureParams p;
      p.n = int(v.get_int("n"));
      p.seed = uint64_t(v.get_int("seed"));
      const TileTextureResult r = tile_texture(m, p);
      OperatorResult out;
      out.message = std::to_string(r.faces) + " quads textured from a " + std::to_string(r.n * r.n) + " x " +
                    std::to_string(r.n * r.n) + " tile atlas";
      return out;
    };
    reg.add(std::move(s));
  }
  {
    OperatorSpec s;
    s.name = "random-texture-coordinates";
    s.category = "Texture";
    s.description = "each quad mapped to the unit square, turned at random (quad meshes)";
    s.params = {seed_param()};
    s.run = [](Mesh& m, const ParamValues& v, const OperatorContext&) {
      RandomTexcoordParams p;
      p.seed = uint64_t(v.get_int("seed"));
      random_texture_coordinates(m, p);
      return OperatorResult{};
    };
    reg.add(std::move(s));
  }
}

}  // namespace topmod
