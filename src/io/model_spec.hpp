#pragma once
// ModelSpec: a plain, Simbody-free description of an OpenSim model, as read from an `.osim`
// file (io/osim_reader) and consumed by model/ (Simbody system, paths, inverse dynamics) and
// muscle/ (muscle parameters). Units are SI throughout: m, kg, rad, N, s. Angles in the file
// (orientations, coordinate defaults and ranges) are radians already in `.osim`.
//
// Every property holds OpenSim's code default when the file omits it
// (../shared/docs/opensim-formats.md §3.4), so consumers never need to know what was omitted.
// Indices refer into the vectors of ModelSpec; body index 0 is always ground.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace musco {

using Vec3d = std::array<double, 3>;

/// An OpenSim Function. Evaluation lives in signal/function_eval (value and derivatives).
struct FunctionSpec {
  enum class Type {
    Constant,            ///< value
    Linear,              ///< coefficients {a, b}: a·x + b
    SimmSpline,          ///< knots x, y (Forsythe–Malcolm–Moler cubic)
    NaturalCubicSpline,  ///< knots x, y
    GCVSpline,           ///< knots x, y, degree (interpolating, error variance 0)
    PiecewiseLinear,     ///< knots x, y
    Polynomial,          ///< coefficients, highest order first
    Multiplier,          ///< scale · inner[0](x)
  };
  Type type = Type::Constant;
  double value = 0.0;
  std::vector<double> coefficients;
  std::vector<double> x, y;
  int degree = 5;
  double scale = 1.0;
  std::vector<FunctionSpec> inner;  ///< exactly one element for Multiplier
};

struct WrapObjectSpec {
  enum class Type { Cylinder, Sphere, Ellipsoid, Torus };
  std::string name;
  Type type = Type::Cylinder;
  int body = 0;                    ///< the body the wrap object is fixed to
  Vec3d xyzBodyRotation{0, 0, 0};  ///< body-fixed X-Y-Z rotation of W in the body (rad)
  Vec3d translation{0, 0, 0};      ///< origin of W in the body (m)
  std::string quadrant = "all";
  bool active = true;
  double radius = 1.0;        ///< cylinder, sphere (default 1 for cylinder)
  double length = 1.0;        ///< cylinder
  Vec3d dimensions{1, 1, 1};  ///< ellipsoid semi-axes
  double innerRadius = 0.0;   ///< torus
  double outerRadius = 0.0;   ///< torus
};

struct PathPointSpec {
  enum class Type { Fixed, Conditional, Moving };
  std::string name;
  Type type = Type::Fixed;
  int body = 0;
  Vec3d location{0, 0, 0};  ///< Fixed and Conditional (ignored for Moving, as OpenSim does)
  // Conditional: active iff range[0] - 1e-5 <= q(coordinate) <= range[1] + 1e-5.
  int coordinate = -1;  ///< -1: socket unconnected (point inactive)
  std::array<double, 2> range{0, 0};
  // Moving: location component k = movingFunction[k](clamp(q(movingCoordinate[k]))).
  std::array<FunctionSpec, 3> movingFunction;       ///< default Constant(0)
  std::array<int, 3> movingCoordinate{-1, -1, -1};  ///< -1: evaluate at 0
};

struct PathWrapSpec {
  int wrapObject = -1;  ///< index into ModelSpec::wrapObjects
  std::string method = "hybrid";
  std::array<int, 2> range{-1, -1};  ///< 1-based point range into `points`; < 1 means an end
};

struct GeometryPathSpec {
  std::vector<PathPointSpec> points;
  std::vector<PathWrapSpec> wraps;
};

/// OpenSim's MultivariatePolynomialFunction (signal/multivariate_polynomial.hpp has the
/// polynomial, its coefficient order and derivatives): C(dimension + order, order) coefficients.
struct MultivariatePolynomialSpec {
  int dimension = 0;
  int order = 0;
  std::vector<double> coefficients;
};

/// C(dimension + order, order), the coefficient count of a MultivariatePolynomialSpec.
inline long long multivariatePolynomialSize(int dimension, int order) {
  long long n = 1;  // Π_{i=1}^{p} (d + i) / i, exact in integers at every step
  for (int i = 1; i <= order; ++i) n = n * (dimension + i) / i;
  return n;
}

