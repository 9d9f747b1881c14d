#pragma once
// The uniform mesh of the theory guide ("Trapezoidal transcription"):
//   τ_i = i / n,  t_i = (t_f − t_0) τ_i + t_0,  h = (t_f − t_0) / n,   i = 0..n
//   n = ceil((t_f − t_0) / mesh_interval)  (problem.md §1.6), computed as
//   ceil(ratio − 1e-9) so that a window that is a whole number of intervals up to rounding
//   (0.55 / 0.025) gets exactly that number (22), as the Moco preset expects.
// Grid points: P per interval (trapezoidal 1, Hermite–Simpson 2: mesh point and midpoint
// τ̄_i = (τ_{i−1} + τ_i)/2), n·P + 1 in all; grid point k sits at t_0 + (t_f − t_0) k / (nP),
// mesh point i is grid point iP, the midpoint of interval i (1..n) is grid point iP − 1.
#include <vector>

namespace musco {

enum class Scheme { Trapezoidal, HermiteSimpson };
const char* toString(Scheme scheme);

struct TranscriptionOptions {
  Scheme scheme = Scheme::HermiteSimpson;
  double meshInterval = 0.02;  // seconds
  int numIntervals = 0;        // > 0: use this n instead of meshInterval
  /// Hermite–Simpson: add x̄_i = (x_{i−1} + x_i)/2 for every control (default: free).
  bool interpolateMidpointControls = false;
  /// Worker threads evaluating the grid points (≤ 0: defaultTranscriptionThreads()). Every
  /// count gives the same bits: each grid point writes its own slots, and the sums over them
  /// run afterwards in a fixed order.
  int threads = 0;
};

struct Mesh {
  double initialTime = 0;
  double finalTime = 1;
  int numIntervals = 1;
  int pointsPerInterval = 1;

  /// Throws musco::Error for a non-positive window or interval.
  static Mesh create(const TranscriptionOptions& options, double initialTime, double finalTime);
  double intervalLength() const { return (finalTime - initialTime) / numIntervals; }
  int numGridPoints() const { return numIntervals * pointsPerInterval + 1; }
  double gridTime(int k) const;
  std::vector<double> gridTimes() const;
};

/// The grid times a transcription with these options will use, for problems that precompute
/// per grid point before the transcription exists.
std::vector<double> gridTimes(const TranscriptionOptions& options, double initialTime,
                              double finalTime);

}  // namespace musco
