#pragma once
// How the big arrays of a mesh get their memory.
//
// A remeshing step of a 400k-face mesh writes 150-200 MB of fresh records. Left to the
// defaults, the C library maps every array of more than 32 MB freshly from the kernel and
// unmaps it when it is freed, so each step pays the kernel for zeroing every page again
// (20-30% of a Catmull-Clark step, more than the step's own arithmetic on an idle
// machine). Two remedies, both only hints that change no result:
//   - advise_huge_pages: back one large array with 2 MB pages (hundreds of page faults
//     instead of tens of thousands);
//   - retain_freed_memory: a process-wide policy the programs (topmod, topmod-cli, the
//     benchmarks) set at start-up, under which big arrays come from the heap and freed
//     memory stays with the process, up to a cap, so the next step of an interactive
//     session, of `levels=N` or of a pipeline reuses pages that are already mapped.
#include <cstddef>
#include <cstdint>

namespace topmod {

// Asks the kernel to back [data, data + bytes) with transparent huge pages (Linux, when
// the system leaves them to madvise). Arrays under 4 MB are left alone.
void advise_huge_pages(const void* data, size_t bytes);

// Has the kernel map (and zero) every page of [data, data + bytes) now, ready to be written,
// as the first writes would one page fault at a time (Linux 5.14+, MADV_POPULATE_WRITE;
// elsewhere, or when refused, nothing happens and the writes fault the pages in later).
// Only the whole pages inside the range are touched, and no byte is written: another
// thread may call it on an array the owner writes only after it has returned.
void populate_for_writing(const void* data, size_t bytes);

// The part of [data, data + bytes) that advise_huge_pages hands to the kernel: the whole
// 2 MB pages inside it (never a byte outside, which may belong to a neighbour), empty
// (begin == end) for an array under 4 MB.
struct AddressRange {
  uintptr_t begin = 0, end = 0;
};
AddressRange whole_huge_pages(const void* data, size_t bytes);

// Keeps up to `keep_bytes` of freed memory mapped in the process instead of returning it
// to the system at once (glibc: large blocks from the heap, trim threshold raised).
// Returns false where the C library offers no such control. Call once, before the
// first big allocation; memory beyond the cap is still returned.
bool retain_freed_memory(size_t keep_bytes = size_t(1) << 30);

}  // namespace topmod
