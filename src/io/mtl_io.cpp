// The .mtl written beside a textured .obj: one material per mesh material, each a
// plain white diffuse surface whose colour comes from the texture image (map_Kd), so
// that Maya, Blender and other OBJ readers show the model as it looks here.
#include "io/export.h"

namespace topmod {

std::string write_mtl_text(const Mesh& mesh, const std::string& texture_image) {
  std::string out = "# materials written by TopMod\n";
  for (const std::string& name : mesh.material_names()) {
    out += "\nnewmtl " + name + "\n";
    out += "Ka 0 0 0\nKd 1 1 1\nKs 0 0 0\nNs 1\nd 1\nillum 1\n";
    if (!texture_image.empty()) out += "map_Kd " + texture_image + "\n";
  }
  return out;
}

}  // namespace topmod
