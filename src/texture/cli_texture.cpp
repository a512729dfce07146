#include "texture/cli_texture.h"

#include <filesystem>

#include "image/image.h"
#include "io/mesh_io.h"
#include "texture/tile_texture.h"

namespace topmod {

namespace fs = std::filesystem;

namespace {

// The parameters of --synthesize-tiles, checked like an operator's.
const OperatorSpec& synthesize_spec() {
  static const OperatorSpec spec = [] {
    OperatorSpec s;
    s.name = "synthesize-tiles";
    s.params = synthesize_tiles_params().specs();
    return s;
  }();
  return spec;
}

}  // namespace

void OutputTexturing::note(const OperatorSpec& spec, const std::map<std::string, std::string>& raw, const Mesh& mesh) {
  if (spec.name == "tile-texture") {
    const TileTextureParams t = tile_texture_params().read(parse_params(spec, mesh, raw));
    SynthesizeTilesParams p;
    p.n = t.n;
    p.seed = t.seed;
    tiles_ = p;
    unit_square_ = false;
  } else if (spec.name == "random-texture-coordinates") {
    tiles_.reset();
    unit_square_ = true;
  }
}

std::string OutputTexturing::image_for(const std::string& output, const std::string& explicit_image,
                                       const Mesh& mesh) const {
  const std::string ext = lower_extension(output);
  if (ext != ".obj" && ext != ".gltf" && ext != ".glb") return "";
  const fs::path folder = fs::absolute(fs::path(output)).parent_path();
  if (!explicit_image.empty()) return fs::proximate(fs::absolute(explicit_image), folder).generic_string();
  if (!mesh.has_texcoords() || (!tiles_ && !unit_square_)) return "";
  const std::string stem = fs::path(output).stem().string();
  const std::string name = stem + (tiles_ ? "_atlas.png" : "_texture.png");
  const RgbaImage source = procedural_texture(256, tiles_ ? tiles_->seed : 1);
  write_image((folder / name).string(), tiles_ ? synthesize_tiles(source, *tiles_) : source);
  return name;
}

void synthesize_tiles_file(const std::string& argument, const std::string& output) {
  auto [input, raw] = split_op_argument(argument);
  if (input.empty()) throw InvalidInput("--synthesize-tiles names no input image");
  const SynthesizeTilesParams p = synthesize_tiles_params().read(parse_params(synthesize_spec(), Mesh(), raw));
  const std::string ext = lower_extension(output);
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg")
    throw IoError(output + ": the atlas is an image: write it as .png or .jpg");
  const RgbaImage source = read_image(input);
  write_image(output, synthesize_tiles(source, p));
}

}  // namespace topmod
