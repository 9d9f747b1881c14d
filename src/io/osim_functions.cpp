// OpenSim Function elements → FunctionSpec (../shared/docs/opensim-formats.md §3.1, §3.3).
// Types: LinearFunction (coefficients a b, default 1 0), Constant (value, default 0),
// SimmSpline / NaturalCubicSpline / PiecewiseLinearFunction (x, y), GCVSpline (x, y, degree
// or half_order), PolynomialFunction (coefficients, highest order first), MultiplierFunction
// (function, scale). 3.x writes `<function><X>`, 4.x `<X name="function">`.
#include <string>

#include "io/osim_context.hpp"

namespace musco::internal {

namespace {

const char* const kFunctionTypes[] = {"LinearFunction",     "Constant",
                                      "SimmSpline",         "NaturalCubicSpline",
                                      "GCVSpline",          "PiecewiseLinearFunction",
                                      "PolynomialFunction", "MultiplierFunction"};

std::string functionTypeList() {
  std::string s;
  for (const char* t : kFunctionTypes) s += (s.empty() ? "" : ", ") + std::string(t);
  return s;
}

void readKnots(const XmlFile& xml, pugi::xml_node fn, FunctionSpec& f, std::size_t minKnots) {
  f.x = xml.getDoubles(fn, "x");
  f.y = xml.getDoubles(fn, "y");
  if (f.x.size() != f.y.size())
    xml.fail(fn, "expected as many <y> values as <x> values, found " + std::to_string(f.x.size()) +
                     " x and " + std::to_string(f.y.size()) + " y");
  if (f.x.size() < minKnots)
    xml.fail(fn, "expected at least " + std::to_string(minKnots) + " knots, found " +
                     std::to_string(f.x.size()));
  // A repeated knot divides by a zero knot interval (NaN in OpenSim's splines, and in ours).
  for (std::size_t i = 1; i < f.x.size(); ++i)
    if (!(f.x[i] > f.x[i - 1]))
      xml.fail(fn, "knots <x> must be strictly increasing, found " + std::to_string(f.x[i - 1]) +
                       " then " + std::to_string(f.x[i]));
}

/// MultiplierFunctions nest by recursion; a hostile file nesting them 10^5 deep would
/// overflow the stack. No model nests them more than twice.
constexpr int kMaxFunctionNesting = 32;

int multiplierDepth(pugi::xml_node fn) {
  int depth = 0;
  for (pugi::xml_node n = fn; n && depth <= kMaxFunctionNesting; n = n.parent())
    if (std::string(n.name()) == "MultiplierFunction") ++depth;
  return depth;
}

}  // namespace

bool isFunctionType(const std::string& tag) {
  for (const char* t : kFunctionTypes)
    if (tag == t) return true;
  return false;
}

FunctionSpec readFunctionElement(const XmlFile& xml, pugi::xml_node fn) {
  const std::string tag = fn.name();
  FunctionSpec f;
  if (tag == "LinearFunction") {
    f.type = FunctionSpec::Type::Linear;
    f.coefficients = {1.0, 0.0};
    if (fn.child("coefficients")) f.coefficients = xml.getDoubles(fn, "coefficients");
    if (f.coefficients.size() != 2)
      xml.fail(fn, "expected 2 <coefficients> (slope, intercept), found " +
                       std::to_string(f.coefficients.size()));
  } else if (tag == "Constant") {
    f.type = FunctionSpec::Type::Constant;
    f.value = xml.getDouble(fn, "value", 0.0);
  } else if (tag == "SimmSpline") {
    f.type = FunctionSpec::Type::SimmSpline;
    readKnots(xml, fn, f, 2);
  } else if (tag == "NaturalCubicSpline") {
    f.type = FunctionSpec::Type::NaturalCubicSpline;
    readKnots(xml, fn, f, 2);
  } else if (tag == "PiecewiseLinearFunction") {
    f.type = FunctionSpec::Type::PiecewiseLinear;
    readKnots(xml, fn, f, 1);
  } else if (tag == "GCVSpline") {
    f.type = FunctionSpec::Type::GCVSpline;
    if (!fn.child("y"))
      xml.fail(fn, "expected knots <x> and <y> (only interpolating GCV splines are supported)");
    f.degree =
        fn.child("degree") ? xml.getInt(fn, "degree", 5) : 2 * xml.getInt(fn, "half_order", 3) - 1;
    if (f.degree < 1 || f.degree > 7 || f.degree % 2 == 0)
      xml.fail(fn, "expected an odd degree 1, 3, 5 or 7, found " + std::to_string(f.degree));
    readKnots(xml, fn, f, static_cast<std::size_t>(f.degree + 1));
  } else if (tag == "PolynomialFunction") {
    f.type = FunctionSpec::Type::Polynomial;
    f.coefficients = xml.getDoubles(fn, "coefficients");
    if (f.coefficients.empty()) f.coefficients = {0.0};
  } else if (tag == "MultiplierFunction") {
    f.type = FunctionSpec::Type::Multiplier;
    if (multiplierDepth(fn) > kMaxFunctionNesting)
      xml.fail(fn, "MultiplierFunctions nested more than " + std::to_string(kMaxFunctionNesting) +
                       " deep");
    f.scale = xml.getDouble(fn, "scale", 1.0);
    std::optional<FunctionSpec> inner = readFunctionProperty(xml, fn, "function");
    if (!inner) xml.fail(fn, "expected an inner <function>");
    f.inner.push_back(std::move(*inner));
  } else {
    xml.fail(fn,
             "unknown function type '" + tag + "' (expected one of " + functionTypeList() + ")");
  }
  return f;
}

std::optional<FunctionSpec> readFunctionProperty(const XmlFile& xml, pugi::xml_node parent,
                                                 const char* name) {
  // 3.x (and 4.x MovingPathPoint): <name><X>…</X></name>.
  if (const pugi::xml_node wrapper = parent.child(name)) {
    for (pugi::xml_node c : wrapper.children())
      if (c.type() == pugi::node_element) return readFunctionElement(xml, c);
    return std::nullopt;
  }
  // 4.x: <X name="name">…</X>.
  for (pugi::xml_node c : parent.children())
    if (c.type() == pugi::node_element && std::string(c.attribute("name").value()) == name)
      return readFunctionElement(xml, c);
  return std::nullopt;
}

}  // namespace musco::internal
