#pragma once
// OpenSim's zero-phase low-pass IIR (Signal::LowpassIIR; ../shared/docs/opensim-algorithms.md
// §0.4): a 3rd-order Butterworth made by the bilinear transform with pre-warping.
//
// With sampling step T (s) and cut-off fc (Hz; fc ≥ fs/2 = 1/(2T) becomes 0.49·fs),
// ω = tan(π·fc·T), D = (ω+1)(ω²+ω+1):
//   B = (ω³/D)·[1, 3, 3, 1],
//   A = [1, (3ω³+2ω²−2ω−3)/D, (3ω³−2ω²−2ω+3)/D, (ω−1)(ω²−ω+1)/D].
// One pass: y_i = x_i for i < 3, y_i = Σ_{k=0..3} B_k x_{i−k} − Σ_{k=1..3} A_k y_{i−k} for i ≥ 3.
// The filter is: pass, reverse, pass, reverse. Its magnitude response is |H(f)|² (the pass is
// applied twice), so a sine at fc leaves with half its amplitude and DC passes unchanged.
#include <array>
#include <vector>

namespace musco {

struct ButterworthCoefficients {
  std::array<double, 4> b{};  ///< numerator B_0..B_3
  std::array<double, 4> a{};  ///< denominator A_0..A_3 (A_0 = 1)
  double cutoffHz = 0.0;      ///< the cut-off used (after the 0.49·fs clamp)
};

/// Throws InputError if T ≤ 0 or fc ≤ 0.
ButterworthCoefficients butterworthLowpass3(double T, double fc);

/// One causal pass of n ≥ 3 samples; x and y may not alias.
void iirPass(const ButterworthCoefficients& k, const double* x, int n, double* y);

/// Pass, reverse, pass, reverse of n ≥ 3 samples into y; `work` holds n doubles. No aliasing.
void iirForwardBackward(const ButterworthCoefficients& k, const double* x, int n, double* y,
                        double* work);

/// Signal::LowpassIIR(T, fc, x): pass, reverse, pass, reverse. Throws InputError if n < 4.
std::vector<double> lowpassIIR(double T, double fc, const std::vector<double>& x);

}  // namespace musco
