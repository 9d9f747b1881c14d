/* The KKT dump that tools/bench/mumps_phase_timer.c writes and tools/bench/kkt_factor_bench.c and
 * tools/bench/kkt_levers.py read: one matrix as MUMPS received it for a numerical factorization,
 * with the controls Ipopt had set, so it can be factorized again outside the solve.
 * Little-endian binary:
 *   char magic[4] = "KKT1"; int32 n; int64 nz; int32 icntl[60]; double cntl[15];
 *   int32 irn[nz]; int32 jcn[nz]; double a[nz]      (1-based triplets, one triangle) */
#pragma once
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kKktIcntl = 60, kKktCntl = 15 };

static int kktDumpWrite(const char* path, int n, int64_t nz, const int* icntl, const double* cntl,
                        const int* irn, const int* jcn, const double* a) {
  FILE* f = fopen(path, "wb");
  if (!f) return -1;
  int32_t n32 = n;
  int ok = fwrite("KKT1", 1, 4, f) == 4 && fwrite(&n32, 4, 1, f) == 1 &&
           fwrite(&nz, 8, 1, f) == 1 && fwrite(icntl, 4, kKktIcntl, f) == kKktIcntl &&
           fwrite(cntl, 8, kKktCntl, f) == kKktCntl && fwrite(irn, 4, nz, f) == (size_t)nz &&
           fwrite(jcn, 4, nz, f) == (size_t)nz && fwrite(a, 8, nz, f) == (size_t)nz;
  return (fclose(f) == 0 && ok) ? 0 : -1;
}

typedef struct {
  int n;
  int64_t nz;
  int icntl[kKktIcntl];
  double cntl[kKktCntl];
  int *irn, *jcn;
  double* a;
} KktDump;

/* 0 on success; the arrays are malloc'ed. */
static int kktDumpRead(const char* path, KktDump* d) {
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  char magic[4];
  int32_t n32;
  int ok = fread(magic, 1, 4, f) == 4 && memcmp(magic, "KKT1", 4) == 0 &&
           fread(&n32, 4, 1, f) == 1 && fread(&d->nz, 8, 1, f) == 1 && d->nz > 0 &&
           fread(d->icntl, 4, kKktIcntl, f) == kKktIcntl &&
           fread(d->cntl, 8, kKktCntl, f) == kKktCntl;
  d->n = n32;
  d->irn = ok ? malloc(4 * d->nz) : NULL;
  d->jcn = ok ? malloc(4 * d->nz) : NULL;
  d->a = ok ? malloc(8 * d->nz) : NULL;
  ok = ok && d->irn && d->jcn && d->a && fread(d->irn, 4, d->nz, f) == (size_t)d->nz &&
       fread(d->jcn, 4, d->nz, f) == (size_t)d->nz && fread(d->a, 8, d->nz, f) == (size_t)d->nz;
  fclose(f);
  return ok ? 0 : -1;
}
