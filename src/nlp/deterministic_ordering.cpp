#include "nlp/deterministic_ordering.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>

extern "C" {
#include <scotch/scotch.h>
}

namespace musco {

std::mutex& orderingMutex() {
  static std::mutex mutex;
  return mutex;
}

void makeOrderingDeterministic() {
  static std::once_flag environment;
  std::call_once(environment, [] { setenv("SCOTCH_PTHREAD_NUMBER", "1", /*overwrite=*/0); });
  const std::lock_guard<std::mutex> lock(orderingMutex());
  SCOTCH_randomReset();
}

}  // namespace musco
