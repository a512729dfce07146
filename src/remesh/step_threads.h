#pragma once
// Threads for the record-writing passes of the remeshing steps.
//
// A pass in which element k writes only its own output slots (the corner records of
// old corner k, the point of face f) splits into contiguous ranges of k, one per thread:
// every slot is written by exactly the code that writes it on one thread, so the result
// is the same bytes whatever the thread count. Most of such a pass on a fresh process is
// the kernel handing out and zeroing pages; two threads fault them in on two cores.
//
//     k:  [0 ............ n/2) [n/2 ............ n)
//          calling thread       a std::jthread
//
// The calling thread takes the first range, so it alone reports progress and may throw
// Cancelled (remesh/step_progress.h): the other thread is joined before the exception
// leaves split_range. Passes that accumulate into shared slots or number elements in
// order stay on one thread.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

namespace topmod {

// The thread count of the steps: set_step_threads(n) for n >= 1; else TOPMOD_THREADS from
// the environment (a number >= 1, read once); else the hardware's count (at most 8).
unsigned step_threads();
// n >= 1 forces n threads (1: everything on the calling thread); 0 goes back to the default.
void set_step_threads(unsigned n);

// Passes shorter than this run on the calling thread alone (starting a thread costs tens of
// microseconds; a range this long takes a millisecond or more).
inline constexpr uint32_t kMinRangePerThread = 1u << 16;

// Runs body(begin, end) over [0, n) in contiguous ranges, one per thread.
template <class Body>
void split_range(uint32_t n, Body&& body) {
  const unsigned wanted = step_threads();
  const uint32_t threads = uint32_t(std::min<uint64_t>(wanted, std::max<uint32_t>(1, n / kMinRangePerThread)));
  if (threads <= 1) {
    body(uint32_t(0), n);
    return;
  }
  auto bound = [&](uint32_t t) { return uint32_t(uint64_t(n) * t / threads); };
  std::vector<std::exception_ptr> failed(threads);
  {
    std::vector<std::jthread> others;
    others.reserve(threads - 1);
    for (uint32_t t = 1; t < threads; ++t)
      others.emplace_back([&, t] {
        try {
          body(bound(t), bound(t + 1));
        } catch (...) {
          failed[t] = std::current_exception();
        }
      });
    try {
      body(uint32_t(0), bound(1));
    } catch (...) {
      failed[0] = std::current_exception();
    }
  }  // joined here
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

// Has the pages of some output arrays mapped on another thread (populate_for_writing,
// dlfl/memory.h) while the calling thread works on, so that the pass that writes them
// later finds them ready instead of waiting for the kernel page by page:
//
//     calling thread:  [ face points, edge points ... ]  wait()  [ corner records ]
//     other thread:    [ map + zero the corner pages ]
//
// No byte of the arrays is written by the other thread; the owner writes them only after
// wait() (or the destructor) has joined it. On one thread, or for small arrays, nothing.
class PrefaultAhead {
 public:
  struct Bytes {
    const void* data;
    size_t size;
  };
  explicit PrefaultAhead(std::vector<Bytes> arrays);
  void wait() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::jthread thread_;
};

}  // namespace topmod