/// OpenSim 4.5's FunctionBasedPath with MultivariatePolynomialFunctions: lMT = P(x),
/// x_i = q(coordinates[i]), or frozenValues[i] where coordinates[i] = −1 (a coordinate removed
/// by a weld, held at its default-pose value). Moment arms and speed follow from the gradient of
/// P unless the file gives their own functions (model/function_based_path.hpp).
struct FunctionBasedPathSpec {
  std::vector<int> coordinates;      ///< per polynomial argument: index into ModelSpec::coordinates
  std::vector<double> frozenValues;  ///< per argument: the value used where coordinates[i] < 0
  MultivariatePolynomialSpec length;
  /// Empty, or one per argument: r_i(x) (moment_arm_functions, dimension d).
  std::vector<MultivariatePolynomialSpec> momentArms;
  /// l̇(x, ẋ) (lengthening_speed_function, dimension 2d: the d values, then the d speeds).
  std::optional<MultivariatePolynomialSpec> lengtheningSpeed;
  std::string origin;  ///< "file:line" of the <FunctionBasedPath>, for messages and `musco info`
};

struct BodySpec {
  std::string name;
  double mass = 0.0;
  Vec3d massCenter{0, 0, 0};
  /// About the mass center, in the body frame: Ixx Iyy Izz Ixy Ixz Iyz. As OpenSim uses it:
  /// an invalid file inertia is already replaced here (io/osim_inertia.hpp).
  std::array<double, 6> inertia{0, 0, 0, 0, 0, 0};
  /// Empty, or what replaced the file's inertia and why (printed by `musco info`).
  std::string inertiaNote;
};

struct CoordinateSpec {
  enum class MotionType { Rotational, Translational, Coupled };
  std::string name;
  int joint = -1;
  MotionType motionType = MotionType::Rotational;
  double defaultValue = 0.0;
  double defaultSpeed = 0.0;
  std::array<double, 2> range{
      -1e9, 1e9};  ///< internal units; the reader fills OpenSim's default when omitted
  bool clamped = false;
  bool locked = false;
  bool prescribed = false;
  std::optional<FunctionSpec> prescribedFunction;
};

struct FrameOffsetSpec {
  Vec3d translation{0, 0, 0};  ///< in the body (m)
  Vec3d orientation{0, 0, 0};  ///< body-fixed X-Y-Z (rad)
};

struct TransformAxisSpec {
  std::vector<int> coordinates;  ///< indices into ModelSpec::coordinates (may be empty)
  Vec3d axis{0, 0, 0};
  FunctionSpec function;  ///< already defaulted as OpenSim does (Linear(1,0) or Constant(0))
};

struct JointSpec {
  enum class Type { Custom, Pin, Weld, Universal, Ball, Planar, Slider, Free };
  std::string name;
  Type type = Type::Custom;
  int parentBody = 0;
  int childBody = 0;
  FrameOffsetSpec parentOffset;  ///< F in the parent body
  FrameOffsetSpec childOffset;   ///< M in the child body
  std::vector<int> coordinates;  ///< this joint's coordinates, in joint order
  /// Custom only: rotation1..3, translation1..3 (3 rotations then 3 translations).
  std::array<TransformAxisSpec, 6> spatialTransform;
};

struct CouplerSpec {
  std::string name;
  bool enforced = true;
  int dependentCoordinate = -1;
  std::vector<int> independentCoordinates;
  FunctionSpec function;
  double scaleFactor = 1.0;
};

/// Parameters of OpenSim's Millard2012Equilibrium curves (../shared/docs/millard-curves.md §5),
/// as written in the file (before the muscle's own rewrites of §6).
struct MillardCurvesSpec {
  // ActiveForceLengthCurve
  double minNormActiveFiberLength = 0.4441, transitionNormFiberLength = 0.73,
         maxNormActiveFiberLength = 1.8123, shallowAscendingSlope = 0.8616, minimumValue = 0.1;
  // ForceVelocityCurve
  double concentricSlopeAtVmax = 0.0, concentricSlopeNearVmax = 0.25, isometricSlope = 5.0,
         eccentricSlopeAtVmax = 0.0, eccentricSlopeNearVmax = 0.15,
         maxEccentricVelocityForceMultiplier = 1.4, concentricCurviness = 0.6,
         eccentricCurviness = 0.9;
  // FiberForceLengthCurve (optional triple: all set or all empty)
  double fiberStrainAtZeroForce = 0.0, fiberStrainAtOneNormForce = 0.7;
  std::optional<double> fiberStiffnessAtLowForce, fiberStiffnessAtOneNormForce, fiberCurviness;
  // TendonForceLengthCurve (optional triple)
  double tendonStrainAtOneNormForce = 0.049;
  std::optional<double> tendonStiffnessAtOneNormForce, tendonNormForceAtToeEnd, tendonCurviness;
};

struct ThelenSpec {
  double fmaxTendonStrain = 0.04, fmaxMuscleStrain = 0.6, kShapeActive = 0.45, kShapePassive = 5.0,
         af = 0.25, flen = 1.4;
};

