#include "model/joint_welds.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "model/coupled_coordinates.hpp"
#include "model/joint_transform.hpp"
#include "signal/function_eval.hpp"

namespace musco {

namespace {

/// Which joints are welded and which coordinates disappear with them.
struct WeldPlan {
  std::vector<bool> weldJoint;  ///< per joint
  std::vector<bool> removed;    ///< per coordinate
  std::vector<int> fixedBy;     ///< per coordinate: the coupler that fixed it, or −1
  Eigen::VectorXd q0;           ///< the default pose
};

std::string quotedList(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

/// Follows enforced couplers from removed independents to their dependents, then welds every
/// joint all of whose coordinates are removed; a joint left with only some is an InputError.
void followCouplers(ModelSpec& spec, WeldPlan& plan) {
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < spec.couplers.size(); ++k) {
      const CouplerSpec& c = spec.couplers[k];
      if (!c.enforced) continue;  // CoordinateCouplers checked: exactly one independent
      const int i = c.independentCoordinates[0], d = c.dependentCoordinate;
      if (plan.removed[i] && !plan.removed[d]) {
        plan.removed[d] = true;
        plan.fixedBy[d] = static_cast<int>(k);
        changed = true;
      }
    }
  }
  for (std::size_t j = 0; j < spec.joints.size(); ++j) {
    const JointSpec& joint = spec.joints[j];
    if (plan.weldJoint[j] || joint.coordinates.empty()) continue;
    std::vector<std::string> kept;
    int fixed = -1;
    for (int c : joint.coordinates)
      if (!plan.removed[c])
        kept.push_back(spec.coordinates[c].name);
      else if (fixed < 0)
        fixed = c;
    if (fixed < 0) continue;
    const CouplerSpec& coupler = spec.couplers[plan.fixedBy[fixed]];
    const std::string independent = spec.coordinates[coupler.independentCoordinates[0]].name;
    if (!kept.empty())
      throw InputError("weldJoints: coupler '" + coupler.name + "' fixes coordinate '" +
                       spec.coordinates[fixed].name + "' of joint '" + joint.name +
                       "' because its independent coordinate '" + independent +
                       "' is welded, but the joint keeps " + quotedList(kept) + "; weld '" +
                       joint.name + "' too");
    plan.weldJoint[j] = true;
    spec.skipped.push_back("joint '" + joint.name + "' (welded too: its coordinate '" +
                           spec.coordinates[fixed].name + "' follows the welded coordinate '" +
                           independent + "' through CoordinateCouplerConstraint '" + coupler.name +
                           "')");
  }
}

/// Freezes every muscle path reference to a removed coordinate at its q₀ value.
void freezePathPoints(ModelSpec& spec, const WeldPlan& plan) {
  for (MuscleSpec& m : spec.muscles) {
    if (m.functionBasedPath) {
      FunctionBasedPathSpec& f = *m.functionBasedPath;
      for (std::size_t i = 0; i < f.coordinates.size(); ++i)
        if (f.coordinates[i] >= 0 && plan.removed[f.coordinates[i]]) {
          f.frozenValues[i] = plan.q0[f.coordinates[i]];
          f.coordinates[i] = -1;
        }
    }
    for (PathPointSpec& pt : m.path.points) {
      const auto removed = [&](int c) { return c >= 0 && plan.removed[c]; };
      if (pt.type == PathPointSpec::Type::Conditional && removed(pt.coordinate)) {
        const double q = plan.q0[pt.coordinate];
        const bool active = pt.range[0] - 1e-5 <= q && q <= pt.range[1] + 1e-5;
        if (active) pt.type = PathPointSpec::Type::Fixed;
        pt.coordinate = -1;  // Fixed, or a Conditional that is never active
      }
      if (pt.type != PathPointSpec::Type::Moving) continue;
      for (int k = 0; k < 3; ++k) {
        const int c = pt.movingCoordinate[k];
        if (!removed(c)) continue;
        const CoordinateSpec& q = spec.coordinates[c];
        const double x = std::clamp(plan.q0[c], q.range[0], q.range[1]);
        const std::string what = "muscle '" + m.name + "' path point '" + pt.name + "' " +
                                 std::string(1, char('x' + k)) + "_location";
        FunctionSpec frozen;
        try {
          frozen.value = CompiledFunction(pt.movingFunction[k], what).calcValue(x);
        } catch (const InputError&) {
          throw;
        } catch (const Error& e) {
          throw InputError(spec.file, what, e.what());
        }
        pt.movingFunction[k] = frozen;
        pt.movingCoordinate[k] = -1;  // a Constant evaluated at 0
      }
    }
  }
}

/// Removes the elements whose coordinate (`coordinateOf`, null for none) is removed, listing
/// them in `skipped` as `kind` 'name', and renumbers the others.
template <class T, class CoordinateOf>
void dropOrRenumber(std::vector<T>& elements, ModelSpec& spec, const WeldPlan& plan,
                    const std::vector<int>& map, const char* kind, CoordinateOf coordinateOf) {
  std::vector<T> kept;
  for (T& e : elements) {
    int* c = coordinateOf(e);
    if (c != nullptr && *c >= 0 && plan.removed[*c]) {
      spec.skipped.push_back(std::string(kind) + " '" + e.name +
                             "' (removed: its coordinate was welded)");
      continue;
    }
    if (c != nullptr && *c >= 0) *c = map[*c];
    kept.push_back(std::move(e));
  }
  elements = std::move(kept);
}

/// Drops couplers, actuators and limit forces on removed coordinates (listing them in
/// `skipped`) and renumbers every remaining coordinate index; map[c] < 0 marks removed ones.
void renumber(ModelSpec& spec, const WeldPlan& plan, const std::vector<int>& map) {
  const auto removed = [&](int c) { return c >= 0 && plan.removed[c]; };
  const auto to = [&](int& c) {
    if (c >= 0) c = map[c];
  };
  for (MuscleSpec& m : spec.muscles) {
    for (PathPointSpec& pt : m.path.points) {
      to(pt.coordinate);
      for (int& c : pt.movingCoordinate) to(c);
    }
    if (m.functionBasedPath)
      for (int& c : m.functionBasedPath->coordinates) to(c);
  }
  std::vector<CouplerSpec> couplers;
  for (std::size_t k = 0; k < spec.couplers.size(); ++k) {
    CouplerSpec& c = spec.couplers[k];
    const bool independentRemoved =
        std::any_of(c.independentCoordinates.begin(), c.independentCoordinates.end(), removed);
    if (removed(c.dependentCoordinate) || independentRemoved) {
      const std::string why =
          !c.enforced ? "it is disabled and one of its coordinates was welded"
          : plan.fixedBy[c.dependentCoordinate] == static_cast<int>(k)
              ? "its independent coordinate was welded, its dependent coordinate '" +
                    spec.coordinates[c.dependentCoordinate].name + "' fixed at its value there"
              : "its dependent coordinate was welded";
      spec.skipped.push_back("CoordinateCouplerConstraint '" + c.name + "' (removed: " + why + ")");
      continue;
    }
    to(c.dependentCoordinate);
    for (int& q : c.independentCoordinates) to(q);
    couplers.push_back(std::move(c));
  }
  spec.couplers = std::move(couplers);
  dropOrRenumber(spec.actuators, spec, plan, map, "CoordinateActuator", [](ActuatorSpec& a) {
    return a.type == ActuatorSpec::Type::Coordinate ? &a.coordinate : nullptr;
  });
  dropOrRenumber(spec.limitForces, spec, plan, map, "CoordinateLimitForce",
                 [](CoordinateLimitForceSpec& f) { return &f.coordinate; });
  for (JointSpec& j : spec.joints) {
    for (int& c : j.coordinates) to(c);
    for (TransformAxisSpec& axis : j.spatialTransform)
      for (int& c : axis.coordinates) to(c);
  }
  std::vector<CoordinateSpec> coordinates;
  for (std::size_t c = 0; c < map.size(); ++c)
    if (map[c] >= 0) coordinates.push_back(spec.coordinates[c]);
  spec.coordinates = std::move(coordinates);
}

}  // namespace

