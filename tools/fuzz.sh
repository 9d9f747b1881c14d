#!/usr/bin/env bash
# tools/fuzz.sh TARGET SECONDS [libFuzzer options…]
# Builds one libFuzzer target (table, external_loads, osim_model, force_set, setup_file) with
# clang++-14 -O1 -g -fsanitize=fuzzer,address,undefined in build-fuzz/ (one job: the machine is
# shared) and runs it for SECONDS on a corpus seeded from data/, models/, examples/ and
# tools/fuzz/seeds/, with the target's dictionary from tools/fuzz/dict/. The corpus grows in
# build-fuzz/corpus/TARGET; a failing input is written to build-fuzz/crashes/TARGET/. Copy it to
# tests/fuzz/regressions/TARGET/ once fixed, so that the normal suite replays it.
# Not part of the normal build or tests. Needs clang-14 and libclang-rt-14-dev (libFuzzer).
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: tools/fuzz.sh TARGET SECONDS [libFuzzer options]}
seconds=${2:?usage: tools/fuzz.sh TARGET SECONDS [libFuzzer options]}
shift 2
case "$target" in
  table | external_loads | osim_model | force_set | setup_file) ;;
  *) echo "unknown target '$target' (table, external_loads, osim_model, force_set, setup_file)" >&2
     exit 2 ;;
esac

# Release flags would add -DNDEBUG, which breaks Simbody's headers (platform.md trap 1).
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
if [ ! -f build-fuzz/CMakeCache.txt ]; then
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DBUILD_TESTING=OFF -DMUSCO_FUZZ=ON > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
fi
cmake --build build-fuzz --target "fuzz_$target" -j1 2>&1 | tail -n 2

corpus=build-fuzz/corpus/$target
crashes=build-fuzz/crashes/$target
mkdir -p "$corpus" "$crashes"
seed() { # seed FILE [LINES]: a copy, or its first LINES lines, named by content
  local tmp; tmp=$(mktemp)
  if [ -n "${2:-}" ]; then head -n "$2" "$1" > "$tmp"; else cp "$1" "$tmp"; fi
  mv "$tmp" "$corpus/seed-$(sha1sum "$tmp" | cut -c1-16)"
}
case "$target" in
  table) for f in $(find data -name '*.sto' -o -name '*.mot'); do seed "$f" 30; done ;;
  external_loads) for f in $(grep -l '<ExternalLoads' -r data); do seed "$f"; done ;;
  osim_model) for f in $(find models data -name '*.osim'); do seed "$f"; done ;;
  force_set) for f in $(grep -l '<ForceSet' -r data --include='*.xml'); do seed "$f"; done ;;
  setup_file) for f in examples/*.toml; do seed "$f"; done ;;
esac
if [ -d "tools/fuzz/seeds/$target" ]; then
  for f in "tools/fuzz/seeds/$target"/*; do seed "$f"; done
fi
dict=tools/fuzz/dict/$target.dict
[ "$target" = osim_model ] || [ "$target" = force_set ] && dict=tools/fuzz/dict/osim.dict

# Leak detection stays on: a leak per input is a finding too.
ASAN_OPTIONS=${ASAN_OPTIONS:-} UBSAN_OPTIONS=print_stacktrace=1 \
  "build-fuzz/fuzz_$target" -max_total_time="$seconds" -dict="$dict" -rss_limit_mb=2048 \
    -timeout=20 -max_len=400000 -artifact_prefix="$crashes/" -print_final_stats=1 "$@" "$corpus"
