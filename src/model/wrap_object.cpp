#include "model/wrap_object.hpp"

#include "common/error.hpp"
#include "model/wrap_cylinder.hpp"
#include "model/wrap_sphere.hpp"
#include "model/wrap_torus.hpp"

namespace musco {

Eigen::Matrix3d bodyFixedXYZ(const Vec3d& a) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(a[0], Vector3d::UnitX()) * AngleAxisd(a[1], Vector3d::UnitY()) *
          AngleAxisd(a[2], Vector3d::UnitZ()))
      .toRotationMatrix();
}

WrapObject::WrapObject(const WrapObjectSpec& spec, const std::string& file)
    : name_(spec.name), type_(spec.type), body_(spec.body), active_(spec.active) {
  const std::string element = "wrap object '" + spec.name + "'";
  switch (spec.type) {
    case WrapObjectSpec::Type::Cylinder:
      if (!(spec.radius > 0) || !(spec.length > 0))
        throw InputError(file, element, "expected a WrapCylinder radius and length > 0");
      break;
    case WrapObjectSpec::Type::Sphere:
      if (!(spec.radius > 0)) throw InputError(file, element, "expected a WrapSphere radius > 0");
      break;
    case WrapObjectSpec::Type::Ellipsoid:
      if (!(spec.dimensions[0] > 0) || !(spec.dimensions[1] > 0) || !(spec.dimensions[2] > 0))
        throw InputError(file, element, "expected WrapEllipsoid dimensions > 0");
      break;
    case WrapObjectSpec::Type::Torus:
      if (!(spec.innerRadius > 0) || !(spec.outerRadius > 0))
        throw InputError(file, element, "expected a WrapTorus inner_radius and outer_radius > 0");
      break;
  }
  radius_ = spec.radius;
  length_ = spec.length;
  dimensions_ = Eigen::Vector3d(spec.dimensions[0], spec.dimensions[1], spec.dimensions[2]);
  innerRadius_ = spec.innerRadius;
  outerRadius_ = spec.outerRadius;
  quadrant_ = parseWrapQuadrant(spec.quadrant, file, element);
  X_BW_.linear() = bodyFixedXYZ(spec.xyzBodyRotation);
  X_BW_.translation() =
      Eigen::Vector3d(spec.translation[0], spec.translation[1], spec.translation[2]);
}

template <class T>
WrapResultT<T> WrapObject::wrapLine(const Vector3T<T>& P1, const Vector3T<T>& P2, bool singleWrap,
                                    WrapMethod method) const {
  switch (type_) {
    case WrapObjectSpec::Type::Sphere:
      return wrapSphere<T>(P1, P2, radius_, quadrant_);
    case WrapObjectSpec::Type::Ellipsoid:
      return wrapEllipsoid<T>(P1, P2, dimensions_, quadrant_, method);
    case WrapObjectSpec::Type::Torus:
      return wrapTorus<T>(P1, P2, innerRadius_, outerRadius_, quadrant_, singleWrap);
    case WrapObjectSpec::Type::Cylinder:
      break;
  }
  return wrapCylinder<T>(P1, P2, radius_, length_, quadrant_, singleWrap);
}

WrapResult WrapObject::wrapLine(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2,
                                bool singleWrap, WrapMethod method) const {
  return wrapLine<double>(P1, P2, singleWrap, method);
}

template WrapResultT<double> WrapObject::wrapLine<double>(const Vector3T<double>&,
                                                          const Vector3T<double>&, bool,
                                                          WrapMethod) const;
template WrapResultT<DualL> WrapObject::wrapLine<DualL>(const Vector3T<DualL>&,
                                                        const Vector3T<DualL>&, bool,
                                                        WrapMethod) const;

}  // namespace musco
