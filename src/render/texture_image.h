#pragma once
// The image the textured display samples: the diffuse map (`map_Kd`) of a mesh's
// material, found through the material library its OBJ names (`mtllib`), read by
// image/image.h. No GL here; the renderer uploads what this returns (RenderStyle::texture).
//
// Which image: the first material the faces use (in face order) that the library gives
// a map_Kd; when the faces use no named material (only "default"), the library's first
// map_Kd. One image per mesh: faces of other materials sample it too.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dlfl/mesh.h"
#include "image/image.h"

namespace topmod {

// The map_Kd file named in MTL text for the first of `materials` that has one (or, when
// `materials` is empty, for the first material that has one), resolved against `folder`
// unless absolute; map_Kd options (-s 2 2, -clamp on, ...) are skipped. Empty when none.
std::string find_diffuse_map(std::string_view mtl_text, const std::vector<std::string>& materials,
                             const std::string& folder);

struct MeshTexture {
  std::shared_ptr<const RgbaImage> image;  // null when there is none or it could not be read
  std::string image_path;                  // the image file, when the library names one
  // One line for the status bar: what is shown, or why the checker pattern is shown
  // instead (naming the file that is missing or unreadable).
  std::string message;
};

// The texture of `mesh`, read from `mesh_path` whose material library is `mtllib` (as
// in ReadResult::mtllib; relative to the mesh's folder). Never throws: a missing
// library, a library without map_Kd or an unreadable image give a null image and a
// message saying so; a mesh without texture coordinates gets a message saying that
// (the renderer then shades it smoothly), with the image if there is one.
MeshTexture load_mesh_texture(const Mesh& mesh, const std::string& mesh_path, const std::string& mtllib);

}  // namespace topmod
