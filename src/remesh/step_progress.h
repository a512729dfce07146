#pragma once
// Progress inside one step of a remeshing scheme, so that a single large step (one
// Catmull-Clark level of a million faces, the accurate dual) moves the progress bar and
// can be cancelled half way. The registry entry (scheme_registry.cpp) installs a reporter
// for the duration of each step; the schemes' long loops call step_progress(), which costs
// a mask test per element and calls the reporter every 65,536 elements. A reporter may
// throw (Cancelled): the loops hold only standard containers, so the half-built output is
// simply freed and the input is untouched. Thread-local, so scheme functions keep their
// plain signatures and a step on another thread reports nothing.
#include <cstdint>
#include <functional>

namespace topmod {

namespace step_progress_detail {
extern thread_local const std::function<void(double)>* reporter;
void report(double fraction);
}  // namespace step_progress_detail

// Installs `report` (called with the fraction of the step done, in [0, 1]) until the scope ends.
class StepProgressScope {
 public:
  explicit StepProgressScope(const std::function<void(double)>& report);
  ~StepProgressScope();
  StepProgressScope(const StepProgressScope&) = delete;
  StepProgressScope& operator=(const StepProgressScope&) = delete;

 private:
  const std::function<void(double)>* previous_;
};

// Makes the steps called inside the scope (a scheme built from others) report into the
// part [from, to] of the current step instead of the whole of it.
class StepProgressPart {
 public:
  StepProgressPart(double from, double to);

 private:
  const std::function<void(double)>* outer_;
  std::function<void(double)> map_;
  StepProgressScope scope_;
};

// In a loop over [0, n): element k done, the loop being the part [from, to] of the step.
inline void step_progress(uint64_t k, uint64_t n, double from = 0, double to = 1) {
  if ((k & 0xFFFF) == 0 && step_progress_detail::reporter && n > 0)
    step_progress_detail::report(from + (to - from) * double(k) / double(n));
}

}  // namespace topmod
