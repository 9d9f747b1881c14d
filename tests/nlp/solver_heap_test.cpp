// prepareSolverHeap: freed blocks stay mapped (a second factorization-sized block faults no
// new pages), and the heap reserve carries the huge-page advice where the kernel offers it.
#include "nlp/solver_heap.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace musco::testing {
namespace {

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Faults taken while writing every byte of a fresh malloc'd block of `bytes`.
long faultsToTouch(std::size_t bytes, bool keep = false) {
  const long before = minorFaults();
  auto* block = static_cast<char*>(std::malloc(bytes));
  EXPECT_NE(block, nullptr);
  std::memset(block, 1, bytes);
  const long faults = minorFaults() - before;
  EXPECT_EQ(block[bytes - 1], 1);
  if (!keep) std::free(block);
  return faults;
}

bool transparentHugePagesOffered() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  return line.find("[always]") != std::string::npos || line.find("[madvise]") != std::string::npos;
}

TEST(SolverHeap, FreedBlocksAreReusedWithoutNewPageFaults) {
  const bool advised = prepareSolverHeap();
  EXPECT_EQ(prepareSolverHeap(), advised);               // idempotent
  constexpr std::size_t kBytes = std::size_t{64} << 20;  // a rajagopal80 MUMPS workspace
  const long pages = static_cast<long>(kBytes / 4096);
  const long first = faultsToTouch(kBytes);
  const long second = faultsToTouch(kBytes);
  std::printf("64 MiB block: %ld faults on first touch, %ld on reuse (%ld pages of 4 KiB)\n", first,
              second, pages);
  // Without the thresholds glibc mmap()s and unmaps such a block: every page faults again.
  EXPECT_LT(second, pages / 100);
}

TEST(SolverHeap, ReserveCarriesHugePageAdviceWhenTheKernelOffersIt) {
#if defined(__GLIBC__) && defined(__linux__)
  const bool offered = transparentHugePagesOffered();
  std::printf("transparent huge pages offered: %s, advice applied: %s\n", offered ? "yes" : "no",
              prepareSolverHeap() ? "yes" : "no");
  if (offered) {
    EXPECT_TRUE(prepareSolverHeap());
  }
#else
  GTEST_SKIP() << "glibc on Linux only";
#endif
}

}  // namespace
}  // namespace musco::testing
