#pragma once
// Arrays of plain records that a step fills completely after sizing them.
//
// std::vector<T>::resize(n) zeroes the n new records, so a remeshing step that then writes
// every one of them pays for its 100 MB of output twice. RecordArray<T> is a std::vector
// whose allocator default-initialises instead: for a trivially constructible T (the
// mesh's corner and face records, plain integers), resize(n) leaves the new records
// unset, and the step writes each one in place. resize(n, value), push_back and every
// other member behave as for std::vector.
//
// The allocator also asks for huge pages for a large array before anything touches it
// (dlfl/memory.h), so a fresh copy of a big mesh is backed by 2 MB pages like the arrays
// a step reserves itself.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "dlfl/memory.h"

namespace topmod {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  T* allocate(size_t n) {
    T* p = std::allocator<T>::allocate(n);
    advise_huge_pages(p, n * sizeof(T));  // a no-op under 4 MB
    return p;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;  // default-initialised: a plain record stays unset
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using RecordArray = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace topmod
