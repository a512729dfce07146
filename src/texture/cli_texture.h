#pragma once
// What topmod-cli needs from texturing beyond the registry: the image a textured
// output refers to, and --synthesize-tiles.
#include <map>
#include <optional>
#include <string>

#include "ops/registry.h"
#include "texture/synthesis.h"

namespace topmod {

// Follows the texturing operators of one run, to know which image fits the result.
class OutputTexturing {
 public:
  // Called after each operator that succeeded.
  void note(const OperatorSpec& spec, const std::map<std::string, std::string>& raw, const Mesh& mesh);

  // WriteOptions::texture_image for writing `output` (empty: none). An explicit image
  // (as the user named it, relative to the working folder) is returned relative to the
  // output's folder. Without one, when the last texturing operator of the run was
  // tile-texture, an atlas for its n and seed is synthesised from procedural_texture()
  // and written beside the output as OUTPUT-STEM_atlas.png (after
  // random-texture-coordinates: the procedural image itself, OUTPUT-STEM_texture.png).
  // Only .obj, .gltf and .glb refer to images.
  std::string image_for(const std::string& output, const std::string& explicit_image, const Mesh& mesh) const;

 private:
  std::optional<SynthesizeTilesParams> tiles_;
  bool unit_square_ = false;
};

// --synthesize-tiles IN[:n=2,seed=1,tile=T] -o OUT: reads IN (PNG, JPEG, ...), writes the
// atlas to OUT (.png or .jpg). InvalidInput for bad parameters; IoError for files.
void synthesize_tiles_file(const std::string& argument, const std::string& output);

}  // namespace topmod
