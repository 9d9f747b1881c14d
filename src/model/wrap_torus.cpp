#include "model/wrap_torus.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include "model/wrap_cylinder.hpp"

namespace musco {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

double circleDistance(const Vector3d& w, double radius) {
  return std::hypot(std::hypot(w.x(), w.y()) - radius, w.z());
}

// MINPACK lmpar for n = 1: the step x minimising (r x − qtb)² + par (diag x)², with par chosen
// so that |diag x| ≈ delta (or 0 when the Gauss–Newton step fits).
double lmpar1(double r, double diag, double qtb, double delta, double& par) {
  const double dwarf = DBL_MIN;
  const bool singular = r == 0.0;
  double x = singular ? 0.0 : qtb / r;
  double dxnorm = std::abs(diag * x);
  double fp = dxnorm - delta;
  if (fp <= 0.1 * delta) {
    par = 0.0;
    return x;
  }
  double parl = 0.0;
  if (!singular) {
    const double temp = std::abs(diag * (diag * x / dxnorm) / r);
    parl = ((fp / delta) / temp) / temp;
  }
  const double gnorm = std::abs(r * qtb / diag);
  double paru = gnorm / delta;
  if (paru == 0.0) paru = dwarf / std::min(delta, 0.1);
  par = std::min(std::max(par, parl), paru);
  if (par == 0.0) par = gnorm / dxnorm;
  for (int iter = 1;; ++iter) {
    if (par == 0.0) par = std::max(dwarf, 0.001 * paru);
    const double d = std::sqrt(par) * diag;
    const double sdiag = std::sqrt(r * r + d * d);
    x = r * qtb / (r * r + d * d);  // qrsolv
    dxnorm = std::abs(diag * x);
    const double fpOld = fp;
    fp = dxnorm - delta;
    if (std::abs(fp) <= 0.1 * delta || (parl == 0.0 && fp <= fpOld && fpOld < 0.0) || iter == 10)
      return x;
    const double temp = std::abs(diag * (diag * x / dxnorm) / sdiag);
    const double parc = ((fp / delta) / temp) / temp;
    if (fp > 0.0) parl = std::max(parl, par);
    if (fp < 0.0) paru = std::min(paru, par);
    par = std::max(parl, par + parc);
  }
}

}  // namespace

namespace internal {

double lmdif1(const std::function<double(double)>& fcn, double x, double ftol, double xtol,
              int maxfev, double stepFactor, int* evaluations) {
  const double epsmch = DBL_EPSILON, eps = std::sqrt(epsmch);
  int nfev = 1;
  double fvec = fcn(x);
  double fnorm = std::abs(fvec);
  double par = 0.0, delta = 0.0, xnorm = 0.0, diag = 0.0;
  auto done = [&](double result) {
    if (evaluations) *evaluations = nfev;
    return result;
  };
  for (int iter = 1;;) {
    // fdjac2 (forward difference), then qrfac of the 1×1 Jacobian: R = −J, Qᵀf = −f.
    double h = eps * std::abs(x);
    if (h == 0.0) h = eps;
    const double fjac = (fcn(x + h) - fvec) / h;
    nfev += 1;
    const double acnorm = std::abs(fjac);
    const double r = fjac != 0.0 ? -fjac : 0.0;
    const double qtf = fjac != 0.0 ? -fvec : fvec;
    if (iter == 1) {
      diag = acnorm == 0.0 ? 1.0 : acnorm;
      xnorm = std::abs(diag * x);
      delta = stepFactor * xnorm;
      if (delta == 0.0) delta = stepFactor;
    }
    double gnorm = 0.0;
    if (fnorm != 0.0 && acnorm != 0.0) gnorm = std::abs(r * (qtf / fnorm) / acnorm);
    if (gnorm <= 0.0) return done(x);  // gtol = 0
    diag = std::max(diag, acnorm);

    double ratio = 0.0;
    do {
      const double step = -lmpar1(r, diag, qtf, delta, par);
      const double xTrial = x + step;
      const double pnorm = std::abs(diag * step);
      if (iter == 1) delta = std::min(delta, pnorm);
      const double fTrial = fcn(xTrial);
      nfev += 1;
      const double fnorm1 = std::abs(fTrial);
      double actred = -1.0;
      if (0.1 * fnorm1 < fnorm) actred = 1.0 - (fnorm1 / fnorm) * (fnorm1 / fnorm);
      const double temp1 = std::abs(r * step) / fnorm;
      const double temp2 = std::sqrt(par) * pnorm / fnorm;
      const double prered = temp1 * temp1 + temp2 * temp2 / 0.5;
      const double dirder = -(temp1 * temp1 + temp2 * temp2);
      ratio = prered != 0.0 ? actred / prered : 0.0;
      if (ratio <= 0.25) {
        double temp = actred >= 0.0 ? 0.5 : 0.5 * dirder / (dirder + 0.5 * actred);
        if (0.1 * fnorm1 >= fnorm || temp < 0.1) temp = 0.1;
        delta = temp * std::min(delta, pnorm / 0.1);
        par /= temp;
      } else if (par == 0.0 || ratio >= 0.75) {
        delta = pnorm / 0.5;
        par *= 0.5;
      }
      if (ratio >= 1e-4) {
        x = xTrial;
        xnorm = std::abs(diag * x);
        fvec = fTrial;
        fnorm = fnorm1;
        ++iter;
      }
      if (std::abs(actred) <= ftol && prered <= ftol && 0.5 * ratio <= 1.0) return done(x);
      if (delta <= xtol * xnorm) return done(x);
      if (nfev >= maxfev) return done(x);
      if (std::abs(actred) <= epsmch && prered <= epsmch && 0.5 * ratio <= 1.0) return done(x);
      if (delta <= epsmch * xnorm) return done(x);
      if (gnorm <= epsmch) return done(x);
    } while (ratio < 1e-4);
  }
}

Vector3d torusClosestLinePoint(const Vector3d& from, const Vector3d& to, double radius) {
  const Vector3d dir = to - from;
  const auto dist = [&](double u) { return circleDistance(from + u * dir, radius); };
  const double u = lmdif1(dist, 0.0, 1e-4, 1e-4, 500, 0.2);
  return from + u * dir;
}

}  // namespace internal

