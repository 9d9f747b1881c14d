#include "model/wrap_common.hpp"

#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace musco {

WrapQuadrant parseWrapQuadrant(const std::string& text, const std::string& file,
                               const std::string& element) {
  WrapQuadrant q;
  if (text == "all" || text == "All" || text == "ALL" || text == "Unassigned" || text.empty())
    return q;
  std::string s = text;
  int sign = 1;
  if (s.size() == 2 && (s[0] == '+' || s[0] == '-')) {
    sign = s[0] == '-' ? -1 : 1;
    s = s.substr(1);
  }
  if (s.size() == 1) {
    const char c = s[0];
    int axis = -1;
    if (c == 'x' || c == 'X') axis = 0;
    if (c == 'y' || c == 'Y') axis = 1;
    if (c == 'z' || c == 'Z') axis = 2;
    if (axis >= 0) {
      q.constrained = true;
      q.axis = axis;
      q.sign = sign;
      return q;
    }
  }
  throw InputError(file, element,
                   "quadrant '" + text +
                       "' is not one of x, +x, -x, y, +y, -y, z, +z, -z (either "
                       "case) or all");
}

namespace wrapmath {

double normalizeOrZero(const Eigen::Vector3d& v, Eigen::Vector3d& out) {
  const double mag = v.norm();
  if (mag < 2.2e-16)
    out.setZero();
  else
    out = v / mag;
  return mag;
}

bool intersectLines(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                    const Eigen::Vector3d& p4, Eigen::Vector3d& pInt1, double& s,
                    Eigen::Vector3d& pInt2, double& t) {
  Eigen::Vector3d vec1, vec2;
  const double mag1 = normalizeOrZero(p2 - p1, vec1);
  const double mag2 = normalizeOrZero(p4 - p3, vec2);
  const Eigen::Vector3d cross = vec1.cross(vec2);
  const double denom = cross.squaredNorm();
  if (std::abs(denom) <= 2e-13) {
    s = t = std::numeric_limits<double>::quiet_NaN();
    pInt1.setConstant(s);
    pInt2.setConstant(s);
    return false;
  }
  Eigen::Matrix3d mat;
  mat.row(0) = p3 - p1;
  mat.row(1) = vec2;
  mat.row(2) = cross;
  s = mat.determinant() / denom;
  pInt1 = p1 + s * vec1;
  mat.row(1) = vec1;
  t = mat.determinant() / denom;
  pInt2 = p3 + t * vec2;
  s /= mag1;
  t /= mag2;
  return true;
}

Eigen::Vector3d closestPointOnLine(const Eigen::Vector3d& pt, const Eigen::Vector3d& linePt,
                                   const Eigen::Vector3d& line) {
  Eigen::Vector3d dir;
  normalizeOrZero(line, dir);
  return linePt + (pt - linePt).dot(dir) * dir;
}

bool intersectSegmentPlane(const Eigen::Vector3d& pt1, const Eigen::Vector3d& pt2,
                           const Eigen::Vector3d& n, double d, Eigen::Vector3d& inter) {
  const Eigen::Vector3d vec = pt2 - pt1;
  const double dotprod = vec.dot(n);
  if (std::abs(dotprod) < 1e-5) return false;
  const double t = (-d - n.dot(pt1)) / dotprod;
  if (t < -1e-5 || t > 1.0 + 1e-5) return false;
  inter = pt1 + t * vec;
  return true;
}

void selectShortestPair(const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
                        const Eigen::Vector3d& r1a, const Eigen::Vector3d& r1b,
                        const Eigen::Vector3d& r2a, const Eigen::Vector3d& r2b, Eigen::Vector3d& r1,
                        Eigen::Vector3d& r2) {
  const Eigen::Vector3d u1a = unitOrZero(r1a - c1), u1b = unitOrZero(r1b - c1);
  const Eigen::Vector3d u2a = unitOrZero(r2a - c2), u2b = unitOrZero(r2b - c2);
  const double daa = u1a.dot(u2a), dab = u1a.dot(u2b), dba = u1b.dot(u2a), dbb = u1b.dot(u2b);
  if (daa > dab && daa > dba && daa > dbb) {
    r1 = r1a;
    r2 = r2a;
  } else if (dab > dba && dab > dbb) {
    r1 = r1a;
    r2 = r2b;
  } else if (dba > dbb) {
    r1 = r1b;
    r2 = r2a;
  } else {
    r1 = r1b;
    r2 = r2b;
  }
}

}  // namespace wrapmath
}  // namespace musco
