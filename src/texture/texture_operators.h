#pragma once
// The registry entries of the texturing tools (category "Texture"): tile-texture and
// random-texture-coordinates. synthesize-tiles makes an image, not a mesh, so it is
// not a registry operator: topmod-cli runs it as --synthesize-tiles and programs call
// synthesize_tiles() (texture/synthesis.h).
#include "ops/registry.h"

namespace topmod {

void register_texture_operators(Registry& reg);

}  // namespace topmod
