/* A timer around MUMPS for tools/bench/mumps_phases.py: preloaded into `musco`
 * (LD_PRELOAD), it defines dmumps_c, the one entry point through which Ipopt calls MUMPS, times
 * every call and forwards it to the real library (dlsym RTLD_NEXT). At exit it writes one line
 * per phase to the file named by MUSCO_MUMPS_TIMES:
 *   analysis|factorization|solve <calls> <total s> <median s> <max front> <flops> <entries>
 *     <largest number of delayed pivots>
 * (MUMPS's own figures, INFOG(11), RINFOG(3), INFOG(9) and INFOG(13), from the last
 * factorization). Not part of musco: a measuring tool, so a phase's floor is measured, not
 * guessed.
 * With MUSCO_MUMPS_DUMP=FILE and MUSCO_MUMPS_DUMP_AT=K it also writes the matrix of the K-th
 * factorization (1-based) and the MUMPS controls Ipopt set for it, for tools/bench/kkt_levers.py
 * (kkt_dump.h: the format). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <dmumps_c.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kkt_dump.h"

enum { kAnalysis, kFactorization, kSolve, kPhases, kMaxCalls = 4096 };
static const char* const kNames[kPhases] = {"analysis", "factorization", "solve"};
static double g_times[kPhases][kMaxCalls];
static int g_calls[kPhases];
static int g_maxFront, g_entries, g_delayed;
static double g_flops;

static void maybeDump(const DMUMPS_STRUC_C* p, int factorization) {
  const char* path = getenv("MUSCO_MUMPS_DUMP");
  const char* at = getenv("MUSCO_MUMPS_DUMP_AT");
  if (!path || !at || atoi(at) != factorization) return;
  if (kktDumpWrite(path, p->n, p->nz > 0 ? (int64_t)p->nz : p->nnz, p->icntl, p->cntl, p->irn,
                   p->jcn, p->a) != 0)
    fprintf(stderr, "mumps_phase_timer: cannot write %s\n", path);
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

void dmumps_c(DMUMPS_STRUC_C* p) {
  static void (*real)(DMUMPS_STRUC_C*) = NULL;
  if (!real) real = (void (*)(DMUMPS_STRUC_C*))dlsym(RTLD_NEXT, "dmumps_c");
  const int job = p->job;
  if (job == 2) maybeDump(p, g_calls[kFactorization] + 1);
  const double start = now();
  real(p);
  const double seconds = now() - start;
  const int phase = job == 1 ? kAnalysis : job == 2 ? kFactorization : job == 3 ? kSolve : -1;
  if (phase < 0 || g_calls[phase] >= kMaxCalls) return;
  g_times[phase][g_calls[phase]++] = seconds;
  if (phase == kFactorization) {
    g_maxFront = p->infog[10];
    g_entries = p->infog[8];
    g_flops = p->rinfog[2];
    if (p->infog[12] > g_delayed) g_delayed = p->infog[12];
  }
}

static int byValue(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

__attribute__((destructor)) static void report(void) {
  const char* path = getenv("MUSCO_MUMPS_TIMES");
  FILE* out = path ? fopen(path, "w") : NULL;
  if (!out) return;
  for (int k = 0; k < kPhases; ++k) {
    const int n = g_calls[k];
    double total = 0;
    for (int i = 0; i < n; ++i) total += g_times[k][i];
    qsort(g_times[k], n, sizeof(double), byValue);
    const double median =
        n ? (n % 2 ? g_times[k][n / 2] : 0.5 * (g_times[k][n / 2 - 1] + g_times[k][n / 2])) : 0;
    fprintf(out, "%s %d %.6f %.6f %d %.6g %d %d\n", kNames[k], n, total, median, g_maxFront,
            g_flops, g_entries, g_delayed);
  }
  fclose(out);
}
