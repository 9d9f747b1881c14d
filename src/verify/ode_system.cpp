#include "verify/ode_system.hpp"

namespace musco {

// Out of line: the vtables and type information live in libmusco_verify.so.
ExplicitOdeSystem::~ExplicitOdeSystem() = default;
ImplicitDaeSystem::~ImplicitDaeSystem() = default;

}  // namespace musco
