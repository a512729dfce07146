#pragma once
// Arrays of plain records that a step fills completely after sizing them.
//
// std::vector<T>::resize(n) zeroes the n new records, and a remeshing step that then
// writes every one of them pays for the memory twice. RecordArray<T> is a std::vector
// whose allocator default-initialises instead of value-initialising: for a trivially
// constructible T, resize(n) leaves the new records unset (their bytes are whatever the
// memory held), so the step can write them directly, e.g. with streaming stores
// (remesh/streaming_store.h). resize(n, value), push_back and every other member behave
// as for std::vector.
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace topmod {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using RecordArray = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace topmod
