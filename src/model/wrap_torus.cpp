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

template <class T>
T circleDistance(const Vector3T<T>& w, double radius) {
  using std::hypot;
  return hypot(T(hypot(w.x(), w.y()) - radius), w.z());
}

// MINPACK lmpar for n = 1: the step x minimising (r x − qtb)² + par (diag x)², with par chosen
// so that |diag x| ≈ delta (or 0 when the Gauss–Newton step fits).
template <class T>
T lmpar1(const T& r, const T& diag, const T& qtb, const T& delta, T& par) {
  using std::abs;
  using std::max;
  using std::min;
  using std::sqrt;
  const double dwarf = DBL_MIN;
  const bool singular = r == 0.0;
  T x = singular ? T(0.0) : T(qtb / r);
  T dxnorm = abs(diag * x);
  T fp = dxnorm - delta;
  if (fp <= 0.1 * delta) {
    par = 0.0;
    return x;
  }
  T parl = 0.0;
  if (!singular) {
    const T temp = abs(diag * (diag * x / dxnorm) / r);
    parl = ((fp / delta) / temp) / temp;
  }
  const T gnorm = abs(r * qtb / diag);
  T paru = gnorm / delta;
  if (paru == 0.0) paru = dwarf / min(delta, T(0.1));
  par = min(max(par, parl), paru);
  if (par == 0.0) par = gnorm / dxnorm;
  for (int iter = 1;; ++iter) {
    if (par == 0.0) par = max(T(dwarf), T(0.001 * paru));
    const T d = sqrt(par) * diag;
    const T sdiag = sqrt(r * r + d * d);
    x = r * qtb / (r * r + d * d);  // qrsolv
    dxnorm = abs(diag * x);
    const T fpOld = fp;
    fp = dxnorm - delta;
    if (abs(fp) <= 0.1 * delta || (parl == 0.0 && fp <= fpOld && fpOld < 0.0) || iter == 10)
      return x;
    const T temp = abs(diag * (diag * x / dxnorm) / sdiag);
    const T parc = ((fp / delta) / temp) / temp;
    if (fp > 0.0) parl = max(parl, par);
    if (fp < 0.0) paru = min(paru, par);
    par = max(parl, T(par + parc));
  }
}

}  // namespace

namespace internal {

template <class T>
T lmdif1(const std::function<T(const T&)>& fcn, T x, double ftol, double xtol, int maxfev,
         double stepFactor, int* evaluations) {
  using std::abs;
  using std::max;
  using std::min;
  using std::sqrt;
  const double epsmch = DBL_EPSILON, eps = std::sqrt(epsmch);
  int nfev = 1;
  T fvec = fcn(x);
  T fnorm = abs(fvec);
  T par = 0.0, delta = 0.0, xnorm = 0.0, diag = 0.0;
  auto done = [&](const T& result) {
    if (evaluations) *evaluations = nfev;
    return result;
  };
  for (int iter = 1;;) {
    // fdjac2 (forward difference), then qrfac of the 1×1 Jacobian: R = −J, Qᵀf = −f.
    T h = eps * abs(x);
    if (h == 0.0) h = eps;
    const T fjac = (fcn(x + h) - fvec) / h;
    nfev += 1;
    const T acnorm = abs(fjac);
    const T r = fjac != 0.0 ? T(-fjac) : T(0.0);
    const T qtf = fjac != 0.0 ? T(-fvec) : fvec;
    if (iter == 1) {
      diag = acnorm == 0.0 ? T(1.0) : acnorm;
      xnorm = abs(diag * x);
      delta = stepFactor * xnorm;
      if (delta == 0.0) delta = stepFactor;
    }
    T gnorm = 0.0;
    if (fnorm != 0.0 && acnorm != 0.0) gnorm = abs(r * (qtf / fnorm) / acnorm);
    if (gnorm <= 0.0) return done(x);  // gtol = 0
    diag = max(diag, acnorm);

    T ratio = 0.0;
    do {
      const T step = -lmpar1<T>(r, diag, qtf, delta, par);
      const T xTrial = x + step;
      const T pnorm = abs(diag * step);
      if (iter == 1) delta = min(delta, pnorm);
      const T fTrial = fcn(xTrial);
      nfev += 1;
      const T fnorm1 = abs(fTrial);
      T actred = -1.0;
      if (0.1 * fnorm1 < fnorm) actred = 1.0 - (fnorm1 / fnorm) * (fnorm1 / fnorm);
      const T temp1 = abs(r * step) / fnorm;
      const T temp2 = sqrt(par) * pnorm / fnorm;
      const T prered = temp1 * temp1 + temp2 * temp2 / 0.5;
      const T dirder = -(temp1 * temp1 + temp2 * temp2);
      ratio = prered != 0.0 ? T(actred / prered) : T(0.0);
      if (ratio <= 0.25) {
        T temp = actred >= 0.0 ? T(0.5) : T(0.5 * dirder / (dirder + 0.5 * actred));
        if (0.1 * fnorm1 >= fnorm || temp < 0.1) temp = 0.1;
        delta = temp * min(delta, T(pnorm / 0.1));
        par /= temp;
      } else if (par == 0.0 || ratio >= 0.75) {
        delta = pnorm / 0.5;
        par *= 0.5;
      }
      if (ratio >= 1e-4) {
        x = xTrial;
        xnorm = abs(diag * x);
        fvec = fTrial;
        fnorm = fnorm1;
        ++iter;
      }
      if (abs(actred) <= ftol && prered <= ftol && 0.5 * ratio <= 1.0) return done(x);
      if (delta <= xtol * xnorm) return done(x);
      if (nfev >= maxfev) return done(x);
      if (abs(actred) <= epsmch && prered <= epsmch && 0.5 * ratio <= 1.0) return done(x);
      if (delta <= epsmch * xnorm) return done(x);
      if (gnorm <= epsmch) return done(x);
    } while (ratio < 1e-4);
  }
}

double lmdif1(const std::function<double(double)>& fcn, double x, double ftol, double xtol,
              int maxfev, double stepFactor, int* evaluations) {
  const std::function<double(const double&)> f = [&fcn](const double& v) { return fcn(v); };
  return lmdif1<double>(f, x, ftol, xtol, maxfev, stepFactor, evaluations);
}

template <class T>
Vector3T<T> torusClosestLinePoint(const Vector3T<T>& from, const Vector3T<T>& to, double radius) {
  const Vector3T<T> dir = to - from;
  const std::function<T(const T&)> dist = [&](const T& u) {
    return circleDistance<T>(from + u * dir, radius);
  };
  const T u = lmdif1<T>(dist, T(0.0), 1e-4, 1e-4, 500, 0.2);
  return from + u * dir;
}

Vector3d torusClosestLinePoint(const Vector3d& from, const Vector3d& to, double radius) {
  return torusClosestLinePoint<double>(from, to, radius);
}

}  // namespace internal

