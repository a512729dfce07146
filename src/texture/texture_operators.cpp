#include "texture/texture_operators.h"

#include <string>

#include "texture/tile_texture.h"

namespace topmod {

void register_texture_operators(Registry& reg) {
  // Neither changes connectivity: the result has the faces the mesh has.
  auto same_faces = [](const Mesh& m, const ParamValues&) { return double(m.num_faces()); };

  OperatorSpec tile =
      operator_spec("Texture", {"tile-texture", "Tile Texturing"},
                    "seamless texture coordinates into an n^2 x n^2 tile atlas (quad meshes)",
                    tile_texture_params().specs(), [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                      const TileTextureResult r = tile_texture(m, tile_texture_params().read(v));
                      OperatorResult out;
                      out.message = std::to_string(r.faces) + " quads textured from a " + std::to_string(r.n * r.n) +
                                    " x " + std::to_string(r.n * r.n) + " tile atlas";
                      return out;
                    });
  tile.estimate_faces = same_faces;
  reg.add(std::move(tile));

  OperatorSpec random =
      operator_spec("Texture", {"random-texture-coordinates", "Random Texture Coordinates"},
                    "each quad mapped to the unit square, turned at random (quad meshes)",
                    random_texcoord_params().specs(), [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                      random_texture_coordinates(m, random_texcoord_params().read(v));
                      return OperatorResult{};
                    });
  random.estimate_faces = same_faces;
  reg.add(std::move(random));
}

}  // namespace topmod
