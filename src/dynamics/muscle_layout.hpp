#pragma once
// Where each muscle's and actuator's variables sit in one grid point's vector
//   z = [ states: a_m (muscles with activation dynamics), F̃T_m (compliant tendons)
//       | controls: e_m (every muscle), x_a (every other actuator)
//       | algebraic: ζ_m = dF̃T_m/dt (compliant tendons)
//       | parameters: time-invariant values (EMG scale factors), numParameters of them ]
// (column −1: the muscle has no such variable). A muscle without activation dynamics uses its
// excitation as activation (a = e), so activationColumn() is then its excitation column.
#include <vector>

namespace musco {

struct MuscleColumns {
  int activation = -1;             ///< state a, or the excitation column when a = e
  int normTendonForce = -1;        ///< state F̃T (−1: rigid tendon)
  int excitation = -1;             ///< control e
  int tendonForceDerivative = -1;  ///< algebraic ζ (−1: rigid tendon)
  bool activationIsState = false;
};

struct MuscleLayout {
  std::vector<MuscleColumns> muscles;
  std::vector<int> actuatorColumns;  ///< control x_a
  int numStates = 0, numControls = 0, numAlgebraic = 0, numParameters = 0;
  int numPointVariables() const { return numStates + numControls + numAlgebraic + numParameters; }
  /// Column of parameter j in z.
  int parameterColumn(int j) const { return numStates + numControls + numAlgebraic + j; }
};

}  // namespace musco
