#pragma once
// Open meshes in remeshing: a hole is a boundary face (dlfl/mesh.h, is_boundary), made
// by the readers to close each boundary loop and left out by the writers. A scheme's
// output faces inherit the mark from the input face they come from (their parent,
// dlfl/builder.h inherit_face_attributes), so the faces a boundary face is cut into are
// boundary faces. rejoin_holes() then makes each hole one face again:
//
//     boundary face split by a scheme          rejoined: one boundary face
//     +-----m-----+                            +-----m-----+
//     |  b  |  b  |                            |           |
//     m-----c-----m        ->                  m           m
//     |  b  |  b  |                            |           |
//     +-----m-----+                            +-----m-----+
//
// the edges between two boundary faces deleted (merging them), then the vertices only
// boundary faces use (c: here the scheme's face point) with their edges; the corners
// left are those on the hole's rim, so the written mesh has the same boundary loops.
#include <cstddef>
#include <string>

#include "dlfl/errors.h"
#include "dlfl/mesh.h"

namespace topmod {

// The number of boundary faces (holes) of the mesh; O(F) when it has boundary marks, else 0.
size_t count_holes(const Mesh& m);

// Makes every hole one boundary face again (above), with the four core operators only,
// then compacts the mesh when anything changed. A no-op on a mesh without boundary marks.
void rejoin_holes(Mesh& m);

// The refusal of a scheme that needs a closed surface (a dual-type scheme: a hole would
// become a vertex or spread into its neighbours): "NAME: the mesh is open (N holes); WHY".
// A scheme made of others refuses under its own name (the registry rewords it).
struct OpenMeshRefusal : InvalidInput {
  OpenMeshRefusal(const std::string& scheme, size_t holes, std::string reason);
  std::string why;
};

// Throws OpenMeshRefusal when the mesh has a hole.
void refuse_open_mesh(const Mesh& m, const std::string& scheme, const std::string& why);

// "N hole(s)".
std::string holes_text(size_t holes);

}  // namespace topmod
