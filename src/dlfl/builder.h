#pragma once
// The validating builders: the one way besides the four operators to make
// connectivity.
//
// build_polygon_mesh() takes an indexed polygon list (what OBJ and OFF hold) and
// pairs every directed edge u->v with its v->u. Whatever is not a closed orientable
// 2-manifold, or is ambiguous, is refused with a BuildError naming the face, edge or
// vertex; on request, inconsistently wound faces are turned round and boundary loops
// are closed by faces marked as boundary faces.
//
// build_corner_mesh() takes faces of corners plus an explicit pairing of edge sides
// (what a .dlfl file holds, and what a remeshing scheme knows by construction), so
// no hashing is needed.
//
// adopt_mesh_arrays() takes the mesh's own records, written in final order by a dense
// builder (dlfl/mesh_records.h), and checks them cheaply before it moves them in.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "dlfl/mesh.h"
#include "dlfl/mesh_records.h"

namespace topmod {

// A refusal by a builder. `face` is the index of the offending input face (or -1),
// so a reader can turn it into a file line.
struct BuildError : InvalidInput {
  BuildError(const std::string& msg, int64_t face_index = -1) : InvalidInput(msg), face(face_index) {}
  int64_t face;
};

struct PolygonMeshInput {
  std::vector<Vec3> positions;
  std::vector<uint32_t> face_offsets{0};  // F+1 entries: face i is face_vertices[offsets[i], offsets[i+1])
  std::vector<uint32_t> face_vertices;
  std::vector<Vec2> texcoords;              // empty, or one per entry of face_vertices
  std::vector<Vec3> normals;                // empty, or one per entry of face_vertices
  std::vector<uint32_t> face_materials;     // empty, or one per face (indices into material_names)
  std::vector<std::string> material_names;  // index 0 is the default material; empty means {"default"}

  size_t num_faces() const { return face_offsets.size() - 1; }
  void add_face(std::initializer_list<uint32_t> vs) {
    face_vertices.insert(face_vertices.end(), vs);
    face_offsets.push_back(uint32_t(face_vertices.size()));
  }
  template <class It>
  void add_face(It begin, It end) {
    face_vertices.insert(face_vertices.end(), begin, end);
    face_offsets.push_back(uint32_t(face_vertices.size()));
  }
};

struct BuildOptions {
  bool reorient = false;             // turn faces round to agree with the first face of their component
  bool close_boundaries = false;     // close each boundary loop with a face marked as a boundary face
  bool drop_unused_vertices = true;  // otherwise a vertex no face uses is an error
  // Messages name vertices by their input index plus this (1 for OBJ, whose files count from 1).
  uint32_t vertex_number_base = 0;
  // How messages give a vertex's position: in the file's axes when a reader turned them
  // (io/mesh_io.h, UpAxis); unset, as the input holds it.
  std::function<Vec3(const Vec3&)> shown_position;
};

struct BuildReport {
  size_t reoriented_faces = 0;
  size_t boundary_faces = 0;
  size_t dropped_vertices = 0;
  // For each input vertex, its vertex in the mesh (Mesh::kNone when dropped).
  std::vector<uint32_t> vertex_map;
};

Mesh build_polygon_mesh(const PolygonMeshInput& in, const BuildOptions& options = {}, BuildReport* report = nullptr);

struct CornerMeshInput {
  std::vector<Vec3> positions;
  std::vector<uint32_t> face_offsets{0};  // F+1 entries: face i owns corners [offsets[i], offsets[i+1])
  std::vector<uint32_t> corner_vertex;    // per corner
  // Per corner: the corner starting the other side of its edge, or Mesh::kNone for the
  // corner of a point-sphere. Of each pair the lower index becomes the edge's primary corner.
  std::vector<uint32_t> corner_mate;
  std::vector<Vec2> texcoords;           // empty, or one per corner
  std::vector<Vec3> normals;             // empty, or one per corner
  std::vector<uint32_t> face_materials;  // empty, or one per face
  std::vector<uint8_t> face_boundary;    // empty, or one per face
  std::vector<std::string> material_names;
  // Inheritance, in place of face_materials / face_boundary / material_names: when
  // parent_mesh is set, face f takes every per-face attribute of the face in slot
  // face_parent[f] of parent_mesh (see inherit_face_attributes).
  const Mesh* parent_mesh = nullptr;
  std::vector<uint32_t> face_parent;
};

// Checks the input (indices in range, mates symmetric and facing each other, every
// vertex used, one corner cycle per vertex) and throws BuildError when it is broken.
// check = false skips the whole-mesh checks for input that is correct by construction
// (a remeshing scheme's output), so building runs at memory speed; debug builds check
// anyway, and tests call validate() on the result.
Mesh build_corner_mesh(CornerMeshInput in, bool check = true);

// Moves a dense builder's records (dlfl/mesh_records.h) into a mesh, with no conversion.
// Checked in every build, at no cost per record: the record arrays all begun, the positions
// (and texture coordinates, materials) as many as declared, the faces' sizes adding up to
// the corners, the corners with an edge pairing up; a violation throws BuildError. The
// records themselves (indices in range, mates mutual with one primary side, face cycles,
// one fan per vertex) are checked by validate() when check = true, and always in debug
// builds, where MeshArrays also checks every index as it is written. A linear pass over
// the records in release builds would cost a remeshing step a third to nine tenths of its
// time (docs/core.md), so a step trusts its layout there, as its tests have checked it.
Mesh adopt_mesh_arrays(MeshArrays&& arrays, bool check = true);

// The one path by which a mesh made from another takes its per-face attributes: face f
// of `out` (by slot) takes every per-face attribute of `from`'s face in slot
// face_parent[f] -- its material (and the material names), its boundary mark -- and
// the defaults when face_parent[f] is Mesh::kNone or f is past the end of face_parent.
// A further per-face attribute is one more line in its definition. A scheme fills
// face_parent only when from.has_face_attributes(), so a plain mesh costs nothing.
void inherit_face_attributes(Mesh& out, const Mesh& from, const std::vector<uint32_t>& face_parent);

}  // namespace topmod
