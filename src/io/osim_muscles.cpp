// Muscles: Millard2012EquilibriumMuscle, Thelen2003Muscle, DeGrooteFregly2016Muscle with
// OpenSim's code defaults for every omitted property (../shared/docs/opensim-formats.md §3.4,
// ../shared/docs/millard-curves.md §5). `pennation_angle` is the pre-20302 name of
// `pennation_angle_at_optimal`. The path is the muscle's <GeometryPath> (3.x directly, 4.x
// `name="geometrypath"` or, from 40500, `name="path"`), or a 4.5 <FunctionBasedPath name="path">
// (io/function_based_paths.hpp). Unknown elements (e.g. Thelen
// parameters in a Millard muscle) are ignored, as OpenSim ignores them.
#include <string>

#include "io/osim_context.hpp"

namespace musco::internal {

namespace {

/// Reads an all-or-none optional triple; fails naming the curve if only some are given.
void readTriple(const XmlFile& xml, pugi::xml_node curve, const char* const names[3],
                std::optional<double>* out[3]) {
  int present = 0;
  for (int i = 0; i < 3; ++i) {
    *out[i] = xml.optDouble(curve, names[i]);
    present += out[i]->has_value() ? 1 : 0;
  }
  if (present != 0 && present != 3)
    xml.fail(curve, std::string("expected all or none of ") + names[0] + ", " + names[1] + " and " +
                        names[2]);
}

void readMillardCurves(const XmlFile& xml, pugi::xml_node m, MillardCurvesSpec& c) {
  if (const pugi::xml_node a = m.child("ActiveForceLengthCurve")) {
    c.minNormActiveFiberLength =
        xml.getDouble(a, "min_norm_active_fiber_length", c.minNormActiveFiberLength);
    c.transitionNormFiberLength =
        xml.getDouble(a, "transition_norm_fiber_length", c.transitionNormFiberLength);
    c.maxNormActiveFiberLength =
        xml.getDouble(a, "max_norm_active_fiber_length", c.maxNormActiveFiberLength);
    c.shallowAscendingSlope = xml.getDouble(a, "shallow_ascending_slope", c.shallowAscendingSlope);
    c.minimumValue = xml.getDouble(a, "minimum_value", c.minimumValue);
  }
  if (const pugi::xml_node v = m.child("ForceVelocityCurve")) {
    c.concentricSlopeAtVmax = xml.getDouble(v, "concentric_slope_at_vmax", c.concentricSlopeAtVmax);
    c.concentricSlopeNearVmax =
        xml.getDouble(v, "concentric_slope_near_vmax", c.concentricSlopeNearVmax);
    c.isometricSlope = xml.getDouble(v, "isometric_slope", c.isometricSlope);
    c.eccentricSlopeAtVmax = xml.getDouble(v, "eccentric_slope_at_vmax", c.eccentricSlopeAtVmax);
    c.eccentricSlopeNearVmax =
        xml.getDouble(v, "eccentric_slope_near_vmax", c.eccentricSlopeNearVmax);
    c.maxEccentricVelocityForceMultiplier = xml.getDouble(
        v, "max_eccentric_velocity_force_multiplier", c.maxEccentricVelocityForceMultiplier);
    c.concentricCurviness = xml.getDouble(v, "concentric_curviness", c.concentricCurviness);
    c.eccentricCurviness = xml.getDouble(v, "eccentric_curviness", c.eccentricCurviness);
  }
  if (const pugi::xml_node f = m.child("FiberForceLengthCurve")) {
    c.fiberStrainAtZeroForce = xml.getDouble(f, "strain_at_zero_force", c.fiberStrainAtZeroForce);
    c.fiberStrainAtOneNormForce =
        xml.getDouble(f, "strain_at_one_norm_force", c.fiberStrainAtOneNormForce);
    static const char* const names[3] = {"stiffness_at_low_force", "stiffness_at_one_norm_force",
                                         "curviness"};
    std::optional<double>* out[3] = {&c.fiberStiffnessAtLowForce, &c.fiberStiffnessAtOneNormForce,
                                     &c.fiberCurviness};
    readTriple(xml, f, names, out);
  }
  if (const pugi::xml_node t = m.child("TendonForceLengthCurve")) {
    c.tendonStrainAtOneNormForce =
        xml.getDouble(t, "strain_at_one_norm_force", c.tendonStrainAtOneNormForce);
    static const char* const names[3] = {"stiffness_at_one_norm_force", "norm_force_at_toe_end",
                                         "curviness"};
    std::optional<double>* out[3] = {&c.tendonStiffnessAtOneNormForce, &c.tendonNormForceAtToeEnd,
                                     &c.tendonCurviness};
    readTriple(xml, t, names, out);
  }
}

}  // namespace

bool readMuscle(const OsimContext& ctx, pugi::xml_node m, MuscleSpec& out) {
  const XmlFile& xml = ctx.xml;
  const std::string tag = m.name();
  MuscleSpec s;
  if (tag == "Millard2012EquilibriumMuscle") {
    s.type = MuscleSpec::Type::Millard2012Equilibrium;
    s.defaultActivation = 0.05;
    s.activationTimeConstant = 0.010;
    s.deactivationTimeConstant = 0.040;
    s.minimumActivation = 0.01;
    s.fiberDamping = 0.1;
  } else if (tag == "Thelen2003Muscle") {
    s.type = MuscleSpec::Type::Thelen2003;
    s.defaultActivation = 0.05;
    s.activationTimeConstant = 0.015;
    s.deactivationTimeConstant = 0.050;
    s.minimumActivation = 0.01;
    s.fiberDamping = 0.0;
  } else if (tag == "DeGrooteFregly2016Muscle") {
    s.type = MuscleSpec::Type::DeGrooteFregly2016;
    s.defaultActivation = 0.5;
    s.activationTimeConstant = 0.015;
    s.deactivationTimeConstant = 0.060;
    s.minimumActivation = 0.0;
    s.fiberDamping = 0.0;
  } else {
    return false;
  }
  s.name = m.attribute("name").value();
  if (s.name.empty()) xml.fail(m, "a muscle needs a name");
  const pugi::xml_node path = m.child("GeometryPath");
  const pugi::xml_node functionPath = m.child("FunctionBasedPath");
  if (functionPath) {
    s.functionBasedPath = readFunctionBasedPath(xml, functionPath, ctx.spec);
  } else if (path) {
    readGeometryPath(ctx, path, s.path);
  } else {
    for (pugi::xml_node c : m.children())
      if (std::string(c.attribute("name").value()) == "path") return false;  // other path types
    xml.fail(m, "missing <GeometryPath> or <FunctionBasedPath>");
  }

  s.appliesForce = ctx.enabled(m, "appliesForce");
  // Millard2012EquilibriumMuscle's and Thelen2003Muscle's constructors set min_control to the
  // *default* minimum_activation (0.01), not to the file's value; other muscles keep Muscle's 0.
  const bool minimumActivationFloor = s.type != MuscleSpec::Type::DeGrooteFregly2016;
  s.minControl = xml.getDouble(m, "min_control", minimumActivationFloor ? 0.01 : 0.0);
  s.maxControl = xml.getDouble(m, "max_control", 1.0);
  if (!(s.minControl <= s.maxControl)) xml.fail(m, "min_control exceeds max_control");
  s.maxIsometricForce = xml.getDouble(m, "max_isometric_force", 1000.0);
  s.optimalFiberLength = xml.getDouble(m, "optimal_fiber_length", 0.1);
  s.tendonSlackLength = xml.getDouble(m, "tendon_slack_length", 0.2);
  s.pennationAngleAtOptimal = m.child("pennation_angle_at_optimal")
                                  ? xml.getDouble(m, "pennation_angle_at_optimal", 0.0)
                                  : xml.getDouble(m, "pennation_angle", 0.0);
  s.maxContractionVelocity = xml.getDouble(m, "max_contraction_velocity", 10.0);
  s.ignoreTendonCompliance = xml.getBool(m, "ignore_tendon_compliance", false);
  s.ignoreActivationDynamics = xml.getBool(m, "ignore_activation_dynamics", false);
  s.defaultActivation = xml.getDouble(m, "default_activation", s.defaultActivation);
  s.activationTimeConstant = xml.getDouble(m, "activation_time_constant", s.activationTimeConstant);
  s.deactivationTimeConstant =
      xml.getDouble(m, "deactivation_time_constant", s.deactivationTimeConstant);
  s.fiberDamping = xml.getDouble(m, "fiber_damping", s.fiberDamping);
  if (s.maxIsometricForce <= 0 || s.optimalFiberLength <= 0 || s.tendonSlackLength < 0)
    xml.fail(m,
             "max_isometric_force, optimal_fiber_length and tendon_slack_length must be "
             "positive");

  switch (s.type) {
    case MuscleSpec::Type::Millard2012Equilibrium:
      s.minimumActivation = xml.getDouble(m, "minimum_activation", s.minimumActivation);
      s.maximumPennationAngle =
          xml.getDouble(m, "maximum_pennation_angle", s.maximumPennationAngle);
      readMillardCurves(xml, m, s.millard);
      break;
    case MuscleSpec::Type::Thelen2003: {
      ThelenSpec& t = s.thelen;
      s.minimumActivation = xml.getDouble(m, "minimum_activation", s.minimumActivation);
      s.maximumPennationAngle =
          xml.getDouble(m, "maximum_pennation_angle", s.maximumPennationAngle);
      t.fmaxTendonStrain = xml.getDouble(m, "FmaxTendonStrain", t.fmaxTendonStrain);
      t.fmaxMuscleStrain = xml.getDouble(m, "FmaxMuscleStrain", t.fmaxMuscleStrain);
      t.kShapeActive = xml.getDouble(m, "KshapeActive", t.kShapeActive);
      t.kShapePassive = xml.getDouble(m, "KshapePassive", t.kShapePassive);
      t.af = xml.getDouble(m, "Af", t.af);
      t.flen = xml.getDouble(m, "Flen", t.flen);
      break;
    }
    case MuscleSpec::Type::DeGrooteFregly2016: {
      DeGrooteFreglySpec& d = s.degroote;
      d.activeForceWidthScale =
          xml.getDouble(m, "active_force_width_scale", d.activeForceWidthScale);
      d.passiveFiberStrainAtOneNormForce = xml.getDouble(
          m, "passive_fiber_strain_at_one_norm_force", d.passiveFiberStrainAtOneNormForce);
      d.tendonStrainAtOneNormForce =
          xml.getDouble(m, "tendon_strain_at_one_norm_force", d.tendonStrainAtOneNormForce);
      d.activationDynamicsSmoothing =
          xml.getDouble(m, "activation_dynamics_smoothing", d.activationDynamicsSmoothing);
      d.ignorePassiveFiberForce =
          xml.getBool(m, "ignore_passive_fiber_force", d.ignorePassiveFiberForce);
      d.tendonComplianceDynamicsMode =
          xml.getString(m, "tendon_compliance_dynamics_mode", d.tendonComplianceDynamicsMode);
      if (d.tendonComplianceDynamicsMode != "explicit" &&
          d.tendonComplianceDynamicsMode != "implicit")
        xml.fail(m.child("tendon_compliance_dynamics_mode"),
                 "expected explicit or implicit, found '" + d.tendonComplianceDynamicsMode + "'");
      break;
    }
  }
  out = std::move(s);
  return true;
}

}  // namespace musco::internal
