#include "common/error.hpp"

namespace musco {
namespace {
std::string located(const std::string& file, int line, const std::string& message) {
  if (file.empty()) return message;
  if (line > 0) return file + ":" + std::to_string(line) + ": " + message;
  return file + ": " + message;
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& message)
    : Error(located(file, line, message)), file_(file), line_(line) {}

InputError::InputError(const std::string& file, const std::string& element,
                       const std::string& message)
    : Error(located(file, 0, element + ": " + message)), file_(file), element_(element) {}

void assertionFailed(const char* expr, const char* file, int line) {
  throw Error(std::string("internal error (a bug in musco): ") + expr + " failed at " + file +
              ":" + std::to_string(line));
}
}  // namespace musco
