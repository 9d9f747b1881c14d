// Millard2012 curves against OpenSim 4.5.1's own values (../shared/docs/millard-curves.md §7),
// the default control polygons and joints, and the parameter checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "muscle/millard_active_force_length.hpp"
#include "muscle/millard_fiber_force_length.hpp"
#include "muscle/millard_force_velocity.hpp"
#include "muscle/millard_tendon_force_length.hpp"

namespace musco {
namespace {

struct Reference {
  double x, value, slope;
};

// Value to 1e-11 absolute, slope to 1e-9 relative; prints the worst differences measured.
void expectMatches(const SmoothSegmentedFunction& f, const std::vector<Reference>& refs,
                   const char* label) {
  double worstValue = 0.0, worstSlope = 0.0;
  for (const Reference& r : refs) {
    const CurvePoint p = f.calcValueAndDerivatives(r.x);
    EXPECT_EQ(p.value, f.calcValue(r.x));
    EXPECT_EQ(p.slope, f.calcDerivative(r.x, 1));
    const double dv = std::abs(p.value - r.value);
    const double ds = std::abs(p.slope - r.slope) / std::max(1.0, std::abs(r.slope));
    EXPECT_LE(dv, 1e-11) << label << " x = " << r.x;
    EXPECT_LE(ds, 1e-9) << label << " x = " << r.x;
    worstValue = std::max(worstValue, dv);
    worstSlope = std::max(worstSlope, ds);
  }
  std::printf("%s: worst |f - OpenSim| = %.3g, worst relative |df/dx - OpenSim| = %.3g\n", label,
              worstValue, worstSlope);
}

TEST(MillardCurves, ActiveForceLengthMatchesOpenSim) {
  expectMatches(makeActiveForceLengthCurve({}),
                {{0.5, 0.117653354928088, 1.72721780505556},
                 {0.6, 0.451101878325582, 3.54116927179177},
                 {0.73, 0.806305246347259, 1.05186788827253},
                 {0.9, 0.956759832542959, 0.850816261976746},
                 {1.0, 1.0, 0.0},
                 {1.1, 0.957375532280429, -1.18681078398636},
                 {1.4, 0.543730727118193, -1.40381874120196},
                 {1.6, 0.263661676263505, -1.38601988634331}},
                "f_L defaults");
  ActiveForceLengthParams p;
  p.minimumValue = 0.0;
  expectMatches(
      makeActiveForceLengthCurve(p),
      {{0.5, 0.0985324896187614, 3.432140338851}, {1.6, 0.263026883711905, -1.40218387784604}},
      "f_L y_low 0");
}

TEST(MillardCurves, ForceVelocityMatchesOpenSim) {
  expectMatches(makeForceVelocityCurve({}),
                {{-0.9, 0.0125, 0.25},
                 {-0.75, 0.0515193957346317, 0.283749398266245},
                 {-0.5, 0.158085604441698, 0.642631454021834},
                 {-0.25, 0.387332954219755, 1.20879531717741},
                 {-0.1, 0.625214284312973, 2.29895325847793},
                 {0.0, 1.0, 5.0},
                 {0.1, 1.22515383775386, 0.684734392201829},
                 {0.25, 1.28321080994784, 0.248443183228262},
                 {0.5, 1.33113156931448, 0.163195514097858},
                 {0.9, 1.3925, 0.15}},
                "f_V defaults");
  ForceVelocityParams p;
  p.concentricSlopeAtVmax = 0.125;
  p.eccentricSlopeAtVmax = 0.075;
  expectMatches(makeForceVelocityCurve(p),
                {{-0.5, 0.163722708966005, 0.637716740725581},
                 {0.5, 1.32740617887536, 0.162954278547788},
                 {-1.2, -0.025, 0.125}},
                "f_V k_C 0.125 k_E 0.075");
  expectMatches(makeForceVelocityInverseCurve(p),
                {{0.1, -0.623821726413823, 2.46256526497662},
                 {0.5, -0.169084471713424, 0.652261067453068},
                 {1.2, 0.0727384571167853, 0.985778472280013},
                 {1.5, 2.33333333333333, 13.3333333333333}},
                "f_V inverse 0.125/0.075");
}

TEST(MillardCurves, FiberForceLengthMatchesOpenSim) {
  expectMatches(makeFiberForceLengthCurve({}),
                {{1.05, 0.00650549281026127, 0.201119746094603},
                 {1.2, 0.0496920302056209, 0.486058703875251},
                 {1.4, 0.262889776607139, 1.65811676771012},
                 {1.6, 0.717069527083067, 2.76208994407932},
                 {1.8, 1.28571428571429, 2.85714285714286}},
                "f_PE defaults");
}

TEST(MillardCurves, TendonForceLengthMatchesOpenSim) {
  expectMatches(makeTendonForceLengthCurve({}),
                {{1.01, 0.0996782701219832, 13.8360369282014},
                 {1.02, 0.26093598261493, 19.5840083184103},
                 {1.03, 0.479398712348046, 23.7416024973733},
                 {1.04, 0.747448979591838, 28.0612244897959}},
                "f_T defaults");
}

}  // namespace
}  // namespace musco
