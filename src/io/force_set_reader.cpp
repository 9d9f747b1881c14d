#include "io/force_set_reader.hpp"

#include "common/error.hpp"
#include "io/osim_context.hpp"

namespace musco {

std::vector<ActuatorSpec> readForceSetActuators(const std::string& path, const ModelSpec& model,
                                                std::vector<std::string>& skipped) {
  const internal::XmlFile xml = internal::XmlFile::load(path);
  const pugi::xml_node root = xml.root();
  const pugi::xml_node set = std::string(root.name()) == "ForceSet" ? root : root.child("ForceSet");
  if (!set)
    throw InputError(path, xml.lineOf(root),
                     "expected an <OpenSimDocument> holding a <ForceSet>, found <" +
                         std::string(root.name()) + "> without one");
  ModelSpec scratch;  // the resolvers need the model's names only
  scratch.bodies = model.bodies;
  internal::OsimContext ctx{xml, scratch, {}, {}, {}, {}};
  for (std::size_t b = 0; b < model.bodies.size(); ++b)
    ctx.bodies[model.bodies[b].name] = static_cast<int>(b);
  for (std::size_t c = 0; c < model.coordinates.size(); ++c)
    ctx.coordinates[model.coordinates[c].name] = static_cast<int>(c);

  std::vector<ActuatorSpec> out;
  for (pugi::xml_node f : internal::objectsOf(set)) {
    ActuatorSpec a;
    if (internal::readActuator(ctx, f, a))
      out.push_back(a);
    else
      ctx.skip(f, "ForceSet in " + path);
  }
  skipped.insert(skipped.end(), scratch.skipped.begin(), scratch.skipped.end());
  return out;
}

}  // namespace musco
