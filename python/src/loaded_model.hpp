#pragma once
// The Python handle of a model read and edited by load_model (model.cpp); analysis.cpp
// computes with it.
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco::python {

struct LoadedModel {
  ModelSpec spec;
  std::vector<std::string> notes;  ///< what the edits did (reserves added and skipped)
};

}  // namespace musco::python
