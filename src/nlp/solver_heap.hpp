#pragma once
// Keeps the memory MUMPS and Ipopt allocate cheap to touch (glibc on Linux; a no-op elsewhere).
//
// Why: on this kind of (virtualised) machine a minor page fault costs 11–14 µs per 4 KiB page
// (first touch of 64 MiB: 190–230 ms; 0.5 µs per 4 KiB with transparent huge pages). A
// rajagopal80 `musco inverse` touched ~17 000 fresh pages (17 000 faults, most in the MUMPS
// analysis and its first two factorizations), i.e. ~0.2 s of kernel time in a ~0.95 s run.
//
// What: once per process,
//   1. mallopt(M_MMAP_THRESHOLD, 1 GiB) and mallopt(M_TRIM_THRESHOLD, 1 GiB): large blocks come
//      from the main heap and freed memory stays mapped, so a later factorization reuses pages
//      that are already faulted in instead of fresh mmap()s;
//   2. grows the main heap by kHeapReserveBytes (malloc + free: address space only, nothing is
//      touched) and marks it madvise(MADV_HUGEPAGE), so the blocks later carved from it fault in
//      2 MiB at a time where the kernel allows transparent huge pages ("madvise" or "always").
// The cost: the process keeps its peak heap until it exits (fine for a command-line solve) and
// resident memory grows in 2 MiB steps. Measured in ipopt_solver.cpp's comments.
#include <cstddef>

namespace musco {

constexpr std::size_t kHeapReserveBytes = std::size_t{256} << 20;

/// Idempotent and thread-safe; returns true when the huge-page advice was applied to a heap
/// reserve (false: not glibc/Linux, or the reserve could not be placed on the main heap).
bool prepareSolverHeap();

}  // namespace musco
