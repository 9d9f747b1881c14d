#pragma once
// Options from Python keyword dicts: the command line's long names with '_' for '-', each cast
// to its C++ type with a TypeError naming the option and what it takes.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "cli/inverse_cli.hpp"

namespace musco::python {

/// What an option of type T takes, for messages.
template <class T>
struct Expected {
  static constexpr const char* text = "a number";  // double, std::optional<double>
};
template <>
struct Expected<int> {
  static constexpr const char* text = "an integer";
};
template <>
struct Expected<bool> {
  static constexpr const char* text = "True or False";
};
template <>
struct Expected<std::string> {
  static constexpr const char* text = "a string";
};
template <>
struct Expected<std::vector<std::string>> {
  static constexpr const char* text = "a list of strings";
};
template <>
struct Expected<std::vector<double>> {
  static constexpr const char* text = "a list of numbers";
};

template <class T>
inline void take(const pybind11::dict& d, const char* key, T& target) {
  if (!d.contains(key) || d[key].is_none()) return;
  try {
    target = d[key].cast<T>();
  } catch (const pybind11::cast_error&) {
    throw pybind11::type_error(std::string(key) + "=" + pybind11::repr(d[key]).cast<std::string>() +
                               ": expected " + Expected<T>::text);
  }
}

/// The inverse problem's options (model, data, window, muscles, reserves, transcription,
/// tolerances) from a dict, as `musco inverse` reads them.
cli::InverseProblemOptions inverseOptionsFrom(const pybind11::dict& d);

}  // namespace musco::python
