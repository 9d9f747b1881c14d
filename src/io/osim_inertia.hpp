#pragma once
// The inertia OpenSim gives Simbody for a body (OpenSim's Body::getInertia), from the file's
// mass m and moments and products I = (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) about the mass center:
//   |m| ≤ ε                       →  I = 0                 (a massless body has no inertia)
//   I not a valid inertia matrix  →  Ixx = Iyy = Izz = ‖(Ixx, Iyy, Izz)‖ / √3, products 0
//   otherwise                     →  I as written
// with ε = 2.2e-16 (SimTK::Eps). "Valid" is the test Simbody's Inertia(moments, products) runs
// when built without NDEBUG, as Debian's and OpenSim's builds are (SimTKcommon
// MassProperties.h, Inertia::errChk), with slop s = max(Ixx + Iyy + Izz, 1)·√ε:
//   moments ≥ −1.8e-14 (SimTK::SignificantReal),
//   triangle inequality Ixx + Iyy + s ≥ Izz (and its two permutations),
//   products Ixx + s ≥ |2 Iyz|, Iyy + s ≥ |2 Ixz|, Izz + s ≥ |2 Ixy|.
// OpenSim logs a warning and goes on (its own gait2392 toes have such inertias); so do we, with
// the body named and the values used. Non-finite numbers are not a model OpenSim can use: an
// InputError (the caller names the element).
#include <array>
#include <string>

namespace musco {

struct OpenSimInertia {
  std::array<double, 6> inertia{};  ///< what OpenSim uses
  std::string replacement;          ///< empty, or why and with what the file's was replaced
};

/// Throws std::invalid_argument for a NaN or infinite entry.
OpenSimInertia calcOpenSimInertia(double mass, const std::array<double, 6>& fileInertia);

/// Simbody's validity test (above) on Ixx Iyy Izz Ixy Ixz Iyz.
bool isValidInertia(const std::array<double, 6>& inertia);

}  // namespace musco
