#!/usr/bin/env bash
# tools/sanitize.sh [ctest arguments…]
# Builds the whole suite with AddressSanitizer and UBSan (CMake preset `asan`: -O1 -g, in
# build-asan/, one job: the machine is shared) and runs it with ctest. Any ASan report, UBSan
# report (-fno-sanitize-recover: the test aborts) or leak fails the test that caused it.
# Suppressions, each justified in its file: tools/sanitize/lsan.supp, tools/sanitize/ubsan.supp.
# Example: tools/sanitize.sh -L io   (only the io tests)
#
# Two passes. The tests that import the sanitized Python extension module into the
# uninstrumented /usr/bin/python3 (label python, and the docs pages that do: README.md and
# docs/python.md, found by grep below) need the ASan runtime loaded before the interpreter, so
# the second pass preloads it (LD_PRELOAD=libasan, libubsan) and turns leak detection off there:
# with the runtime preloaded into every process of a page (bash, sed, the interpreter),
# LeakSanitizer reports the interpreter's and the shell's own allocations at exit, which are not
# ours. Every C++ path those tests reach is leak-checked in the first pass through the
# command-line tests. Every other docs page runs in the first pass: preloaded into chromium
# (docs/report.md's screenshot), the runtime made it hang past the 300 s block limit.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build-asan/CMakeCache.txt ] || cmake --preset asan > build-asan.log 2>&1 || { cat build-asan.log; exit 1; }
cmake --build --preset asan 2>&1 | tail -n 2
export ASAN_OPTIONS="check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitize/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="suppressions=$PWD/tools/sanitize/ubsan.supp:print_stacktrace=1:halt_on_error=1"
# Excluded, not suppressed: the SolverHeap tests measure glibc malloc's behaviour under mallopt
# (freed blocks reused without page faults, huge-page advice on the arena), and ASan replaces
# glibc's allocator with its own, so they cannot hold here (20481 faults on reuse, no advice).
pages=$(grep -l 'import musco\|PYTHONPATH=build/python' README.md docs/*.md |
  sed -e 's|^docs/||' -e 's|\.md$||' -e 's|^|^docs\\.|' -e 's|$|$|' | paste -sd'|')
status=0
ctest --test-dir build-asan -j2 --output-on-failure --timeout 1200 \
  -E "^SolverHeap\\.|$pages" -LE python "$@" || status=$?
runtime="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
LD_PRELOAD="$runtime" ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  ctest --test-dir build-asan -j2 --output-on-failure --timeout 1200 -R "$pages|^python_" "$@" ||
  status=$?
exit "$status"
