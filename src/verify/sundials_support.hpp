#pragma once
// internal, private to libmusco_verify.so's sources (includes SUNDIALS; never include it from a
// public header): what the CVODES and IDAS wrappers share.
//   - callbacks return SUNDIALS' convention: 0 success, > 0 recoverable (the integrator retries
//     with a smaller step: values not finite or not computable), < 0 fatal (an exception,
//     whose message is kept for the failure report);
//   - the error handler keeps SUNDIALS' last message instead of printing it to stderr;
//   - one failure sentence: solver, time reached, flag name, message, callback exception.
#include <fmt/format.h>
#include <sundials/sundials_types.h>

#include <cstdlib>
#include <exception>
#include <string>

#include "common/error.hpp"

namespace musco::internal {

/// `body` returns true on success; exceptions are stored in `error` and become fatal.
template <class Body>
int guardedCallback(std::string& error, Body&& body) {
  try {
    return body() ? 0 : 1;
  } catch (const std::exception& e) {
    error = e.what();
    return -1;
  }
}

/// SUNDIALS error handler; `data` is the std::string receiving the message.
inline void keepErrorMessage(int, const char* module, const char* function, char* message,
                             void* data) {
  *static_cast<std::string*>(data) = fmt::format("{}: {}: {}", module, function, message);
}

inline void checkFlag(const char* solver, int flag, const char* call) {
  if (flag < 0) throw Error(fmt::format("{}: {} failed with flag {}", solver, call, flag));
}

/// `flagName` is the malloc'ed string of CVodeGetReturnFlagName / IDAGetReturnFlagName.
inline std::string describeFailure(const char* solver, double reached, char* flagName,
                                   const std::string& message, const std::string& callbackError) {
  std::string out = fmt::format("{} stopped at t = {} with {}{}{}", solver, reached, flagName,
                                message.empty() ? "" : ": " + message,
                                callbackError.empty() ? "" : " (" + callbackError + ")");
  std::free(flagName);
  return out;
}

}  // namespace musco::internal
