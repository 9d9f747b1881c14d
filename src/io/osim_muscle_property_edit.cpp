#include "io/osim_muscle_property_edit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <pugixml.hpp>

#include "common/error.hpp"
#include "io/osim_xml.hpp"

namespace musco {
namespace {

using internal::XmlFile;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// One change of the text: replace [begin, end) with `text`.
struct Splice {
  size_t begin, end;
  std::string text;
};

pugi::xml_node findMuscle(const XmlFile& xml, const std::string& name) {
  pugi::xml_node found;
  int count = 0;
  std::vector<pugi::xml_node> stack{xml.root()};
  while (!stack.empty()) {
    const pugi::xml_node n = stack.back();
    stack.pop_back();
    if (endsWith(n.name(), "Muscle") && name == n.attribute("name").value() && count++ == 0)
      found = n;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
  if (count == 0)
    throw InputError(fmt::format("{}: no muscle named '{}' in the model", xml.file(), name));
  if (count > 1)
    throw InputError(fmt::format("{}:{}: {} muscles are named '{}'", xml.file(), xml.lineOf(found),
                                 count, name));
  return found;
}

/// The property's element path below the muscle element.
std::vector<std::string> propertyPath(const XmlFile& xml, pugi::xml_node muscle,
                                      MuscleProperty property) {
  switch (property) {
    case MuscleProperty::OptimalFiberLength:
      return {"optimal_fiber_length"};
    case MuscleProperty::TendonSlackLength:
      return {"tendon_slack_length"};
    case MuscleProperty::TendonStrainAtOneNormForce:
      break;
  }
  const std::string type = muscle.name();
  if (type == "DeGrooteFregly2016Muscle") return {"tendon_strain_at_one_norm_force"};
  if (type == "Thelen2003Muscle") return {"FmaxTendonStrain"};
  if (type.rfind("Millard2012", 0) == 0)
    return {"TendonForceLengthCurve", "strain_at_one_norm_force"};
  xml.fail(muscle, "a " + type + " has no tendon strain property that musco can write");
}

/// The white space before the first element child of `parent` (its indentation), or the
/// parent's own indentation plus a tab when it has none.
std::string childIndent(const std::string& text, pugi::xml_node parent) {
  auto lineIndent = [&](size_t at) {
    const size_t lineStart = text.rfind('\n', at);
    const size_t from = lineStart == std::string::npos ? 0 : lineStart + 1;
    size_t to = from;
    while (to < at && (text[to] == ' ' || text[to] == '\t')) ++to;
    return text.substr(from, to - from);
  };
  if (const pugi::xml_node first = parent.first_child();
      first && first.type() == pugi::node_element)
    return lineIndent(static_cast<size_t>(first.offset_debug()));
  return lineIndent(static_cast<size_t>(parent.offset_debug())) + "\t";
}

/// Where the start tag of `element` ends (one past its '>').
size_t startTagEnd(const XmlFile& xml, const std::string& text, pugi::xml_node element) {
  const size_t end = text.find('>', static_cast<size_t>(element.offset_debug()));
  if (end == std::string::npos || text[end - 1] == '/')
    xml.fail(element, "an empty element where a property list was expected");
  return end + 1;
}

Splice spliceFor(const XmlFile& xml, const std::string& text, pugi::xml_node muscle,
                 const std::vector<std::string>& path, const std::string& value) {
  pugi::xml_node parent = muscle;
  for (size_t level = 0; level < path.size(); ++level) {
    const pugi::xml_node child = parent.child(path[level].c_str());
    if (!child) {  // insert the rest of the path as the parent's first child
      std::string inner = value;
      for (size_t k = path.size(); k-- > level;)
        inner = "<" + path[k] + ">" + inner + "</" + path[k] + ">";
      const size_t at = startTagEnd(xml, text, parent);
      return {at, at, "\n" + childIndent(text, parent) + inner};
    }
    parent = child;
  }
  const pugi::xml_node data = parent.first_child();
  if (!data || data.type() != pugi::node_pcdata || data.next_sibling())
    xml.fail(parent, "expected a number");
  const size_t begin = static_cast<size_t>(data.offset_debug());
  const size_t end = text.find('<', begin);
  const std::string raw = text.substr(begin, end - begin);
  const size_t first = raw.find_first_not_of(" \t\r\n");
  const size_t last = raw.find_last_not_of(" \t\r\n");
  if (first == std::string::npos) xml.fail(parent, "expected a number");
  return {begin + first, begin + last + 1, value};
}

}  // namespace

std::string editMuscleProperties(const std::string& text, const std::string& file,
                                 const std::vector<MusclePropertyEdit>& edits) {
  const XmlFile xml = XmlFile::fromString(text, file);
  std::vector<Splice> splices;
  for (const MusclePropertyEdit& e : edits) {
    const pugi::xml_node muscle = findMuscle(xml, e.muscle);
    splices.push_back(spliceFor(xml, text, muscle, propertyPath(xml, muscle, e.property),
                                fmt::format("{}", e.value)));
  }
  // Apply from the end so earlier offsets stay valid; two inserts at one place keep their order.
  std::stable_sort(splices.begin(), splices.end(),
                   [](const Splice& a, const Splice& b) { return a.begin > b.begin; });
  std::string out = text;
  for (size_t i = 0; i < splices.size(); ++i) {
    if (i > 0 && splices[i].end > splices[i - 1].begin)
      throw InputError(fmt::format("{}: two edits of the same property", file));
    out.replace(splices[i].begin, splices[i].end - splices[i].begin, splices[i].text);
  }
  return out;
}

}  // namespace musco
