#pragma once
// Internal to src/io: what the OBJ and OFF readers hand on — an indexed polygon list
// plus, per face, the file line it came from — and the one path from there to a mesh
// (weld, build, turn builder errors into "FILE:LINE: ..." messages, collect warnings).
#include <cstdint>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "io/mesh_io.h"

namespace topmod::io_detail {

struct PolygonSource {
  PolygonMeshInput input;
  std::vector<uint64_t> face_line;  // per face: its line in the file
  std::vector<std::string> warnings;
  std::string mtllib;
  // OBJ `o`/`g`: per face an index into group_names (empty: every face unnamed), set
  // on the mesh after it is built (Mesh::set_face_group).
  std::vector<uint32_t> face_groups;
  std::vector<Mesh::FaceGroupName> group_names{Mesh::FaceGroupName{}};
  // OBJ `s`: per face its smoothing group (0: off); empty when the file has no `s`.
  std::vector<uint32_t> face_smoothing;
  uint32_t vertex_number_base = 0;  // how the format numbers vertices (OBJ counts from 1)
  UpAxis file_up = UpAxis::y;       // the file's axes, for positions in messages (STL, PLY)
};

// The one weld of the readers. Merges every vertex into the first earlier vertex closer
// than `epsilon` (a uniform grid of cell size epsilon: expected O(V)), or, when epsilon
// is 0, into the first earlier one at the same position bit for bit (-0 equal to 0: how
// the STL and glTF readers join their triangles). Faces are rewritten; a corner equal to
// the one before it is removed, and a face left with fewer than three corners is dropped.
// The weld never pinches: a welded vertex whose faces form several fans afterwards (two
// sheets touching at one position, such as coincident but distinct vertices) is split
// back into one vertex per fan, new ones numbered after the rest. Returns the number of
// vertices merged away (net of the splits); *dropped_faces gets the faces dropped.
size_t weld_vertices(PolygonSource& src, double epsilon, size_t* dropped_faces);

// Builds the mesh; every refusal is an IoError "NAME:LINE: ...".
ReadResult build_from_polygons(PolygonSource&& src, const std::string& name, const ReadOptions& options);

}  // namespace topmod::io_detail
