// One MUMPS call at a time in this process, so that solves in several Python threads are safe.
//
// Why: Debian 12's MUMPS 5.5.1 (libdmumps_seq) keeps state in Fortran module variables: two
// solves factorizing at the same time in two threads aborted the interpreter with
// "PB allocation in DMUMPS_LOAD_INIT" (seen here with a 4-thread pool). Ipopt calls MUMPS
// through the one C entry point dmumps_c; this module defines dmumps_c itself (exported), and
// since Python loads the module with its dependencies as one group, Ipopt's reference binds to
// this definition first, which takes a mutex and forwards to libdmumps_seq's.
// SCOTCH's random generator is global too (nlp/deterministic_ordering.hpp): the lock is that
// file's orderingMutex(), which every solve's reset also takes, and the generator is reset
// before every analysis inside it, so that each ordering is the one a lone solve computes
// (without this, 2 of 6 four-thread runs differed from serial runs in the last bit).
// The cost: the MUMPS part of concurrent solves (most of Ipopt's time) runs one at a time;
// the rest (precompute, function and derivative evaluations) runs in parallel. docs/python.md.
#include <dlfcn.h>
#include <dmumps_c.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "nlp/deterministic_ordering.hpp"

extern "C" {
#include <scotch/scotch.h>
}

namespace {

using DmumpsEntry = void (*)(DMUMPS_STRUC_C*);

DmumpsEntry findMumps() {
  // The library Ipopt linked (already loaded), else the next definition after this one.
  void* entry = nullptr;
  if (void* library = dlopen("libdmumps_seq-5.5.so", RTLD_NOW | RTLD_NOLOAD))
    entry = dlsym(library, "dmumps_c");
  if (entry == nullptr) entry = dlsym(RTLD_NEXT, "dmumps_c");
  if (entry == nullptr) {
    std::fprintf(stderr, "musco: internal error: MUMPS's dmumps_c not found (%s)\n", dlerror());
    std::abort();
  }
  return reinterpret_cast<DmumpsEntry>(entry);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void dmumps_c(DMUMPS_STRUC_C* id) {
  static const DmumpsEntry mumps = findMumps();
  const std::lock_guard<std::mutex> lock(musco::orderingMutex());
  // job 1: analysis; 4: analysis + factorization; 6: analysis + factorization + solve.
  if (id->job == 1 || id->job == 4 || id->job == 6) SCOTCH_randomReset();
  mumps(id);
}
