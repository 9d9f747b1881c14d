#include "io/osim_xml.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/error.hpp"

namespace musco::internal {

namespace {

constexpr double kMaxVec3Magnitude = 1e6;

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

}  // namespace

XmlFile XmlFile::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "expected an XML file, found a folder");
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, 0, "expected an XML file, found a device, pipe or socket");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return fromString(buffer.str(), path);
}

XmlFile XmlFile::fromString(const std::string& text, const std::string& file) {
  XmlFile x;
  x.file_ = file;
  x.parse(text);
  return x;
}

void XmlFile::parse(const std::string& text) {
  lineStarts_.assign(1, 0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lineStarts_.push_back(i + 1);
  doc_ = std::make_unique<pugi::xml_document>();
  // No encoding conversion (UTF-8 in, UTF-8 out), so pugixml's offsets index `text`.
  const pugi::xml_parse_result r =
      doc_->load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!r) {
    const auto it =
        std::upper_bound(lineStarts_.begin(), lineStarts_.end(),
                         static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, r.offset)));
    throw InputError(file_, static_cast<int>(it - lineStarts_.begin()),
                     std::string("malformed XML: ") + r.description());
  }
}

int XmlFile::lineOf(pugi::xml_node node) const {
  const std::ptrdiff_t off = node.offset_debug();
  if (off < 0) return 0;
  const auto it =
      std::upper_bound(lineStarts_.begin(), lineStarts_.end(), static_cast<std::size_t>(off));
  return static_cast<int>(it - lineStarts_.begin());
}

std::string XmlFile::describe(pugi::xml_node node) {
  std::string s = "<" + std::string(node.name());
  if (const pugi::xml_attribute a = node.attribute("name"))
    s += " name='" + std::string(a.value()) + "'";
  return s + ">";
}

void XmlFile::fail(pugi::xml_node node, const std::string& message) const {
  throw InputError(file_, lineOf(node), describe(node) + ": " + message);
}

std::optional<std::string> XmlFile::optString(pugi::xml_node parent, const char* name) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return std::nullopt;
  return textOf(c);
}

std::string XmlFile::getString(pugi::xml_node parent, const char* name,
                               const std::string& def) const {
  return optString(parent, name).value_or(def);
}

double XmlFile::parseDouble(pugi::xml_node node, const std::string& text) const {
  const std::string t = trim(text);
  if (t.empty()) fail(node, "expected a number, found nothing");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) fail(node, "expected a number, found '" + t + "'");
  // NaN is never a valid property; a literal beyond ±1.8e308 is a typo, not infinity (which
  // OpenSim writes as "Inf", for unbounded controls).
  if (std::isnan(v)) fail(node, "expected a number, found '" + t + "'");
  if (errno == ERANGE && std::isinf(v))
    fail(node, "'" + t + "' is out of the range of double precision numbers");
  return v;
}

std::vector<double> XmlFile::parseDoubles(pugi::xml_node node, const std::string& text) const {
  std::vector<double> out;
  for (const std::string& w : split(text)) out.push_back(parseDouble(node, w));
  return out;
}

std::optional<double> XmlFile::optDouble(pugi::xml_node parent, const char* name) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return std::nullopt;
  const std::string t = textOf(c);
  if (split(t).size() > 1) fail(c, "expected one number, found '" + t + "'");
  return parseDouble(c, t);
}

double XmlFile::getDouble(pugi::xml_node parent, const char* name, double def) const {
  return optDouble(parent, name).value_or(def);
}

double XmlFile::requireDouble(pugi::xml_node parent, const char* name) const {
  const std::optional<double> v = optDouble(parent, name);
  if (!v) fail(parent, std::string("missing required <") + name + ">");
  return *v;
}

int XmlFile::getInt(pugi::xml_node parent, const char* name, int def) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return def;
  const std::string t = textOf(c);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size()) fail(c, "expected an integer, found '" + t + "'");
  // Properties that are integers are small counts; beyond ±10^6 arithmetic on them may overflow.
  if (errno == ERANGE || v < -1000000 || v > 1000000)
    fail(c, "expected an integer of magnitude at most 1000000, found '" + t + "'");
  return static_cast<int>(v);
}

std::optional<bool> XmlFile::optBool(pugi::xml_node parent, const char* name) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return std::nullopt;
  std::string t = textOf(c);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  fail(c, "expected true or false, found '" + textOf(c) + "'");
}

bool XmlFile::getBool(pugi::xml_node parent, const char* name, bool def) const {
  return optBool(parent, name).value_or(def);
}

std::vector<double> XmlFile::getDoubles(pugi::xml_node parent, const char* name) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return {};
  return parseDoubles(c, textOf(c));
}

Vec3d XmlFile::getVec3(pugi::xml_node parent, const char* name, const Vec3d& def) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return def;
  const std::vector<double> v = parseDoubles(c, textOf(c));
  if (v.size() != 3) fail(c, "expected 3 numbers, found " + std::to_string(v.size()));
  // Locations, translations, orientations, axes and dimensions: no model comes near 10^6 (m or
  // rad), and beyond it the path and wrap algorithms overflow (a cast of 1e300 to int is
  // undefined behaviour there).
  for (double x : v)
    if (!(std::abs(x) <= kMaxVec3Magnitude))
      fail(c, "expected 3 finite numbers of magnitude at most 1e6, found '" + textOf(c) + "'");
  return {v[0], v[1], v[2]};
}

std::vector<std::string> XmlFile::getNames(pugi::xml_node parent, const char* name) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) return {};
  return split(textOf(c));
}

std::string textOf(pugi::xml_node node) { return trim(node.text().get()); }

std::vector<pugi::xml_node> objectsOf(pugi::xml_node set) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c : set.child("objects").children())
    if (c.type() == pugi::node_element) out.push_back(c);
  return out;
}

std::string lastPathElement(const std::string& path) {
  std::string p = trim(path);
  while (!p.empty() && p.back() == '/') p.pop_back();
  const std::size_t slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

}  // namespace musco::internal
