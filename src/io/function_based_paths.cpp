#include "io/function_based_paths.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "io/osim_context.hpp"

namespace musco {

namespace internal {

namespace {

/// A coordinate by name or path; "/jointset/<joint>/<coordinate>" must name its own joint.
int resolveCoordinate(const XmlFile& xml, pugi::xml_node at, const ModelSpec& spec,
                      const std::string& ref) {
  const std::string name = lastPathElement(ref);
  for (std::size_t c = 0; c < spec.coordinates.size(); ++c) {
    const CoordinateSpec& coord = spec.coordinates[c];
    if (coord.name != name) continue;
    const std::string prefix = "/jointset/";
    if (ref.compare(0, prefix.size(), prefix) == 0 && coord.joint >= 0) {
      const std::string joint =
          ref.substr(prefix.size(), ref.size() - prefix.size() - name.size() - 1);
      if (joint != spec.joints[coord.joint].name)
        xml.fail(at, fmt::format("coordinate path '{}': coordinate '{}' belongs to joint '{}'", ref,
                                 name, spec.joints[coord.joint].name));
    }
    return static_cast<int>(c);
  }
  xml.fail(at, fmt::format("coordinate path '{}': the model has no coordinate '{}'", ref, name));
}

/// The first element child of `n` (a function property holds one function element).
pugi::xml_node firstElement(pugi::xml_node n) {
  pugi::xml_node c = n.first_child();
  while (c && c.type() != pugi::node_element) c = c.next_sibling();
  return c;
}

/// A <MultivariatePolynomialFunction> element, checked: dimension (= `dimension` if > 0), order
/// and C(d + p, p) coefficients.
MultivariatePolynomialSpec readPolynomial(const XmlFile& xml, pugi::xml_node poly, int dimension,
                                          const char* what) {
  if (std::string(poly.name()) != "MultivariatePolynomialFunction")
    xml.fail(poly, fmt::format("expected a MultivariatePolynomialFunction as {}", what));
  MultivariatePolynomialSpec p;
  p.dimension = xml.getInt(poly, "dimension", 0);
  p.order = xml.getInt(poly, "order", 0);
  p.coefficients = xml.getDoubles(poly, "coefficients");
  if (dimension > 0 && p.dimension != dimension)
    xml.fail(poly, fmt::format("<dimension> {}: expected {} for {}", p.dimension, dimension, what));
  if (p.dimension < 1 || p.dimension > 32)
    xml.fail(poly, fmt::format("<dimension> {}: expected 1 to 32", p.dimension));
  if (p.order < 0 || p.order > 20)
    xml.fail(poly, fmt::format("<order> {}: expected 0 to 20", p.order));
  const long long n = multivariatePolynomialSize(p.dimension, p.order);
  if (static_cast<long long>(p.coefficients.size()) != n)
    xml.fail(poly.child("coefficients") ? poly.child("coefficients") : poly,
             fmt::format("a polynomial of dimension {} and order {} has C({}, {}) = {} "
                         "coefficients, found {}",
                         p.dimension, p.order, p.dimension + p.order, p.order, n,
                         p.coefficients.size()));
  return p;
}

/// The model-free part: the polynomials (checked) and the coordinate paths (counted).
FunctionBasedPathEntry parseFunctionBasedPath(const XmlFile& xml, pugi::xml_node path) {
  FunctionBasedPathEntry out;
  out.force = path.attribute("name").value();
  out.origin = fmt::format("{}:{}", xml.file(), xml.lineOf(path));
  const pugi::xml_node lengthNode = path.child("length_function");
  if (!lengthNode) xml.fail(path, "missing <length_function>");
  const pugi::xml_node lengthElement = firstElement(lengthNode);
  if (!lengthElement) xml.fail(lengthNode, "expected a MultivariatePolynomialFunction");
  out.polynomial = readPolynomial(xml, lengthElement, 0, "length_function");
  const int d = out.polynomial.dimension;
  const pugi::xml_node coordsNode = path.child("coordinate_paths");
  out.coordinatePaths = xml.getNames(path, "coordinate_paths");
  if (static_cast<int>(out.coordinatePaths.size()) != d)
    xml.fail(coordsNode ? coordsNode : path,
             fmt::format("{} coordinate paths for a polynomial of dimension {} (expected one "
                         "per dimension)",
                         out.coordinatePaths.size(), d));
  if (const pugi::xml_node arms = path.child("moment_arm_functions")) {
    for (pugi::xml_node f = firstElement(arms); f; f = f.next_sibling())
      if (f.type() == pugi::node_element)
        out.momentArms.push_back(readPolynomial(xml, f, d, "moment_arm_functions"));
    if (!out.momentArms.empty() && static_cast<int>(out.momentArms.size()) != d)
      xml.fail(arms, fmt::format("{} moment arm functions for {} coordinates (expected one each)",
                                 out.momentArms.size(), d));
  }
  if (const pugi::xml_node speed = path.child("lengthening_speed_function"))
    if (const pugi::xml_node f = firstElement(speed))
      out.lengtheningSpeed = readPolynomial(xml, f, 2 * d, "lengthening_speed_function");
  return out;
}

}  // namespace

FunctionBasedPathSpec readFunctionBasedPath(const XmlFile& xml, pugi::xml_node path,
                                            const ModelSpec& spec) {
  FunctionBasedPathEntry entry = parseFunctionBasedPath(xml, path);
  FunctionBasedPathSpec out;
  out.origin = entry.origin;
  out.length = std::move(entry.polynomial);
  out.momentArms = std::move(entry.momentArms);
  out.lengtheningSpeed = std::move(entry.lengtheningSpeed);
  const pugi::xml_node coordsNode = path.child("coordinate_paths");
  for (const std::string& ref : entry.coordinatePaths) {
    const int c = resolveCoordinate(xml, coordsNode, spec, ref);
    for (int previous : out.coordinates)
      if (previous == c) xml.fail(coordsNode, fmt::format("coordinate path '{}' repeated", ref));
    out.coordinates.push_back(c);
  }
  out.frozenValues.assign(out.coordinates.size(), 0.0);
  return out;
}

}  // namespace internal

namespace {

/// The <FunctionBasedPath> objects of a Set_FunctionBasedPath_ document.
std::vector<pugi::xml_node> setObjects(const internal::XmlFile& xml) {
  const pugi::xml_node root = xml.root();
  const pugi::xml_node set =
      std::string(root.name()) == "OpenSimDocument" ? root.child("Set_FunctionBasedPath_") : root;
  if (std::string(set.name()) != "Set_FunctionBasedPath_")
    xml.fail(root, "expected a <Set_FunctionBasedPath_> (Moco's FunctionBasedPathSet file)");
  std::vector<pugi::xml_node> objects = internal::objectsOf(set);
  for (pugi::xml_node p : objects)
    if (std::string(p.name()) != "FunctionBasedPath") xml.fail(p, "expected a FunctionBasedPath");
  return objects;
}

int applySet(const internal::XmlFile& xml, ModelSpec& spec) {
  std::vector<bool> replaced(spec.muscles.size(), false);
  int count = 0;
  for (pugi::xml_node p : setObjects(xml)) {
    const std::string ref = p.attribute("name").value();
    const std::string name = internal::lastPathElement(ref);
    std::size_t m = 0;
    while (m < spec.muscles.size() && spec.muscles[m].name != name) ++m;
    if (m == spec.muscles.size())
      xml.fail(p, fmt::format("names force '{}', but model '{}' has no muscle '{}'", ref, spec.file,
                              name));
    if (replaced[m]) xml.fail(p, fmt::format("a second path for muscle '{}'", name));
    MuscleSpec& muscle = spec.muscles[m];
    muscle.functionBasedPath = internal::readFunctionBasedPath(xml, p, spec);
    muscle.path = GeometryPathSpec{};
    replaced[m] = true;
    ++count;
  }
  return count;
}

}  // namespace

int applyFunctionBasedPathSetString(const std::string& text, const std::string& file,
                                    ModelSpec& spec) {
  return applySet(internal::XmlFile::fromString(text, file), spec);
}

int applyFunctionBasedPathSet(const std::string& file, ModelSpec& spec) {
  return applySet(internal::XmlFile::load(file), spec);
}

std::vector<FunctionBasedPathEntry> readFunctionBasedPathSet(const std::string& file) {
  const internal::XmlFile xml = internal::XmlFile::load(file);
  std::vector<FunctionBasedPathEntry> out;
  for (pugi::xml_node p : setObjects(xml)) out.push_back(internal::parseFunctionBasedPath(xml, p));
  return out;
}

namespace {

/// A <MultivariatePolynomialFunction> element at `indent` tabs, full-precision coefficients.
std::string formatPolynomial(const MultivariatePolynomialSpec& p, int indent) {
  const std::string tab(indent, '\t');
  std::string coefficients;
  for (double c : p.coefficients)
    coefficients += (coefficients.empty() ? "" : " ") + fmt::format("{:.17g}", c);
  return fmt::format(
      "{0}<MultivariatePolynomialFunction>\n{0}\t<coefficients>{1}</coefficients>\n"
      "{0}\t<dimension>{2}</dimension>\n{0}\t<order>{3}</order>\n"
      "{0}</MultivariatePolynomialFunction>\n",
      tab, coefficients, p.dimension, p.order);
}

}  // namespace

std::string formatFunctionBasedPathSet(const ModelSpec& spec) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40600\">\n"
      "\t<Set_FunctionBasedPath_>\n\t\t<objects>\n";
  for (const MuscleSpec& m : spec.muscles) {
    if (!m.functionBasedPath) continue;
    const FunctionBasedPathSpec& f = *m.functionBasedPath;
    std::string coordinates;
    for (int c : f.coordinates) {
      if (c < 0)
        throw Error("formatFunctionBasedPathSet: muscle '" + m.name +
                    "' has a welded polynomial argument, which a file cannot name");
      const CoordinateSpec& coord = spec.coordinates[c];
      coordinates += (coordinates.empty() ? "" : " ") + std::string("/jointset/") +
                     spec.joints[coord.joint].name + "/" + coord.name;
    }
    out += fmt::format(
        "\t\t\t<FunctionBasedPath name=\"/forceset/{}\">\n"
        "\t\t\t\t<coordinate_paths>{}</coordinate_paths>\n"
        "\t\t\t\t<length_function>\n{}\t\t\t\t</length_function>\n",
        m.name, coordinates, formatPolynomial(f.length, 5));
    if (!f.momentArms.empty()) {
      out += "\t\t\t\t<moment_arm_functions>\n";
      for (const MultivariatePolynomialSpec& r : f.momentArms) out += formatPolynomial(r, 5);
      out += "\t\t\t\t</moment_arm_functions>\n";
    }
    if (f.lengtheningSpeed)
      out += "\t\t\t\t<lengthening_speed_function>\n" + formatPolynomial(*f.lengtheningSpeed, 5) +
             "\t\t\t\t</lengthening_speed_function>\n";
    out += "\t\t\t</FunctionBasedPath>\n";
  }
  return out + "\t\t</objects>\n\t</Set_FunctionBasedPath_>\n</OpenSimDocument>\n";
}

}  // namespace musco
