/* Factorizes KKT dumps (kkt_dump.h) with MUMPS outside the solve, under the controls Ipopt had
 * set, for tools/bench/kkt_levers.py: what one factorization of a reshaped KKT system would cost
 * before any of musco is rewritten to produce it. For each file: one analysis (MUMPS job 1) and
 * R numerical factorizations (job 2) of the same values and R back-solves (job 3, a right-hand
 * side of ones), timed, after one untimed analysis and factorization of the same file: the
 * first touch of fresh memory costs 11–14 µs a page on this kind of virtualised machine, which
 * made the first file of a run look 25–35 % slower to analyse and 3x slower to factorize than
 * the same matrix measured second (malloc's heap is kept, as musco's solver_heap does). Prints
 *   FILE n nz analysis_s factorization_median_s solve_median_s Mflop factor_entries
 *        largest_front negative_pivots delayed_pivots
 * (RINFOG(3), INFOG(9), INFOG(11), INFOG(12), INFOG(13)). Usage:
 *   kkt_factor_bench [-r R] [-o ORDER] FILE...     ORDER: ICNTL(7), default the dump's */
#include <dmumps_c.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kkt_dump.h"

static int byValue(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double median(double* times, int n) {
  qsort(times, n, sizeof(double), byValue);
  return n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* One analysis and `repeats` factorizations and back-solves of `d`; the times go to the
 * arrays (NULL: untimed). Returns MUMPS's INFOG(1) and leaves the instance in `m`. */
static int run(const KktDump* d, int order, int repeats, DMUMPS_STRUC_C* m, double* analysis,
               double* times, double* solves) {
  memset(m, 0, sizeof *m);
  m->sym = 2;
  m->par = 1;
  m->job = -1;
  m->comm_fortran = -987654; /* USE_COMM_WORLD of the sequential library */
  dmumps_c(m);
  memcpy(m->icntl, d->icntl, sizeof d->icntl);
  memcpy(m->cntl, d->cntl, sizeof d->cntl);
  m->icntl[0] = m->icntl[1] = m->icntl[2] = -1; /* silent */
  m->icntl[3] = 0;
  if (order >= 0) m->icntl[6] = order;
  m->n = d->n;
  m->nz = (int)d->nz;
  m->nnz = d->nz;
  m->irn = d->irn;
  m->jcn = d->jcn;
  m->a = d->a;
  double start = now();
  m->job = 1;
  dmumps_c(m);
  if (analysis) *analysis = now() - start;
  int status = m->infog[0];
  for (int r = 0; r < repeats && status >= 0; ++r) {
    start = now();
    m->job = 2;
    dmumps_c(m);
    if (times) times[r] = now() - start;
    status = m->infog[0];
  }
  double* rhs = malloc(sizeof(double) * d->n);
  for (int r = 0; r < repeats && status >= 0; ++r) {
    for (int i = 0; i < d->n; ++i) rhs[i] = 1.0;
    m->rhs = rhs;
    start = now();
    m->job = 3;
    dmumps_c(m);
    if (solves) solves[r] = now() - start;
    status = m->infog[0];
  }
  free(rhs);
  return status;
}

static int bench(const char* path, int repeats, int order) {
  KktDump d;
  if (kktDumpRead(path, &d) != 0) {
    fprintf(stderr, "kkt_factor_bench: %s: not a readable KKT dump\n", path);
    return 1;
  }
  DMUMPS_STRUC_C m;
  int status = run(&d, order, 1, &m, NULL, NULL, NULL); /* warm-up: the memory touched once */
  m.job = -2;
  dmumps_c(&m);
  double analysis = 0;
  double* times = malloc(sizeof(double) * repeats);
  double* solves = malloc(sizeof(double) * repeats);
  if (status >= 0) status = run(&d, order, repeats, &m, &analysis, times, solves);
  if (status < 0) {
    fprintf(stderr, "kkt_factor_bench: %s: MUMPS error INFOG(1) = %d, INFOG(2) = %d\n", path,
            status, m.infog[1]);
  } else {
    printf("%s %d %lld %.6f %.6f %.6f %.2f %d %d %d %d\n", path, d.n, (long long)d.nz, analysis,
           median(times, repeats), median(solves, repeats), m.rinfog[2] / 1e6, m.infog[8],
           m.infog[10], m.infog[11], m.infog[12]);
  }
  m.job = -2;
  dmumps_c(&m);
  free(times);
  free(solves);
  free(d.irn);
  free(d.jcn);
  free(d.a);
  return status < 0;
}

int main(int argc, char** argv) {
  /* Freed memory stays mapped, so that what the warm-up touched is reused (solver_heap.hpp). */
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  int repeats = 9, order = -1, failed = 0, i = 1;
  for (; i < argc && argv[i][0] == '-'; i += 2) {
    if (i + 1 >= argc) break;
    if (strcmp(argv[i], "-r") == 0)
      repeats = atoi(argv[i + 1]);
    else if (strcmp(argv[i], "-o") == 0)
      order = atoi(argv[i + 1]);
    else
      break;
  }
  if (i >= argc || repeats < 1) {
    fprintf(stderr, "usage: kkt_factor_bench [-r R] [-o ORDER] FILE...\n");
    return 2;
  }
  for (; i < argc; ++i) failed |= bench(argv[i], repeats, order);
  return failed;
}
