#pragma once
// Errors in three tiers (docs/architecture.md §9):
//  - InputError: the user's input is wrong. The message names the file, the line or element,
//    and what was expected, so the user can fix it without reading our code.
//  - Error: anything else the program cannot do (solver failure, I/O failure).
//  - MUSCO_ASSERT: a cheap internal invariant; a failure is a bug in musco.
#include <stdexcept>
#include <string>

namespace musco {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

class InputError : public Error {
public:
  /// "file:line: message" (line > 0), "file: message" (line <= 0) or "message" (file empty).
  InputError(const std::string& file, int line, const std::string& message);
  /// "file: <element>: message", for XML elements and table columns.
  InputError(const std::string& file, const std::string& element, const std::string& message);
  explicit InputError(const std::string& message) : Error(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The element or column the second constructor was given (empty otherwise).
  const std::string& element() const { return element_; }

private:
  std::string file_;
  int line_ = 0;
  std::string element_;
};

[[noreturn]] void assertionFailed(const char* expr, const char* file, int line);

}  // namespace musco

#define MUSCO_ASSERT(cond)                                                  \
  do {                                                                      \
    if (!(cond)) ::musco::assertionFailed(#cond, __FILE__, __LINE__);       \
  } while (0)
