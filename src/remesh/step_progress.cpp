#include "remesh/step_progress.h"

namespace topmod {

namespace step_progress_detail {
thread_local const std::function<void(double)>* reporter = nullptr;
void report(double fraction) { (*reporter)(fraction); }
}  // namespace step_progress_detail

StepProgressScope::StepProgressScope(const std::function<void(double)>& report)
    : previous_(step_progress_detail::reporter) {
  step_progress_detail::reporter = &report;
}

StepProgressScope::~StepProgressScope() { step_progress_detail::reporter = previous_; }

StepProgressPart::StepProgressPart(double from, double to)
    : outer_(step_progress_detail::reporter),
      map_([this, from, to](double f) {
        if (outer_) (*outer_)(from + (to - from) * f);
      }),
      scope_(map_) {}

}  // namespace topmod
