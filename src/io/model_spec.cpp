#include "io/model_spec.hpp"

#include <fmt/format.h>

#include "common/log.hpp"

namespace musco {

void warnNotModelled(const ModelSpec& spec) {
  for (const std::string& s : spec.skipped)
    warningOnce(fmt::format("{}: not modelled: {}", spec.file, s));
}

std::string coordinatePath(const ModelSpec& spec, int c) {
  const CoordinateSpec& coord = spec.coordinates[c];
  return "/jointset/" + spec.joints[coord.joint].name + "/" + coord.name;
}

}  // namespace musco
