#pragma once
// Human-readable summary goes to stdout; progress and warnings go to stderr.
// --quiet silences progress (never warnings or errors).
#include <fmt/format.h>

#include <cstdio>
#include <string>

namespace musco {

void setQuiet(bool quiet);
bool isQuiet();

template <typename... Args>
void progress(fmt::format_string<Args...> f, Args&&... args) {
  if (!isQuiet()) fmt::print(stderr, "{}\n", fmt::format(f, std::forward<Args>(args)...));
}

template <typename... Args>
void warning(fmt::format_string<Args...> f, Args&&... args) {
  fmt::print(stderr, "warning: {}\n", fmt::format(f, std::forward<Args>(args)...));
}

/// A warning printed only the first time this exact text is warned in the process: for what a
/// file says, which every load of the same file would repeat (`musco calibrate` loads the model
/// once per trial, `--emg-compare` twice). Thread-safe.
void warningOnce(const std::string& text);

}  // namespace musco
