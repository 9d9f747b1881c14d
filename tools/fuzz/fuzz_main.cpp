// libFuzzer entry point of one target, chosen at compile time (MUSCO_FUZZ_TARGET, see
// tools/fuzz/CMakeLists.txt); the bodies are shared with the regression test
// (tests/fuzz/fuzz_targets.hpp).
#include <cstdlib>

#include "../../tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const musco::fuzz::FuzzBody body = musco::fuzz::fuzzBody(MUSCO_FUZZ_TARGET);
  if (!body) std::abort();
  body(data, size);
  return 0;
}
