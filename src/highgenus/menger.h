#pragma once
// menger-sponge (docs/operators.md 5.12): every face becomes a square tunnel into an inner
// shell, the outside gets a checkerboard of corner and edge quads.
//
//     +---------+         +--+---+--+      outer: corner quads, edge quads, the inset
//     |         |         |  |   |  |      face; inside: a shrunk copy of the mesh (its
//     |    f    |   ->    +--+   +--+      faces facing inward); each inset face is
//     |         |         |  |   |  |      bridged to its inner copy: a tunnel
//     +---------+         +--+---+--+
//
// With no collapse: V' = V + 6E, E' = 15E, F' = V + 7E, genus E - V + 1 (connected input).
// Every inner edge shorter than the collapse threshold is contracted (the vertex faces of
// the inner shell shrink to points: V - (d - 1), E - d, F - 1 each); when every one does,
// V' = 2V + 4E, E' = 13E, F' = 7E with E 2-gons (cube, t = 0.67: 64/156/84, genus 5).
#include "dlfl/mesh.h"
#include "ops/params.h"

namespace topmod {

struct MengerParams {
  double thickness = 0.67;          // t
  double collapse_threshold = 0.0;  // k: edges shorter than k t collapse (0.01 when k <= 0.001)
  bool fractional = false;  // t is a fraction of each edge (inset and split) and of the face's mean edge (depth)
};
struct MengerResult {
  size_t tunnels = 0;
  size_t collapsed_edges = 0;
};
// Refuses (InvalidInput, mesh unchanged) parameters out of range, isolated vertices, and
// fractional thickness of 0.5 or more (the two splits of an edge would cross).
MengerResult menger_sponge(Mesh& m, const MengerParams& params = {});

// The parameters of menger-sponge, declared once (the defaults are the struct's).
const ParamSet<MengerParams>& menger_params();

}  // namespace topmod
