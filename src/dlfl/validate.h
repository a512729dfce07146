#pragma once
// validate(): every invariant of the DLFL, checked from the raw arrays. Never throws.
#include <string>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

struct ValidationReport {
  std::vector<std::string> problems;  // empty when the mesh is valid
  bool ok() const { return problems.empty(); }
  // All problems, one per line (at most the first 20, then a count).
  std::string text() const;
};

ValidationReport validate(const Mesh& mesh);

}  // namespace topmod
