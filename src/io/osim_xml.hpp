#pragma once
// XmlFile: a parsed `.osim`/`.xml` document that knows the line of every element, and the
// value readers the OpenSim readers share. pugixml reports byte offsets (node.offset_debug(),
// parse-result offsets); the file keeps the offsets of its line starts and converts them, so
// that every InputError names "file:line: <Element name='x'>: what was expected".
//
// OpenSim writes numbers as C locale text ("0.1", "-Inf", "Inf", "NaN") and booleans as
// "true"/"false"; vectors and lists are white-space separated (often with leading blanks).
#include <memory>
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco::internal {

class XmlFile {
 public:
  /// Reads and parses `path`; malformed XML → InputError with pugixml's message and the line.
  static XmlFile load(const std::string& path);
  /// Parses `text` (tests, embedded documents); `file` only names it in messages.
  static XmlFile fromString(const std::string& text, const std::string& file);

  XmlFile(XmlFile&&) = default;
  XmlFile& operator=(XmlFile&&) = default;

  const std::string& file() const { return file_; }
  pugi::xml_node root() const { return doc_->document_element(); }
  /// 1-based line of the element's start tag; 0 when unknown.
  int lineOf(pugi::xml_node node) const;
  /// "<Tag name='x'>" or "<Tag>".
  static std::string describe(pugi::xml_node node);
  /// InputError(file, line of node, describe(node) + ": " + message).
  [[noreturn]] void fail(pugi::xml_node node, const std::string& message) const;

  // Value readers. `parent.child(name)` is the property; an absent property gives the default.
  // A present but malformed value is an error naming the property, its element and line.
  std::optional<std::string> optString(pugi::xml_node parent, const char* name) const;
  std::string getString(pugi::xml_node parent, const char* name, const std::string& def = {}) const;
  std::optional<double> optDouble(pugi::xml_node parent, const char* name) const;
  double getDouble(pugi::xml_node parent, const char* name, double def) const;
  double requireDouble(pugi::xml_node parent, const char* name) const;
  int getInt(pugi::xml_node parent, const char* name, int def) const;
  std::optional<bool> optBool(pugi::xml_node parent, const char* name) const;
  bool getBool(pugi::xml_node parent, const char* name, bool def) const;
  std::vector<double> getDoubles(pugi::xml_node parent, const char* name) const;
  /// Exactly three numbers, or `def` when absent.
  Vec3d getVec3(pugi::xml_node parent, const char* name, const Vec3d& def) const;
  /// White-space separated names (empty when absent).
  std::vector<std::string> getNames(pugi::xml_node parent, const char* name) const;

  /// Parses a number (strtod, whole text) or fails naming `node`.
  double parseDouble(pugi::xml_node node, const std::string& text) const;
  std::vector<double> parseDoubles(pugi::xml_node node, const std::string& text) const;

 private:
  XmlFile() = default;
  void parse(const std::string& text);

  std::string file_;
  std::unique_ptr<pugi::xml_document> doc_;
  std::vector<std::size_t> lineStarts_;
};

/// Trimmed text content of an element ("" for none).
std::string textOf(pugi::xml_node node);
/// The element children of `<set><objects>…</objects></set>` (3.x and 4.x Sets alike).
std::vector<pugi::xml_node> objectsOf(pugi::xml_node set);
/// Last element of a component path: "/bodyset/pelvis" → "pelvis", "../femur_r" → "femur_r".
std::string lastPathElement(const std::string& path);

}  // namespace musco::internal
