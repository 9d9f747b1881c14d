// `musco info MODEL.osim`: read the model as the solvers would and print its summary, including
// what was skipped (never a silent drop).
#include "cli/info_model.hpp"

#include <iostream>

#include "cli/command_registry.hpp"
#include "io/model_summary.hpp"
#include "io/osim_reader.hpp"

namespace musco::cli {

int printModelInfo(const std::string& path) {
  const ModelSpec spec = readOsim(path);
  printModelSummary(spec, std::cout);
  return kSuccess;
}

}  // namespace musco::cli
