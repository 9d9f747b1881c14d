#pragma once
// readOsim: OpenSim `.osim` model → ModelSpec (../shared/docs/opensim-formats.md §3).
//
// Reads document versions 20302 … 40600 and mixed files: every element is read in its own
// form (3.x joint inside a Body or 4.x JointSet; 3.x `<function><X>` or 4.x `<X name=…>`;
// `body`/`socket_parent_frame`; `isDisabled`/`appliesForce`), never by the document version.
// Omitted properties take OpenSim's code defaults (§3.4). Joints and coordinates come out in
// multibody-tree order: the order Simbody's MultibodyGraphMaker adds mobilizers (level by
// level from ground, joints in file order within a level), which is the order of OpenSim's
// inverse-dynamics columns. Elements that musco does not model (markers, contact, probes,
// controllers, other forces and constraints, geometry) are listed in ModelSpec::skipped.
//
// Errors (InputError naming file, line and element): malformed XML, no <Model>, unknown joint
// type, unknown function type where a function is required, dangling body/frame/coordinate/
// wrap-object references, a body with two parent joints, a joint cycle or a body not connected
// to ground, malformed or missing required values.
#include <string>

#include "io/model_spec.hpp"

namespace musco {

ModelSpec readOsim(const std::string& path);
/// The same from a string; `file` names the source in messages and ModelSpec::file.
ModelSpec readOsimString(const std::string& xml, const std::string& file);

}  // namespace musco