WrapResult wrapTorus(const Vector3d& P1, const Vector3d& P2, double innerRadius, double outerRadius,
                     const WrapQuadrant& quadrant, bool singleWrap) {
  WrapResult res;
  // 1.–2. The line point nearest the centre circle, from either end.
  const Vector3d w1 = internal::torusClosestLinePoint(P1, P2, outerRadius);
  const Vector3d w2 = internal::torusClosestLinePoint(P2, P1, outerRadius);
  Vector3d w;
  if (quadrant.constrained) {
    const bool on1 = quadrant.onActiveSide(w1), on2 = quadrant.onActiveSide(w2);
    if (!on1 && !on2) return res;
    if (!on1)
      w = w2;
    else if (!on2)
      w = w1;
    else
      w = circleDistance(w1, outerRadius) <= circleDistance(w2, outerRadius) ? w1 : w2;
  } else {
    w = circleDistance(w1, outerRadius) <= circleDistance(w2, outerRadius) ? w1 : w2;
  }

  // 3. The tube near the circle point, as a cylinder along the circle's tangent whose "+x"
  // half faces the torus axis.
  Vector3d radial(w.x(), w.y(), 0.0);
  // A line point on the torus axis has no nearest circle point; take the +x one.
  wrapmath::normalizeOrZero(radial, radial);
  if (radial.isZero(0.0)) radial = Vector3d::UnitX();
  const Vector3d c = outerRadius * radial;
  Matrix3d R;  // columns: cylinder axes in W
  R.col(0) = -radial;
  R.col(1) = Vector3d(0, 0, -1);
  R.col(2) = R.col(0).cross(R.col(1));
  WrapQuadrant plusX;
  plusX.constrained = true;
  plusX.axis = 0;
  plusX.sign = 1;
  const WrapResult cyl = wrapCylinder(R.transpose() * (P1 - c), R.transpose() * (P2 - c),
                                      innerRadius, 10000.0, plusX, singleWrap);

  // 4. Always `wrapped`.
  res.code = WrapCode::wrapped;
  if (!cyl.hasSurface) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    res.r1.setConstant(nan);
    res.r2.setConstant(nan);
    return res;
  }
  res.r1 = c + R * cyl.r1;
  res.r2 = c + R * cyl.r2;
  res.arc = cyl.arc;
  res.hasSurface = true;
  return res;
}

}  // namespace musco