void weldJoints(ModelSpec& spec, const std::vector<std::string>& jointNames) {
  const int nq = static_cast<int>(spec.coordinates.size());
  WeldPlan plan;
  plan.weldJoint.assign(spec.joints.size(), false);
  plan.removed.assign(nq, false);
  plan.fixedBy.assign(nq, -1);
  bool any = false;
  for (const std::string& name : jointNames) {
    const auto it = std::find_if(spec.joints.begin(), spec.joints.end(),
                                 [&](const JointSpec& j) { return j.name == name; });
    if (it == spec.joints.end())
      throw InputError("weldJoints: the model has no joint named '" + name + "'");
    if (it->type == JointSpec::Type::Weld) continue;
    plan.weldJoint[it - spec.joints.begin()] = true;
    for (int c : it->coordinates) {
      if (c < 0 || c >= nq)
        throw InputError(spec.file, "joint '" + name + "'", "coordinate index out of range");
      plan.removed[c] = true;
    }
    any = true;
  }
  if (!any) return;
  plan.q0.resize(nq);
  for (int c = 0; c < nq; ++c) plan.q0[c] = spec.coordinates[c].defaultValue;
  CoordinateCouplers(spec).complete(plan.q0, nullptr, nullptr);
  followCouplers(spec, plan);

  // All transforms first: they read the joints' coordinates before any is removed.
  std::vector<Eigen::Isometry3d> X_FM(spec.joints.size(), Eigen::Isometry3d::Identity());
  for (std::size_t j = 0; j < spec.joints.size(); ++j)
    if (plan.weldJoint[j]) X_FM[j] = calcJointTransform(spec, spec.joints[j], plan.q0);
  for (std::size_t j = 0; j < spec.joints.size(); ++j) {
    if (!plan.weldJoint[j]) continue;
    JointSpec& joint = spec.joints[j];
    if (X_FM[j].matrix() != Eigen::Matrix4d::Identity())
      joint.parentOffset = toFrameOffset(calcOffsetTransform(joint.parentOffset) * X_FM[j]);
    joint.type = JointSpec::Type::Weld;
    joint.coordinates.clear();
    joint.spatialTransform = JointSpec{}.spatialTransform;
  }
  freezePathPoints(spec, plan);
  std::vector<int> map(nq, -1);
  for (int c = 0, next = 0; c < nq; ++c)
    if (!plan.removed[c]) map[c] = next++;
  renumber(spec, plan, map);
}

}  // namespace musco
