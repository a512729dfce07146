#pragma once
// rind-scaling and rind-thickness (docs/operators.md 5.6): an offset shell, and tunnels
// punched through it.
//
//     +---------+          +---------+       the mesh and a copy of it with reversed
//     |  +---+  |          |  +---+  |       faces, moved inside (or the original moved
//     |  |   |  |   ->     |  |   |__|__     outside); each punched face is bridged to its
//     |  +---+  |          |  +---+  |  |    copy: a tunnel through the rind.
//     +---------+          +---------+
//
// Shell: V' = 2V, E' = 2E, F' = 2F (two closed surfaces of genus g each). Each tunnel
// E + n, F + n - 2; the first fuses the two shells into one surface of genus 2g, each
// further one adds 1; with cleanup, the wall between tunnels through faces that share an
// edge is removed (E - 4, F - 2 for a quad wall, genus - 1). k punched faces, no two
// sharing an edge: genus 2g + k - 1. The rind can be applied again to its own result.
#include <vector>

#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

// The mesh followed by a copy of it with every face reversed, built afresh (compact).
struct ShellResult {
  Mesh mesh;
  std::vector<FaceId> face_of;        // per face slot of the input: its face in the shell (invalid for a dead slot)
  std::vector<VertexId> vertex_of;    // per vertex slot of the input: its vertex in the shell
  std::vector<FaceId> copy_face;      // per face of the shell's original half (by index): its reversed copy
  std::vector<VertexId> copy_vertex;  // per vertex of the original half (by index): its copy
  size_t original_faces = 0, original_vertices = 0;
};
// The copy of face f starts at the copy of f's first corner, so bridging the two first
// corners matches every vertex with its copy. Materials are kept; per-corner attributes
// are not carried over.
ShellResult make_shell(const Mesh& m);

struct TunnelResult {
  std::vector<FaceId> faces;  // the tunnel's quads
  int walls_removed = 0;
};
// Bridges face `orig` to face `copy` through their first corners; with cleanup, the wall
// between this tunnel and an adjacent one (a quad that now bounds the same two faces
// along an original edge and its copy) is deleted.
TunnelResult punch_tunnel(Mesh& m, FaceId orig, FaceId copy, bool cleanup);

struct RindScalingParams {
  double scale = 0.9;  // 0: nothing happens. > 0: the copy shrinks; < 0: the original grows by -1/s
  bool cleanup = true;
};
struct RindThicknessParams {
  double thickness = 0.5;  // 0: nothing happens. > 0: the shell forms inside; < 0: outside
  bool cleanup = true;
};
struct RindResult {
  std::vector<FaceId> tunnel_faces;  // the tunnels' faces that remain (cleanup deletes some)
  int walls_removed = 0;
  bool applied = false;  // false for the no-op parameter value 0
};

// `punch` are faces of m (each at most once). The mesh is replaced by the rind.
// Throws InvalidInput (mesh unchanged) for a parameter out of range, a face that does not
// exist or is listed twice, a mesh with an isolated vertex, or, with cleanup, every face of a
// component punched (all its walls would go, leaving nothing of it).
RindResult rind_scaling(Mesh& m, const std::vector<FaceId>& punch, const RindScalingParams& params = {});
RindResult rind_thickness(Mesh& m, const std::vector<FaceId>& punch, const RindThicknessParams& params = {});

// The parameters of each rind, declared once (the defaults are the structs'). The faces to
// punch are not among them: they are the functions' own argument.
const ParamSet<RindScalingParams>& rind_scaling_params();
const ParamSet<RindThicknessParams>& rind_thickness_params();

// The offset of 5.6 for vertex v: t' = mean over its corners of t / (N(v) . n_i), so that
// flat neighbourhoods move by exactly t from their planes.
double normal_offset(const Mesh& m, VertexId v, double t);

}  // namespace topmod
