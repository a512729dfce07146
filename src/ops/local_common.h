#pragma once
// Helpers shared by the local operator families (basics, extrusions, conical cuts):
// precondition checks that name the element, and registry shorthands.
// Every check runs before the operator mutates anything, so a refusal leaves the
// mesh exactly as it was.
#include <string>
#include <vector>

#include "dlfl/errors.h"
#include "dlfl/mesh.h"
#include "ops/registry.h"

namespace topmod::local {

[[noreturn]] void refuse(const std::string& op, const std::string& why);

// "face 3" (its rank, the number a user sees) or "face #17 (deleted)" for a dead handle.
std::string name_of(const Mesh& m, FaceId f);
std::string name_of(const Mesh& m, EdgeId e);
std::string name_of(const Mesh& m, VertexId v);

void require_alive(const Mesh& m, FaceId f, const std::string& op);
void require_alive(const Mesh& m, EdgeId e, const std::string& op);
void require_alive(const Mesh& m, VertexId v, const std::string& op);
void require_alive(const Mesh& m, CornerId c, const std::string& op);
// Alive, listed once, and not point-spheres.
void require_faces(const Mesh& m, const std::vector<FaceId>& faces, const std::string& op);
void require_edges(const Mesh& m, const std::vector<EdgeId>& edges, const std::string& op);
void require_vertices(const Mesh& m, const std::vector<VertexId>& vs, const std::string& op);

// Registry shorthands. An operator that runs `op` on the whole mesh and reports nothing
// more, and the result-size estimate of one that keeps the number of faces.
OperatorRun whole_mesh(void (*op)(Mesh&));
double same_face_count(const Mesh& m, const ParamValues&);

}  // namespace topmod::local
