#include "remesh/step_threads.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>

#include "dlfl/memory.h"

namespace topmod {

namespace {
std::atomic<unsigned> forced_threads{0};

unsigned default_threads() {
  static const unsigned n = [] {
    if (const char* env = std::getenv("TOPMOD_THREADS")) {
      char* end = nullptr;
      const long v = std::strtol(env, &end, 10);
      if (end != env && *end == '\0' && v >= 1) return unsigned(std::min(v, 64L));
    }
    return std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
  }();
  return n;
}
}  // namespace

unsigned step_threads() {
  const unsigned forced = forced_threads.load(std::memory_order_relaxed);
  return forced ? forced : default_threads();
}

void set_step_threads(unsigned n) { forced_threads.store(n, std::memory_order_relaxed); }

PrefaultAhead::PrefaultAhead(std::vector<Bytes> arrays) {
  constexpr size_t kWorthAThread = size_t(8) << 20;
  size_t total = 0;
  for (const Bytes& a : arrays) total += a.size;
  if (step_threads() < 2 || total < kWorthAThread) return;
  thread_ = std::jthread([arrays = std::move(arrays)] {
    for (const Bytes& a : arrays) populate_for_writing(a.data, a.size);
  });
}

}  // namespace topmod
