// ConstraintSet: CoordinateCouplerConstraint (../shared/docs/opensim-formats.md §3.1):
// q_dep = scale_factor · f(q_indep…). 4.x isEnforced, 3.x isDisabled (its negation).
// Other constraint types are listed in ModelSpec::skipped.
#include <string>

#include "io/osim_context.hpp"

namespace musco::internal {

void readConstraints(OsimContext& ctx, pugi::xml_node model) {
  const XmlFile& xml = ctx.xml;
  for (pugi::xml_node c : objectsOf(model.child("ConstraintSet"))) {
    if (std::string(c.name()) != "CoordinateCouplerConstraint") {
      ctx.skip(c, "ConstraintSet");
      continue;
    }
    CouplerSpec s;
    s.name = c.attribute("name").value();
    s.enforced = ctx.enabled(c, "isEnforced");
    std::optional<FunctionSpec> f = readFunctionProperty(xml, c, "coupled_coordinates_function");
    if (!f) xml.fail(c, "missing <coupled_coordinates_function>");
    s.function = std::move(*f);
    const pugi::xml_node indep = c.child("independent_coordinate_names");
    if (!indep) xml.fail(c, "missing <independent_coordinate_names>");
    for (const std::string& name : xml.getNames(c, "independent_coordinate_names"))
      s.independentCoordinates.push_back(ctx.coordinate(c, name, "independent_coordinate_names"));
    if (s.independentCoordinates.size() != 1)
      xml.fail(indep, "expected exactly one independent coordinate, found " +
                          std::to_string(s.independentCoordinates.size()));
    const pugi::xml_node dep = c.child("dependent_coordinate_name");
    if (!dep) xml.fail(c, "missing <dependent_coordinate_name>");
    s.dependentCoordinate = ctx.coordinate(c, textOf(dep), "dependent_coordinate_name");
    if (s.dependentCoordinate < 0) xml.fail(dep, "expected a coordinate name");
    s.scaleFactor = xml.getDouble(c, "scale_factor", 1.0);
    ctx.spec.couplers.push_back(std::move(s));
  }
}

}  // namespace musco::internal
