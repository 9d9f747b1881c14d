#include "ocp/variable.hpp"

namespace musco {

const char* toString(VariableKind kind) {
  switch (kind) {
    case VariableKind::State:
      return "state";
    case VariableKind::Control:
      return "control";
    case VariableKind::Algebraic:
      return "algebraic";
    case VariableKind::Parameter:
      return "parameter";
  }
  return "?";
}

}  // namespace musco
