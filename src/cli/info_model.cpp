// Placeholder: replaced once the .osim reader lands.
#include "cli/info_model.hpp"

#include "common/error.hpp"

namespace musco::cli {

int printModelInfo(const std::string& path) {
  throw Error(path +
              ": model files are supported by `musco info` once the model reader lands "
              "(not yet supported)");
}

}  // namespace musco::cli
