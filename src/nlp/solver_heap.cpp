#include "nlp/solver_heap.hpp"

#include <cstdint>
#include <cstdlib>
#include <mutex>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define MUSCO_GLIBC_HEAP 1
#endif

namespace musco {

namespace {

bool tuneHeap() {
#ifdef MUSCO_GLIBC_HEAP
  constexpr int kThreshold = 1 << 30;  // mallopt takes an int
  mallopt(M_MMAP_THRESHOLD, kThreshold);
  mallopt(M_TRIM_THRESHOLD, kThreshold);
  void* block = std::malloc(kHeapReserveBytes);
  if (!block) return false;
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const auto end = begin + kHeapReserveBytes;
  // Only a reserve on the main (brk) heap survives free(); an mmap()ed block would be unmapped.
  const auto brk = reinterpret_cast<std::uintptr_t>(sbrk(0));
  bool advised = false;
  if (end <= brk) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = end & ~(kHuge - 1);
    if (last > first)
      advised = madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0;
  }
  std::free(block);
  return advised;
#else
  return false;
#endif
}

}  // namespace

bool prepareSolverHeap() {
  static std::once_flag once;
  static bool advised = false;
  std::call_once(once, [] { advised = tuneHeap(); });
  return advised;
}

}  // namespace musco
