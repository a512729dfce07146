#pragma once
// Helpers of the high-genus tests.
#include <string>

#include "dlfl/mesh.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {

// validate(), then Catmull-Clark and Doo-Sabin of the mesh must be valid with the same
// genus and component count.
::testing::AssertionResult valid_and_subdivides(const Mesh& m);

// V/E/F of an original .dlfl file counted from its lines (v, e, f), plus genus from
// V - E + F for one component.
struct FileCounts {
  long V = 0, E = 0, F = 0;
};
FileCounts dlfl_counts(const std::string& path);

// Number of edges that are not self-loops.
long non_loop_edges(const Mesh& m);

}  // namespace topmod::testing