template <class T>
WrapResultT<T> wrapTorus(const Vector3T<T>& P1, const Vector3T<T>& P2, double innerRadius,
                         double outerRadius, const WrapQuadrant& quadrant, bool singleWrap) {
  using V = Vector3T<T>;
  WrapResultT<T> res;
  // 1.–2. The line point nearest the centre circle, from either end.
  const V w1 = internal::torusClosestLinePoint<T>(P1, P2, outerRadius);
  const V w2 = internal::torusClosestLinePoint<T>(P2, P1, outerRadius);
  V w;
  if (quadrant.constrained) {
    const bool on1 = quadrant.onActiveSide(w1), on2 = quadrant.onActiveSide(w2);
    if (!on1 && !on2) return res;
    if (!on1)
      w = w2;
    else if (!on2)
      w = w1;
    else
      w = circleDistance<T>(w1, outerRadius) <= circleDistance<T>(w2, outerRadius) ? w1 : w2;
  } else {
    w = circleDistance<T>(w1, outerRadius) <= circleDistance<T>(w2, outerRadius) ? w1 : w2;
  }

  // 3. The tube near the circle point, as a cylinder along the circle's tangent whose "+x"
  // half faces the torus axis.
  V radial(w.x(), w.y(), T(0.0));
  // A line point on the torus axis has no nearest circle point; take the +x one.
  wrapmath::normalizeOrZero<T>(radial, radial);
  if (radial.isZero(0.0)) radial = V::UnitX();
  const V c = outerRadius * radial;
  Matrix3T<T> R;  // columns: cylinder axes in W
  R.col(0) = -radial;
  R.col(1) = V(T(0.0), T(0.0), T(-1.0));
  R.col(2) = R.col(0).cross(R.col(1));
  WrapQuadrant plusX;
  plusX.constrained = true;
  plusX.axis = 0;
  plusX.sign = 1;
  const WrapResultT<T> cyl =
      wrapCylinder<T>(V(R.transpose() * (P1 - c)), V(R.transpose() * (P2 - c)), innerRadius,
                      10000.0, plusX, singleWrap);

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

WrapResult wrapTorus(const Vector3d& P1, const Vector3d& P2, double innerRadius, double outerRadius,
                     const WrapQuadrant& quadrant, bool singleWrap) {
  return wrapTorus<double>(P1, P2, innerRadius, outerRadius, quadrant, singleWrap);
}

template WrapResultT<double> wrapTorus<double>(const Vector3T<double>&, const Vector3T<double>&,
                                               double, double, const WrapQuadrant&, bool);
template WrapResultT<DualL> wrapTorus<DualL>(const Vector3T<DualL>&, const Vector3T<DualL>&, double,
                                             double, const WrapQuadrant&, bool);

}  // namespace musco
