#pragma once
// Helpers shared by the high-genus tools; not part of the layer's interface.
#include <cmath>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/errors.h"
#include "dlfl/mesh.h"
#include "highgenus/handles.h"
#include "ops/params.h"

namespace topmod::highgenus_detail {

// A measured quantity in a message (not a parameter's value: those are quoted as given).
inline std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Elements are named by rank, the number the CLI takes; a dead face has none to give.
inline void check_face(const char* tool, const Mesh& m, FaceId f, const char* what = "a selected face") {
  if (!m.is_alive(f)) throw InvalidInput(std::string(tool) + ": " + what + " does not exist");
  if (m.is_point_sphere(f))
    throw InvalidInput(std::string(tool) + ": face " + std::to_string(rank_of(m, f)) + " (" + what +
                       ") is an isolated vertex, not a polygon");
}

// The whole-mesh builders (wireframe, columns, rinds, sponge, Sierpinski) make beams,
// shells or tunnels around every face and keep no hole yet: they refuse an open mesh
// (one whose boundary loops the readers closed with boundary faces) naming its holes.
inline void refuse_open_input(const char* tool, const Mesh& m) {
  if (!m.has_boundary_marks()) return;
  size_t holes = 0;
  for (FaceId f : m.faces()) holes += m.is_boundary(f) ? 1 : 0;
  if (holes == 0) return;
  throw InvalidInput(std::string(tool) + ": the mesh is open (" + std::to_string(holes) +
                     (holes == 1 ? " hole" : " holes") +
                     "); it builds around every face and has no rule for a hole; close the holes first");
}
inline void check_corner(const char* tool, const Mesh& m, CornerId c, const char* what) {
  if (!m.is_alive(c)) throw InvalidInput(std::string(tool) + ": " + what + " does not exist");
  if (m.is_point_sphere(m.face(c)))
    throw InvalidInput(std::string(tool) + ": " + what + " lies in face " + std::to_string(rank_of(m, m.face(c))) +
                       ", an isolated vertex, not a polygon");
}

// The Scherk-Collins option of the torus and the Hermite handle (operators.md 2.9): the
// switch, then the sc-* parameters of its holes.
template <class P>
ParamSet<P> with_scherk_collins(ParamSet<P> set) {
  return std::move(set)
      .add(&P::scherk_collins,
           flag("scherk-collins", "Scherk-Collins holes across every band (needs an even ring size)"))
      .add(&P::scherk, scherk_collins_band_params());
}

// The rotation taking unit vector `from` onto unit vector `to` by the smallest angle. When
// they are opposite, the half turn about `fallback_axis` (made perpendicular to `from`).
struct Rotation {
  Vec3 axis{0, 0, 1};
  double angle = 0;
  Vec3 apply(const Vec3& v) const;
};
Rotation minimal_rotation(const Vec3& from, const Vec3& to, const Vec3& fallback_axis);

// Assembles a mesh face by face, each corner naming its vertex and an edge number; the two
// corners that carry the same edge number become mates. The result goes through the
// validating corner builder, so a slip in the bookkeeping is refused, never stored.
class CornerMeshWriter {
 public:
  uint32_t add_vertex(const Vec3& p) {
    in_.positions.push_back(p);
    return uint32_t(in_.positions.size() - 1);
  }
  uint32_t new_edge() { return next_edge_++; }
  // Reserves `count` edge numbers and returns the first.
  uint32_t new_edges(uint32_t count) {
    const uint32_t b = next_edge_;
    next_edge_ += count;
    return b;
  }
  // Corners as (vertex, edge) pairs in face order; corner i owns the side vertex_i -> vertex_(i+1).
  uint32_t add_face(const std::vector<std::pair<uint32_t, uint32_t>>& corners, uint32_t material = 0);
  size_t num_faces() const { return in_.face_offsets.size() - 1; }
  size_t num_corners() const { return in_.corner_vertex.size(); }
  std::vector<Vec3>& positions() { return in_.positions; }
  void set_material_names(const std::vector<std::string>& names) { in_.material_names = names; }
  Mesh build();

 private:
  CornerMeshInput in_;
  std::vector<uint32_t> edge_of_corner_;
  std::vector<uint32_t> face_material_;
  uint32_t next_edge_ = 0;
};

}  // namespace topmod::highgenus_detail
