#include "io/file_kind.hpp"

#include <pugixml.hpp>

#include "common/error.hpp"
#include "io/text.hpp"

namespace musco {

FileKind detectFileKind(const std::string& path, std::string* element) {
  const std::string text = internal::readFile(path, "file");
  const size_t first = text.find_first_not_of(" \t\r\n");
  const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  if (first == std::string::npos) throw InputError(path, 0, "the file is empty");
  if (text[first] != '<' && !(bom && text.size() > 3 && text[3] == '<')) return FileKind::Table;

  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed)
    throw InputError(path, internal::lineOfOffset(text, static_cast<size_t>(parsed.offset)),
                     std::string("malformed XML: ") + parsed.description());
  pugi::xml_node node = doc.document_element();
  if (std::string(node.name()) == "OpenSimDocument")
    node = node.find_child([](const pugi::xml_node& n) { return n.type() == pugi::node_element; });
  const std::string name = node ? node.name() : "";
  if (name == "ExternalLoads") return FileKind::ExternalLoads;
  if (name == "Model") return FileKind::Model;
  if (name == "Set_FunctionBasedPath_") return FileKind::FunctionBasedPathSet;
  if (element) *element = name;
  return FileKind::OtherXml;
}

}  // namespace musco
