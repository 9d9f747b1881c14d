// MUMPS from several Python threads at once: one copy of the MUMPS library per concurrent
// solver instance.
//
// Why: Debian 12's MUMPS 5.5.1 (libdmumps_seq) keeps state in Fortran module variables: two
// solves factorizing at the same time in two threads aborted the interpreter with
// "PB allocation in DMUMPS_LOAD_INIT" (seen here with a 4-thread pool). A mutex around every
// call made that safe but left the threads little to overlap (MUMPS is most of Ipopt's time).
//
// What: Ipopt calls MUMPS through one C entry point, dmumps_c. This module defines dmumps_c
// itself (exported); Python loads the module with its dependencies as one group, so Ipopt's
// reference binds to this definition first. A solver instance (job −1 … job −2, one per Ipopt
// linear solver) is given a MUMPS copy no other live instance uses: copy 0 is the library Ipopt
// linked; further copies are loaded with dlmopen(LM_ID_NEWLM), each in a link-map namespace of
// its own with its own module variables, libgfortran, BLAS and SCOTCH (at most kMaxCopies; if
// no copy can be added, instances share the least used one). Every call of an instance goes to
// its copy under that copy's own mutex (uncontended unless copies are shared), so instances in
// different threads factorize in parallel.
//
// Same bits as a lone solve: SCOTCH's random generator is global per copy
// (nlp/deterministic_ordering.hpp). Every analysis resets its copy's generator first (copy 0
// under orderingMutex(), which every solve's own reset also takes), and every copy orders on
// one thread (SCOTCH_PTHREAD_NUMBER=1 in the copy's own environment): each ordering is the one a
// lone solve computes (tests/test_threads.py compares 4 concurrent trials with serial ones).
#include <dlfcn.h>
#include <dmumps_c.h>
#include <malloc.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "nlp/deterministic_ordering.hpp"

extern "C" {
#include <scotch/scotch.h>
}

namespace {

using DmumpsEntry = void (*)(DMUMPS_STRUC_C*);
using ResetEntry = void (*)();

constexpr int kMaxCopies = 8;  // glibc allows 16 link-map namespaces in all
constexpr const char* kLibrary = "libdmumps_seq-5.5.so";

struct MumpsCopy {
  DmumpsEntry solve = nullptr;
  ResetEntry resetRandom = nullptr;  ///< this copy's SCOTCH_randomReset (null for copy 0)
  int users = 0;                     ///< live instances on this copy
  std::mutex calls;                  ///< one call at a time on this copy
};

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "musco: internal error: %s (%s)\n", what, dlerror());
  std::abort();
}

/// Copy 0: the library Ipopt linked (already loaded), else the next definition after this one.
void linkCopy(MumpsCopy& copy) {
  void* entry = nullptr;
  if (void* library = dlopen(kLibrary, RTLD_NOW | RTLD_NOLOAD)) entry = dlsym(library, "dmumps_c");
  if (entry == nullptr) entry = dlsym(RTLD_NEXT, "dmumps_c");
  if (entry == nullptr) fail("MUMPS's dmumps_c not found");
  copy.solve = reinterpret_cast<DmumpsEntry>(entry);
}

/// A fresh copy in a namespace of its own, set up as musco sets up copy 0 (one SCOTCH thread;
/// large blocks kept on the heap, nlp/solver_heap.hpp). False if the loader refuses.
bool loadCopy(MumpsCopy& copy) {
  void* library = dlmopen(LM_ID_NEWLM, kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) return false;
  void* solve = dlsym(library, "dmumps_c");
  void* reset = dlsym(library, "SCOTCH_randomReset");
  auto* setenvInCopy =
      reinterpret_cast<int (*)(const char*, const char*, int)>(dlsym(library, "setenv"));
  auto* malloptInCopy = reinterpret_cast<int (*)(int, int)>(dlsym(library, "mallopt"));
  if (solve == nullptr || reset == nullptr || setenvInCopy == nullptr) return false;
  const char* threads = std::getenv("SCOTCH_PTHREAD_NUMBER");
  setenvInCopy("SCOTCH_PTHREAD_NUMBER", threads ? threads : "1", 1);
  if (malloptInCopy) {
    malloptInCopy(M_MMAP_THRESHOLD, 1 << 30);
    malloptInCopy(M_TRIM_THRESHOLD, 1 << 30);
  }
  copy.solve = reinterpret_cast<DmumpsEntry>(solve);
  copy.resetRandom = reinterpret_cast<ResetEntry>(reset);
  return true;
}

class MumpsCopies {
 public:
  /// Assigns a copy to instance `id` (job −1): a free one, else a new one, else the least used.
  MumpsCopy& acquire(const DMUMPS_STRUC_C* id) {
    const std::lock_guard<std::mutex> lock(mutex_);
    MumpsCopy* chosen = nullptr;
    for (MumpsCopy& c : copies_)
      if (c.users == 0) {
        chosen = &c;
        break;
      }
    if (chosen == nullptr && copies_.empty()) {
      linkCopy(copies_.emplace_back());
      chosen = &copies_.back();
    }
    if (chosen == nullptr && static_cast<int>(copies_.size()) < kMaxCopies && !loadFailed_) {
      if (loadCopy(copies_.emplace_back())) {
        chosen = &copies_.back();
      } else {
        copies_.pop_back();
        loadFailed_ = true;
      }
    }
    if (chosen == nullptr)
      for (MumpsCopy& c : copies_)
        if (chosen == nullptr || c.users < chosen->users) chosen = &c;
    ++chosen->users;
    owner_[id] = chosen;
    return *chosen;
  }
  MumpsCopy& copyOf(const DMUMPS_STRUC_C* id) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = owner_.find(id);
    if (it == owner_.end()) fail("a MUMPS instance that was never initialised");
    return *it->second;
  }
  /// After job −2.
  void release(const DMUMPS_STRUC_C* id) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = owner_.find(id);
    if (it == owner_.end()) return;
    --it->second->users;
    owner_.erase(it);
  }
  bool isLinkedCopy(const MumpsCopy& copy) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return &copy == &copies_.front();
  }

 private:
  std::mutex mutex_;
  std::deque<MumpsCopy> copies_;  // a deque: references stay valid as copies are added
  std::unordered_map<const DMUMPS_STRUC_C*, MumpsCopy*> owner_;
  bool loadFailed_ = false;
};

MumpsCopies& mumpsCopies() {
  static MumpsCopies copies;
  return copies;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void dmumps_c(DMUMPS_STRUC_C* id) {
  MumpsCopies& copies = mumpsCopies();
  MumpsCopy& copy = id->job == -1 ? copies.acquire(id) : copies.copyOf(id);
  const bool linked = copies.isLinkedCopy(copy);
  // job 1: analysis; 4: analysis + factorization; 6: analysis + factorization + solve.
  const bool analysis = id->job == 1 || id->job == 4 || id->job == 6;
  {
    const std::lock_guard<std::mutex> calls(copy.calls);
    // Copy 0's SCOTCH is the one every solve resets at its start (makeOrderingDeterministic).
    std::unique_lock<std::mutex> ordering(musco::orderingMutex(), std::defer_lock);
    if (analysis && linked) {
      ordering.lock();
      SCOTCH_randomReset();
    } else if (analysis) {
      copy.resetRandom();
    }
    copy.solve(id);
  }
  if (id->job == -2) copies.release(id);
}
