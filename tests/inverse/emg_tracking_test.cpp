// EMG-informed inverse solutions (docs/emg.md):
// - the EMG table mapped, filtered and put on the grid, and its bad inputs (unknown column or
//   muscle, a malformed map entry, a muscle in two channels, a window the EMG does not cover);
// - the EMG functions' exact derivatives (the scale factors' entries included) against finite
//   differences at the mesh points and midpoints of the bundled rajagopal80 and
//   rajagopal80_fbp cases, at their initial guess;
// - acceptance: on both, the EMG-tracking solve converges and every channel's muscles'
//   excitations correlate better with their EMG than those of the least-effort solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "example_options.hpp"
#include "inverse/emg_reference.hpp"
#include "inverse/emg_summary.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "ocp/function_check.hpp"

namespace musco {
namespace {

const std::string kEmg = test::sourceFile("data/rajagopal80/electromyography.sto");

/// The right leg's channels (examples/rajagopal80_emg_inverse.toml).
std::vector<std::string> rightLegMap() {
  return {"soleus=soleus_r",
          "gastrocnemius=gasmed_r+gaslat_r",
          "tibialis_anterior=tibant_r",
          "medial_hamstrings=semimem_r+semiten_r",
          "biceps_femoris=bflh_r+bfsh_r",
          "vastus_lateralis=vaslat_r",
          "vastus_medius=vasmed_r",
          "rectus_femoris=recfem_r",
          "gluteus_maximus=glmax1_r+glmax2_r+glmax3_r",
          "gluteus_medius=glmed1_r+glmed2_r+glmed3_r"};
}

EmgOptions emgOptions() {
  EmgOptions o;
  o.file = kEmg;
  o.map = rightLegMap();
  return o;
}

const std::vector<std::string> kMuscles = {"soleus_r", "gasmed_r", "gaslat_r", "tibant_r"};

std::vector<double> grid(double t0, double t1, int n) {
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = t0 + (t1 - t0) * k / (n - 1);
  return t;
}

std::string messageOf(const EmgOptions& o, const std::vector<double>& times) {
  try {
    loadEmgReference(o, kMuscles, times);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EmgReference, MapsChannelsToMusclesAndFollowsTheEnvelope) {
  EmgOptions o;
  o.file = kEmg;
  o.map = {"soleus=soleus_r", "gastrocnemius=gasmed_r+gaslat_r"};
  const std::vector<double> times = grid(0.81, 1.29, 49);
  const EmgReference ref = loadEmgReference(o, kMuscles, times);
  ASSERT_EQ(ref.channels.size(), 2u);
  EXPECT_EQ(ref.channels[0].name, "soleus");
  EXPECT_EQ(ref.channels[1].muscles, (std::vector<int>{1, 2}));
  // Unfiltered, linear interpolation of 2 kHz samples reproduces the file at its own times
  // (0.81 s is a sample time); the 10 Hz filter changes a smooth envelope little.
  o.filterHz = -1;
  const EmgReference raw = loadEmgReference(o, kMuscles, times);
  double worst = 0;
  for (size_t k = 0; k < times.size(); ++k)
    worst = std::max(worst, std::abs(ref.channels[0].values[k] - raw.channels[0].values[k]));
  std::printf("soleus envelope: 10 Hz filter changes it by at most %.4f (peak 1)\n", worst);
  EXPECT_GT(worst, 0.0);
  EXPECT_NEAR(worst, 0.0093, 0.0005);  // docs/emg.md
}

TEST(EmgReference, BadInputNamesWhatIsWrong) {
  const std::vector<double> times = grid(0.81, 1.29, 49);
  EmgOptions o;
  o.file = kEmg;
  // No map: the columns are not muscle names.
  EXPECT_NE(messageOf(o, times).find("name no muscle of the model"), std::string::npos)
      << messageOf(o, times);
  o.map = {"solius=soleus_r"};
  EXPECT_NE(messageOf(o, times).find("column 'solius'"), std::string::npos);
  o.map = {"soleus=soleus_l"};
  EXPECT_NE(messageOf(o, times).find("muscle 'soleus_l'"), std::string::npos);
  o.map = {"soleus"};
  EXPECT_NE(messageOf(o, times).find("expected CHANNEL=MUSCLE"), std::string::npos);
  o.map = {"soleus=soleus_r+"};
  EXPECT_NE(messageOf(o, times).find("expected CHANNEL=MUSCLE"), std::string::npos);
  o.map = {"soleus=soleus_r", "gastrocnemius=soleus_r"};
  EXPECT_NE(messageOf(o, times).find("driven by channels"), std::string::npos);
  o.map = {"soleus=soleus_r"};
  EXPECT_NE(messageOf(o, grid(2.0, 2.5, 11)).find("the EMG covers"), std::string::npos)
      << messageOf(o, grid(2.0, 2.5, 11));
}

/// The EMG functions at every mesh point and midpoint of a case's grid, at its initial guess
/// with the scale factors moved off their guess.
void expectExactEmgDerivatives(const InverseCase& c) {
  Eigen::MatrixXd Z = c.problem->calcInitialGuess(0.3);
  const MuscleLayout& layout = c.problem->getLayout();
  for (int j = 0; j < layout.numParameters; ++j)
    Z.col(layout.parameterColumn(j)).setConstant(0.2 + 0.1 * j);
  int checked = 0;
  for (const OcpFunction* f : c.problem->getOcp().functions()) {
    if (f->getName().rfind("emg", 0) != 0) continue;
    double worstJ = 0, worstH = 0;
    for (int k = 0; k < Z.rows(); ++k) {
      std::vector<double> point(Z.cols());
      for (Eigen::Index j = 0; j < Z.cols(); ++j) point[j] = Z(k, j);
      std::vector<double> w(f->numOutputs());
      for (size_t i = 0; i < w.size(); ++i) w[i] = 0.5 + 0.01 * static_cast<double>(i);
      const FunctionCheck check =
          checkFunction(*f, {k, c.problem->getData().times[k], k % 2 == 1}, point, w);
      ASSERT_TRUE(check.finite) << f->getName() << " at grid " << k;
      EXPECT_EQ(check.undeclaredJacobian, 0) << f->getName() << ": " << check.describe();
      EXPECT_EQ(check.undeclaredHessian, 0) << f->getName() << ": " << check.describe();
      worstJ = std::max(worstJ, check.jacobianError);
      worstH = std::max(worstH, check.hessianError);
    }
    std::printf("%s: %d grid points, worst Jacobian error %.2e, Hessian error %.2e\n",
                f->getName().c_str(), static_cast<int>(Z.rows()), worstJ, worstH);
    EXPECT_LT(worstJ, 1e-7) << f->getName();
    EXPECT_LT(worstH, 1e-7) << f->getName();
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

InverseOptions shortRajagopal80(bool functionBasedPaths, bool fbp) {
  InverseOptions o =
      fbp ? test::rajagopal80MocoExample(functionBasedPaths) : test::rajagopal80Study();
  o.t0 = 0.81;
  o.t1 = 1.29;
  o.emg = emgOptions();
  return o;
}

TEST(EmgTracking, ExactDerivativesAtTheBundledCasesGridPoints) {
  for (bool fbp : {false, true}) {
    InverseOptions o = shortRajagopal80(true, fbp);
    expectExactEmgDerivatives(*prepareInverse(o));
    o.emg.mode = EmgMode::Bound;  // the band constraint, with the tracking cost
    o.emg.weight = 5.0;
    expectExactEmgDerivatives(*prepareInverse(o));
  }
}

struct PinnedChannel {
  const char* channel;
  double scale, correlation, leastEffortCorrelation;
};

/// The least-effort solution of `o` without its EMG, and `o` solved at each EMG weight: the
/// per-channel summaries, printed.
std::vector<std::vector<EmgChannelSummary>> solveAgainstLeastEffort(
    InverseOptions o, const std::vector<double>& weights, const char* label) {
  const auto baselineCase = prepareInverse(withoutEmg(o));
  const InverseSolution baseline = solveInverse(*baselineCase);
  EXPECT_TRUE(baseline.result.success) << baseline.result.statusText;
  std::vector<std::vector<EmgChannelSummary>> out;
  for (double w : weights) {
    o.emg.weight = w;
    const auto c = prepareInverse(o);
    const InverseSolution s = solveInverse(*c);
    EXPECT_TRUE(s.result.success) << s.result.statusText;
    out.push_back(summarizeEmg(*c, s.trajectory, baselineCase.get(), &baseline.trajectory));
    std::printf("%s, W = %g: %d iterations (least effort %d); channel, s, r, least-effort r\n",
                label, w, s.result.iterations, baseline.result.iterations);
    for (const EmgChannelSummary& e : out.back())
      std::printf("  {\"%s\", %.4f, %.3f, %.3f},\n", e.channel.c_str(), e.scale, e.correlation,
                  e.baselineCorrelation);
  }
  return out;
}

void expectPinned(const std::vector<EmgChannelSummary>& summary,
                  const std::vector<PinnedChannel>& pinned) {
  ASSERT_EQ(summary.size(), pinned.size());
  for (size_t i = 0; i < pinned.size(); ++i) {
    EXPECT_EQ(summary[i].channel, pinned[i].channel);
    EXPECT_NEAR(summary[i].scale, pinned[i].scale, 0.01) << pinned[i].channel;
    EXPECT_NEAR(summary[i].correlation, pinned[i].correlation, 0.01) << pinned[i].channel;
    EXPECT_NEAR(summary[i].baselineCorrelation, pinned[i].leastEffortCorrelation, 0.01)
        << pinned[i].channel;
  }
}

int channelsImproved(const std::vector<EmgChannelSummary>& summary) {
  int n = 0;
  for (const EmgChannelSummary& e : summary) n += e.correlation > e.baselineCorrelation;
  return n;
}

// Bound mode: every tracked excitation within ±band of s·EMG at every grid point (midpoints
// included), with the scale fixed by equal bounds and without a tracking cost; free, the
// scale settles where the band's upper edge still lets the muscles produce the moments
// (docs/emg.md).
TEST(EmgTracking, BoundModeKeepsTheExcitationsInTheBand) {
  InverseOptions o = shortRajagopal80(true, true);
  o.emg.map = {"soleus=soleus_r", "tibialis_anterior=tibant_r"};
  o.emg.mode = EmgMode::Bound;
  o.emg.band = 0.1;
  for (double fixed : {0.5, -1.0}) {
    o.emg.scaleLower = fixed > 0 ? fixed : 0.01;
    o.emg.scaleUpper = fixed > 0 ? fixed : 1.0;
    const auto c = prepareInverse(o);
    const InverseSolution s = solveInverse(*c);
    ASSERT_TRUE(s.result.success) << s.result.statusText;
    const EmgTracking& emg = *c->problem->getEmg();
    double worst = 0;
    for (size_t ch = 0; ch < emg.reference.channels.size(); ++ch) {
      const TrackedEmgChannel& channel = emg.reference.channels[ch];
      const double scale = c->problem->getEmgScale(s.trajectory, static_cast<int>(ch));
      if (fixed > 0) EXPECT_DOUBLE_EQ(scale, fixed);
      for (int m : channel.muscles)
        for (Eigen::Index k = 0; k < s.trajectory.rows(); ++k)
          worst = std::max(worst,
                           std::abs(s.trajectory(k, c->problem->getLayout().muscles[m].excitation) -
                                    scale * channel.values[k]));
    }
    std::printf("bound mode, scale %s: worst |e − s·EMG| %.4f (band 0.1); s = %.4f, %.4f\n",
                fixed > 0 ? "fixed 0.5" : "free", worst, c->problem->getEmgScale(s.trajectory, 0),
                c->problem->getEmgScale(s.trajectory, 1));
    EXPECT_LE(worst, 0.1 + 1e-3);  // the constraint tolerance
    if (fixed < 0) {
      EXPECT_NEAR(c->problem->getEmgScale(s.trajectory, 0), 0.52, 0.01);  // docs/emg.md
      EXPECT_NEAR(c->problem->getEmgScale(s.trajectory, 1), 0.59, 0.01);
    }
  }
}

// The shortest window that shows it: 0.81–1.29 s (24 intervals, right heel strike to toe-off
// and early swing), solved to 1e-8. At Moco's weight W = 50 (the default) nine channels of ten
// correlate better than least effort on rajagopal80 (not the medial hamstrings, whose scale
// factor is so small that the excitation stays near its activity floor) and all ten on
// rajagopal80_fbp (gluteus maximus by 0.006 only). At W = 200 all ten do on both. Figures
// pinned to ±0.01 (docs/emg.md).
//
// Why 1e-8: at the default tolerance 1e-3 a channel with a small scale factor sits in a nearly
// flat valley of the tracking cost, and where Ipopt stops along it depends on its path: with
// Ipopt's starting barrier 0.1 against musco's 0.01 (inverse/inverse_pipeline.cpp) vastus
// lateralis' r on rajagopal80_fbp at W = 50 was −0.032 against 0.075, converged 0.507. At 1e-8
// the two starting barriers agree to 0.001.
InverseOptions converged(InverseOptions o) {
  o.tolerance = o.constraintTolerance = 1e-8;
  return o;
}

TEST(EmgTracking, Rajagopal80CorrelatesBetterThanLeastEffort) {
  const auto runs =
      solveAgainstLeastEffort(converged(shortRajagopal80(false, false)), {50, 200}, "rajagopal80");
  expectPinned(runs[0], {{"soleus", 0.5489, 0.959, 0.900},
                         {"gastrocnemius", 1.0000, 0.970, 0.666},
                         {"tibialis_anterior", 0.6616, 0.992, 0.773},
                         {"medial_hamstrings", 0.1184, 0.467, 0.486},
                         {"biceps_femoris", 0.0374, 0.553, 0.321},
                         {"vastus_lateralis", 0.0846, 0.868, -0.126},
                         {"vastus_medius", 0.0508, 0.533, -0.011},
                         {"rectus_femoris", 0.3820, 0.964, 0.304},
                         {"gluteus_maximus", 0.0202, -0.023, -0.030},
                         {"gluteus_medius", 0.6451, 0.378, -0.123}});
  expectPinned(runs[1], {{"soleus", 0.5538, 0.979, 0.900},
                         {"gastrocnemius", 1.0000, 0.993, 0.666},
                         {"tibialis_anterior", 0.8035, 0.995, 0.773},
                         {"medial_hamstrings", 0.1016, 0.615, 0.486},
                         {"biceps_femoris", 0.0384, 0.770, 0.321},
                         {"vastus_lateralis", 0.0983, 0.945, -0.126},
                         {"vastus_medius", 0.0535, 0.810, -0.011},
                         {"rectus_femoris", 0.3569, 0.997, 0.304},
                         {"gluteus_maximus", 0.0205, 0.320, -0.030},
                         {"gluteus_medius", 0.6934, 0.820, -0.123}});
  EXPECT_EQ(channelsImproved(runs[0]), 9);
  EXPECT_EQ(channelsImproved(runs[1]), 10);
}

TEST(EmgTracking, Rajagopal80FbpCorrelatesBetterThanLeastEffort) {
  const auto runs = solveAgainstLeastEffort(converged(shortRajagopal80(true, true)), {50, 200},
                                            "rajagopal80_fbp");
  expectPinned(runs[0], {{"soleus", 0.7407, 0.982, 0.781},
                         {"gastrocnemius", 0.3230, 0.970, 0.782},
                         {"tibialis_anterior", 0.7350, 0.996, 0.707},
                         {"medial_hamstrings", 0.1170, 0.598, 0.488},
                         {"biceps_femoris", 0.0608, 0.867, 0.310},
                         {"vastus_lateralis", 0.0479, 0.508, 0.023},
                         {"vastus_medius", 0.0504, 0.615, 0.061},
                         {"rectus_femoris", 0.2465, 0.960, 0.309},
                         {"gluteus_maximus", 0.0201, -0.072, -0.077},
                         {"gluteus_medius", 0.1434, 0.268, -0.040}});
  expectPinned(runs[1], {{"soleus", 0.7466, 0.996, 0.781},
                         {"gastrocnemius", 0.2467, 0.993, 0.782},
                         {"tibialis_anterior", 0.8806, 0.999, 0.707},
                         {"medial_hamstrings", 0.1101, 0.794, 0.488},
                         {"biceps_femoris", 0.1017, 0.985, 0.310},
                         {"vastus_lateralis", 0.0484, 0.490, 0.023},
                         {"vastus_medius", 0.0525, 0.722, 0.061},
                         {"rectus_femoris", 0.2281, 0.993, 0.309},
                         {"gluteus_maximus", 0.0202, 0.322, -0.077},
                         {"gluteus_medius", 0.1073, 0.484, -0.040}});
  EXPECT_EQ(channelsImproved(runs[0]), 10);
  EXPECT_EQ(channelsImproved(runs[1]), 10);
}

}  // namespace
}  // namespace musco
