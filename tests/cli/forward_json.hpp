#pragma once
// Reading the "forward" section of a `musco verify` report (verify/forward_simulation.hpp).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace musco::test {

/// max over the entries of |forward[key][name]| (null counts as +∞).
inline double worstAbs(const nlohmann::json& forward, const std::string& key) {
  double worst = 0;
  for (const auto& [name, v] : forward.at(key).items())
    worst = std::max(worst, v.is_null() ? INFINITY : std::abs(v.get<double>()));
  return worst;
}

/// max over the entries of |forward[key][name]| whose name ends with `suffix` ("/value",
/// "/speed", "/activation"…; null counts as +∞).
inline double worstAbsOf(const nlohmann::json& forward, const std::string& key,
                         const std::string& suffix) {
  double worst = 0;
  for (const auto& [name, v] : forward.at(key).items())
    if (name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      worst = std::max(worst, v.is_null() ? INFINITY : std::abs(v.get<double>()));
  return worst;
}

/// min over the non-null entries of forward[key][name] (+∞ if all are null).
inline double earliest(const nlohmann::json& forward, const std::string& key) {
  double first = INFINITY;
  for (const auto& [name, v] : forward.at(key).items())
    if (!v.is_null()) first = std::min(first, v.get<double>());
  return first;
}

}  // namespace musco::test
