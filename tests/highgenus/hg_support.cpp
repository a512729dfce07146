#include "hg_support.h"

#include <fstream>

#include "dlfl/stats.h"
#include "dlfl/validate.h"
#include "remesh/face_copy.h"
#include "remesh/subdivision.h"

namespace topmod::testing {

::testing::AssertionResult valid_and_subdivides(const Mesh& m) {
  auto rep = validate(m);
  if (!rep.ok()) return ::testing::AssertionFailure() << "invalid: " << rep.text();
  const Counts c = counts(m);
  for (int scheme = 0; scheme < 2; ++scheme) {
    const Mesh s = scheme == 0 ? catmull_clark(m) : doo_sabin(m);
    auto r2 = validate(s);
    const char* name = scheme == 0 ? "catmull-clark" : "doo-sabin";
    if (!r2.ok()) return ::testing::AssertionFailure() << name << " result invalid: " << r2.text();
    const Counts cs = counts(s);
    if (cs.genus != c.genus || cs.components != c.components)
      return ::testing::AssertionFailure() << name << " changed the topology: " << c << " -> " << cs;
  }
  return ::testing::AssertionSuccess();
}

FileCounts dlfl_counts(const std::string& path) {
  std::ifstream in(path);
  FileCounts c;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) ++c.V;
    if (line.rfind("e ", 0) == 0) ++c.E;
    if (line.rfind("f ", 0) == 0) ++c.F;
  }
  return c;
}

long non_loop_edges(const Mesh& m) {
  long n = 0;
  for (EdgeId e : m.edges()) n += !m.is_self_loop(e);
  return n;
}

}  // namespace topmod::testing
