#pragma once
// Statistics shared by the CLI, the GUI status bar and the tests.
#include <cstdint>
#include <map>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

struct ComponentStats {
  size_t vertices = 0, edges = 0, faces = 0;
  long euler() const { return long(vertices) - long(edges) + long(faces); }
  // (2 - chi) / 2; not an integer only for a broken mesh (validate() reports it).
  long genus() const { return (2 - euler()) / 2; }
};

struct MeshStats {
  size_t vertices = 0, edges = 0, faces = 0, corners = 0;
  size_t components = 0;
  long genus = 0;  // the sum over components
  std::vector<long> component_genus;
  long euler = 0;
  size_t point_spheres = 0;
  size_t boundary_faces = 0;
  std::map<uint32_t, size_t> face_degrees;  // degree -> number of faces
  std::map<uint32_t, size_t> valences;      // valence -> number of vertices
};

// Connected components: for every vertex slot its component number (Mesh::kNone for
// dead slots), numbered in order of their first vertex. Returns the number of components.
size_t label_components(const Mesh& mesh, std::vector<uint32_t>& vertex_component);
std::vector<ComponentStats> component_stats(const Mesh& mesh);
MeshStats compute_stats(const Mesh& mesh);
// Genus summed over components (the correct one, unlike 1 - chi/2 on the whole mesh).
long genus(const Mesh& mesh);

}  // namespace topmod