struct DeGrooteFreglySpec {
  double activeForceWidthScale = 1.0;
  double passiveFiberStrainAtOneNormForce = 0.6;
  double tendonStrainAtOneNormForce = 0.049;
  double activationDynamicsSmoothing = 0.1;
  bool ignorePassiveFiberForce = false;
  std::string tendonComplianceDynamicsMode = "explicit";
};

struct MuscleSpec {
  enum class Type { Millard2012Equilibrium, Thelen2003, DeGrooteFregly2016 };
  std::string name;
  Type type = Type::Millard2012Equilibrium;
  bool appliesForce = true;
  double minControl = 0.0, maxControl = 1.0;
  double maxIsometricForce = 1000.0;
  double optimalFiberLength = 0.1;
  double tendonSlackLength = 0.2;
  double pennationAngleAtOptimal = 0.0;
  double maxContractionVelocity = 10.0;
  bool ignoreTendonCompliance = false;
  bool ignoreActivationDynamics = false;
  double defaultActivation = 0.05;  ///< Millard, Thelen 0.05; DGF 0.5
  double activationTimeConstant =
      0.010;  ///< type-specific default (Millard 0.010, Thelen 0.015, DGF 0.015)
  double deactivationTimeConstant = 0.040;            ///< Millard 0.040, Thelen 0.050, DGF 0.060
  double minimumActivation = 0.01;                    ///< Millard, Thelen (DGF has none: 0)
  double fiberDamping = 0.1;                          ///< Millard 0.1, Thelen 0, DGF 0
  double maximumPennationAngle = 1.4706289056333368;  ///< acos(0.1)
  GeometryPathSpec path;                              ///< empty when functionBasedPath is set
  /// Set: the muscle's path is a FunctionBasedPath (read from the model, or replacing `path`
  /// through applyFunctionBasedPathSet).
  std::optional<FunctionBasedPathSpec> functionBasedPath;
  MillardCurvesSpec millard;
  ThelenSpec thelen;
  DeGrooteFreglySpec degroote;
};

struct ActuatorSpec {
  enum class Type { Coordinate, Point, Torque };
  std::string name;
  Type type = Type::Coordinate;
  bool appliesForce = true;
  double optimalForce = 1.0;
  double minControl = -1e300, maxControl = 1e300;  ///< ±∞ unless the file says otherwise
  int coordinate = -1;                             ///< Coordinate
  // Point: force along `direction` at `point` on `body`.
  int body = 0;
  Vec3d point{0, 0, 0};
  bool pointIsGlobal = false;
  Vec3d direction{-1, 0, 0};  ///< OpenSim's PointActuator default is −x
  bool forceIsGlobal = false;
  // Torque: torque about `axis` on bodyA (and −torque on bodyB).
  int bodyA = 0, bodyB = 0;
  Vec3d axis{1, 0, 0};
  bool torqueIsGlobal = true;
};

struct CoordinateLimitForceSpec {
  std::string name;
  bool appliesForce = true;
  int coordinate = -1;
  double upperStiffness = 1.0, upperLimit = 0.0, lowerStiffness = 1.0, lowerLimit = 0.0,
         damping = 0.001,
         transition = 0.1;  ///< limits in the coordinate's user units (deg for rotational)
  bool computeDissipationEnergy = false;
};

struct ModelSpec {
  std::string name;
  std::string file;  ///< where it was read from (for messages)
  int documentVersion = 0;
  Vec3d gravity{0, -9.80665, 0};
  std::vector<BodySpec> bodies;  ///< [0] is ground
  std::vector<JointSpec> joints;
  std::vector<CoordinateSpec> coordinates;
  std::vector<CouplerSpec> couplers;
  std::vector<WrapObjectSpec> wrapObjects;
  std::vector<MuscleSpec> muscles;
  std::vector<ActuatorSpec> actuators;
  std::vector<CoordinateLimitForceSpec> limitForces;
  /// Elements read but not modelled, e.g. "ContactHalfSpace 'floor' (ForceSet)": printed as a
  /// warning and by `musco info`, never dropped silently.
  std::vector<std::string> skipped;
};

/// Warns "FILE: not modelled: WHAT" for each of spec.skipped, once per process (warningOnce:
/// the commands that load one model several times say it once).
void warnNotModelled(const ModelSpec& spec);

/// "/jointset/<joint>/<coordinate>" of ModelSpec coordinate `c` (OpenSim's component path, the
/// prefix of the /value, /speed columns of Moco's tables).
std::string coordinatePath(const ModelSpec& spec, int c);

}  // namespace musco
