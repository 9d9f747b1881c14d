#include "io/model_spec.hpp"

namespace musco {

std::string coordinatePath(const ModelSpec& spec, int c) {
  const CoordinateSpec& coord = spec.coordinates[c];
  return "/jointset/" + spec.joints[coord.joint].name + "/" + coord.name;
}

}  // namespace musco
