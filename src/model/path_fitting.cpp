#include "model/path_fitting.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "common/error.hpp"
#include "model/coupled_coordinates.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"
#include "signal/multivariate_polynomial.hpp"

namespace musco {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// splitmix64: a fixed generator, the same on every platform and standard library.
class Generator {
 public:
  explicit Generator(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

struct Geometry {
  Eigen::MatrixXd q;             ///< samples × numCoordinates
  MuscleGeometryFrames g;        ///< lengths, and the moment arms the fit targets
  MuscleGeometryFrames openSim;  ///< OpenSim's unit-tension moment arms (the same if targeted)
};

Geometry evaluate(const SimbodyModel& model, const MuscleGeometry& targets,
                  const MuscleGeometry* unitTension, Eigen::MatrixXd q) {
  Geometry out;
  std::vector<double> time(q.rows(), 0.0);
  out.g = calcMuscleGeometry(model, targets, time, q, Eigen::MatrixXd(), true);
  if (unitTension)
    out.openSim = calcMuscleGeometry(model, *unitTension, time, q, Eigen::MatrixXd(), true);
  out.q = std::move(q);
  return out;
}

const MuscleGeometryFrames& openSimOf(const Geometry& data) {
  return data.openSim.momentArms.empty() ? data.g : data.openSim;
}

/// Errors of `poly` on the rows `rows` of `data` for muscle m with arguments `coords`.
PathFitErrors errorsOf(const MultivariatePolynomial& poly, const std::vector<int>& coords,
                       const Geometry& data, int m, const std::vector<int>& rows) {
  const int d = static_cast<int>(coords.size());
  const MuscleGeometryFrames& openSim = openSimOf(data);
  Eigen::VectorXd x(d), grad(d);
  double lengthSquares = 0, armSquares = 0, openSimSquares = 0;
  PathFitErrors e;
  if (rows.empty()) return e;
  for (int s : rows) {
    for (int i = 0; i < d; ++i) x[i] = data.q(s, coords[i]);
    const double dl = poly.calcGradient(x, grad) - data.g.length(s, m);
    lengthSquares += dl * dl;
    e.lengthMax = std::max(e.lengthMax, std::abs(dl));
    for (int i = 0; i < d; ++i) {
      const double dr = -grad[i] - data.g.momentArms[m](s, coords[i]);
      armSquares += dr * dr;
      e.momentArmMax = std::max(e.momentArmMax, std::abs(dr));
      const double du = -grad[i] - openSim.momentArms[m](s, coords[i]);
      openSimSquares += du * du;
      e.openSimMomentArmMax = std::max(e.openSimMomentArmMax, std::abs(du));
    }
  }
  const double n = static_cast<double>(rows.size());
  e.lengthRms = std::sqrt(lengthSquares / n);
  e.momentArmRms = std::sqrt(armSquares / (n * d));
  e.openSimMomentArmRms = std::sqrt(openSimSquares / (n * d));
  return e;
}

/// Least-squares coefficients of order p on the training rows.
std::vector<double> fitCoefficients(const std::vector<int>& coords, int order, const Geometry& data,
                                    int m, const std::vector<int>& rows) {
  const int d = static_cast<int>(coords.size());
  const std::vector<std::vector<int>> exponents = MultivariatePolynomial::exponents(d, order);
  const int n = static_cast<int>(exponents.size()), r = static_cast<int>(rows.size());
  Eigen::MatrixXd A(r * (d + 1), n);
  Eigen::VectorXd b(r * (d + 1)), x(d), terms(n);
  Eigen::MatrixXd derivatives;
  for (int k = 0; k < r; ++k) {
    const int s = rows[k];
    for (int i = 0; i < d; ++i) x[i] = data.q(s, coords[i]);
    MultivariatePolynomial::calcTerms(exponents, x, terms, &derivatives);
    A.row(k) = terms.transpose();
    b[k] = data.g.length(s, m);
    for (int i = 0; i < d; ++i) {
      A.row(r * (i + 1) + k) = -derivatives.row(i);
      b[r * (i + 1) + k] = data.g.momentArms[m](s, coords[i]);
    }
  }
  const Eigen::VectorXd c = A.householderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

}  // namespace

PathFitResult fitFunctionBasedPaths(const ModelSpec& spec, const PrescribedKinematics& kinematics,
                                    const std::vector<double>& frameTimes,
                                    const std::vector<double>& motionTimes,
                                    const PathFitOptions& o) {
  for (const MuscleSpec& m : spec.muscles)
    if (m.functionBasedPath)
      throw InputError(spec.file, "muscle '" + m.name + "'",
                       "already has a FunctionBasedPath (expected GeometryPaths to fit)");
  if (frameTimes.empty()) throw InputError("fit-paths: no frames in the window");
  if (o.samplesPerFrame < 2 || o.heldOutEvery < 2)
    throw InputError("fit-paths: expected at least 2 samples per frame and heldOutEvery ≥ 2");
  if (o.order < 0 || o.order > 20 || o.minOrder < 0 || o.maxOrder < o.minOrder)
    throw InputError("fit-paths: expected 0 ≤ order ≤ 20 and minOrder ≤ maxOrder");
  const SimbodyModel model(spec);
  // The targets' moment arms, and OpenSim's unit-tension ones (the coordinates are chosen by
  // them, as PolynomialPathFitter does, and the errors are reported against them too).
  const MuscleGeometry geometry(spec, o.momentArms);
  std::optional<MuscleGeometry> unitTension;
  if (o.momentArms != MomentArmDefinition::UnitTension)
    unitTension.emplace(spec, MomentArmDefinition::UnitTension);
  const MuscleGeometry* openSim = unitTension ? &*unitTension : nullptr;
  const CoordinateCouplers couplers(spec);
  const int nc = static_cast<int>(spec.coordinates.size()), nm = geometry.numMuscles();

  const auto statesAt = [&](const std::vector<double>& times) {
    Eigen::MatrixXd q(times.size(), nc);
    Eigen::VectorXd qi, ui, udot;
    for (size_t f = 0; f < times.size(); ++f) {
      kinematics.calc(times[f], qi, ui, udot);
      q.row(f) = qi.transpose();
    }
    return q;
  };
  const Geometry frames = evaluate(model, geometry, openSim, statesAt(frameTimes));
  const Geometry motion = evaluate(model, geometry, openSim, statesAt(motionTimes));

  // Each muscle's coordinates, and the union that gets sampled.
  std::vector<std::vector<int>> coordsOf(nm);
  std::vector<bool> sampled(nc, false);
  for (int m = 0; m < nm; ++m)
    for (int k = 0; k < nc; ++k) {
      if (couplers.isDependent(k) || spec.coordinates[k].locked) continue;
      if (openSimOf(frames).momentArms[m].col(k).cwiseAbs().maxCoeff() < o.momentArmThreshold)
        continue;
      coordsOf[m].push_back(k);
      sampled[k] = true;
    }

  // Latin hypercube around each frame.
  const int S = o.samplesPerFrame, F = static_cast<int>(frameTimes.size());
  Eigen::MatrixXd q(static_cast<Eigen::Index>(F) * S, nc);
  Generator random(o.seed);
  std::vector<int> strata(S);
  for (int f = 0; f < F; ++f) {
    q.middleRows(static_cast<Eigen::Index>(f) * S, S) = frames.q.row(f).replicate(S, 1);
    for (int k = 0; k < nc; ++k) {
      if (!sampled[k]) continue;
      const CoordinateSpec& c = spec.coordinates[k];
      const double b = c.motionType == CoordinateSpec::MotionType::Translational
                           ? o.boundsMetres
                           : o.boundsDegrees * kPi / 180.0;
      std::iota(strata.begin(), strata.end(), 0);
      for (int i = S - 1; i > 0; --i) std::swap(strata[i], strata[random.below(i + 1)]);
      for (int s = 0; s < S; ++s) {
        const double u = (strata[s] + random.uniform()) / S;  // one point per stratum
        const double v = frames.q(f, k) + b * (2.0 * u - 1.0);
        q(static_cast<Eigen::Index>(f) * S + s, k) = std::clamp(v, c.range[0], c.range[1]);
      }
    }
  }
  for (Eigen::Index s = 0; s < q.rows(); ++s) {
    Eigen::VectorXd row = q.row(s).transpose();
    couplers.complete(row, nullptr, nullptr);
    q.row(s) = row.transpose();
  }
  const Geometry samples = evaluate(model, geometry, openSim, std::move(q));
  std::vector<int> training, heldOut, everyMotionFrame(motionTimes.size());
  for (int s = 0; s < static_cast<int>(samples.q.rows()); ++s)
    (s % o.heldOutEvery == o.heldOutEvery - 1 ? heldOut : training).push_back(s);
  std::iota(everyMotionFrame.begin(), everyMotionFrame.end(), 0);

  PathFitResult result;
  result.frames = F;
  result.trainingSamples = static_cast<int>(training.size());
  result.heldOutSamples = static_cast<int>(heldOut.size());
  for (int m = 0; m < nm; ++m) {
    const std::vector<int>& coords = coordsOf[m];
    if (coords.empty()) {
      result.crossingNothing.push_back(spec.muscles[m].name);
      continue;
    }
    if (coords.size() > 6)
      throw InputError(spec.file, "muscle '" + spec.muscles[m].name + "'",
                       fmt::format("its moment arms reach {} m on {} coordinates (at most 6 "
                                   "supported, as Moco)",
                                   o.momentArmThreshold, coords.size()));
    FittedPath fit;
    fit.muscle = m;
    fit.path.coordinates = coords;
    fit.path.frozenValues.assign(coords.size(), 0.0);
    fit.path.origin = "fit of muscle '" + spec.muscles[m].name + "'";
    const int d = static_cast<int>(coords.size());
    for (int p = o.order > 0 ? o.order : o.minOrder;; ++p) {
      MultivariatePolynomialSpec poly{d, p, fitCoefficients(coords, p, samples, m, training)};
      const MultivariatePolynomial evaluated(poly, fit.path.origin);
      fit.path.length = std::move(poly);
      fit.training = errorsOf(evaluated, coords, samples, m, training);
      const bool within = fit.training.lengthRms <= o.lengthTolerance &&
                          fit.training.momentArmRms <= o.momentArmTolerance;
      if (o.order > 0 || within || p >= o.maxOrder) {
        fit.heldOut = errorsOf(evaluated, coords, samples, m, heldOut);
        fit.motion = errorsOf(evaluated, coords, motion, m, everyMotionFrame);
        break;
      }
    }
    result.paths.push_back(std::move(fit));
  }
  return result;
}

}  // namespace musco
