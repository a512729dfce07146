#include "ops/local_common.h"

#include <sstream>
#include <unordered_set>

namespace topmod::local {

void refuse(const std::string& op, const std::string& why) { throw InvalidInput(op + ": " + why); }

// Ranks cost a pass over the arrays; they are only computed for messages.
std::string name_of(const Mesh& m, FaceId f) {
  if (!m.is_alive(f)) return "face #" + std::to_string(f.idx) + " (no such face)";
  return "face " + std::to_string(rank_of(m, f));
}
std::string name_of(const Mesh& m, EdgeId e) {
  if (!m.is_alive(e)) return "edge #" + std::to_string(e.idx) + " (no such edge)";
  return "edge " + std::to_string(rank_of(m, e));
}
std::string name_of(const Mesh& m, VertexId v) {
  if (!m.is_alive(v)) return "vertex #" + std::to_string(v.idx) + " (no such vertex)";
  return "vertex " + std::to_string(rank_of(m, v));
}

void require_alive(const Mesh& m, FaceId f, const std::string& op) {
  if (!m.is_alive(f)) refuse(op, "there is no face #" + std::to_string(f.idx));
}
void require_alive(const Mesh& m, EdgeId e, const std::string& op) {
  if (!m.is_alive(e)) refuse(op, "there is no edge #" + std::to_string(e.idx));
}
void require_alive(const Mesh& m, VertexId v, const std::string& op) {
  if (!m.is_alive(v)) refuse(op, "there is no vertex #" + std::to_string(v.idx));
}
void require_alive(const Mesh& m, CornerId c, const std::string& op) {
  if (!m.is_alive(c)) refuse(op, "there is no corner #" + std::to_string(c.idx));
}

void require_faces(const Mesh& m, const std::vector<FaceId>& faces, const std::string& op) {
  if (faces.empty()) refuse(op, "no face selected");
  std::unordered_set<FaceId> seen;
  for (FaceId f : faces) {
    require_alive(m, f, op);
    if (!seen.insert(f).second) refuse(op, name_of(m, f) + " is selected twice");
    if (m.is_point_sphere(f)) refuse(op, name_of(m, f) + " is a point-sphere (an isolated vertex), not a polygon");
  }
}
void require_edges(const Mesh& m, const std::vector<EdgeId>& edges, const std::string& op) {
  if (edges.empty()) refuse(op, "no edge selected");
  std::unordered_set<EdgeId> seen;
  for (EdgeId e : edges) {
    require_alive(m, e, op);
    if (!seen.insert(e).second) refuse(op, name_of(m, e) + " is selected twice");
  }
}
void require_vertices(const Mesh& m, const std::vector<VertexId>& vs, const std::string& op) {
  if (vs.empty()) refuse(op, "no vertex selected");
  std::unordered_set<VertexId> seen;
  for (VertexId v : vs) {
    require_alive(m, v, op);
    if (!seen.insert(v).second) refuse(op, name_of(m, v) + " is selected twice");
  }
}

OperatorRun whole_mesh(void (*op)(Mesh&)) {
  return [op](Mesh& m, const ParamValues&, const OperatorContext&) {
    op(m);
    return OperatorResult{};
  };
}

double same_face_count(const Mesh& m, const ParamValues&) { return double(m.num_faces()); }

}  // namespace topmod::local
