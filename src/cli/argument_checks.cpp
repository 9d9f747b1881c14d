#include "cli/argument_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "common/error.hpp"

namespace musco::cli {
namespace {

bool isNaNLiteral(std::string value) {
  std::transform(value.begin(), value.end(), value.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!value.empty() && (value[0] == '+' || value[0] == '-')) value.erase(0, 1);
  return value == "nan" || value.rfind("nan(", 0) == 0;
}

void checkValue(const std::string& option, const std::string& value) {
  size_t begin = 0;
  while (begin <= value.size()) {
    const size_t end = std::min(value.find(',', begin), value.size());
    if (isNaNLiteral(value.substr(begin, end - begin)))
      throw InputError(fmt::format("{} {}: expected a number, found NaN", option, value));
    begin = end + 1;
  }
}

}  // namespace

void rejectNaNValues(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) continue;
    const size_t eq = a.find('=');
    if (eq != std::string::npos)
      checkValue(a.substr(0, eq), a.substr(eq + 1));
    else if (i + 1 < args.size())
      checkValue(a, args[i + 1]);
  }
}

}  // namespace musco::cli
