#pragma once
// The size guard: every registered operator estimates the faces of its result before it
// runs (OperatorSpec::estimate_faces, from docs/operators.md's count formulas) and is
// refused, the mesh unchanged, when the estimate passes the limit, so a parameter typed
// by mistake (dome levels=4, catmull-clark levels=10) gives a message naming the estimate
// instead of taking the machine's memory. Registry::add puts the check in front of every
// operator's run, so the CLI, the modeler and scripts all get it.
namespace topmod {

inline constexpr double kDefaultMaxResultFaces = 50e6;

// The process-wide limit (topmod-cli --max-faces, the modeler's Preferences); 0 turns the
// guard off.
void set_max_result_faces(double faces);
double max_result_faces();

}  // namespace topmod
