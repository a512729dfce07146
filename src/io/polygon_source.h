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
  uint32_t vertex_number_base = 0;  // how the format numbers vertices (OBJ counts from 1)
};

// Merges every vertex into the first earlier vertex closer than `epsilon` (a uniform
// grid of cell size epsilon: expected O(V)). Faces are rewritten; a corner equal to the
// one before it is removed, and a face left with fewer than three corners is dropped.
// Returns the number of vertices merged away; *dropped_faces gets the faces dropped.
size_t weld_vertices(PolygonSource& src, double epsilon, size_t* dropped_faces);

// Builds the mesh; every refusal is an IoError "NAME:LINE: ...".
ReadResult build_from_polygons(PolygonSource&& src, const std::string& name, const ReadOptions& options);

}  // namespace topmod::io_detail
