#pragma once
// The Python handle of a prepared inverse problem (inverse.cpp makes it, verify.cpp and the
// Solution it returns keep it alive).
#include <memory>

#include "inverse/inverse_pipeline.hpp"

namespace musco::python {

struct PreparedCase {
  std::unique_ptr<InverseCase> c;
};

}  // namespace musco::python
