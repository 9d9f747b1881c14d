#pragma once
// Small text helpers shared by the table and ExternalLoads readers (internal to io/).
#include <string>
#include <string_view>
#include <vector>

namespace musco::internal {

/// Removes leading and trailing spaces, tabs, CR and LF.
std::string_view trim(std::string_view s);
std::string lowercase(std::string_view s);
bool startsWith(std::string_view s, std::string_view prefix);

/// Splits on runs of spaces and tabs (no empty fields).
std::vector<std::string_view> splitWhitespace(std::string_view s);
/// Splits on every `separator` (empty fields kept).
std::vector<std::string_view> split(std::string_view s, char separator);

/// Parses the whole of `s` as a double (a leading '+', "nan" and "inf" accepted).
bool parseDouble(std::string_view s, double& value);

/// Reads a whole file; throws InputError(path, "file not found ...") when it cannot be opened.
std::string readFile(const std::string& path, const char* whatFile);

/// Splits text into lines, accepting LF, CRLF and lone CR line ends.
std::vector<std::string_view> splitLines(std::string_view text);

/// 1-based line number of byte `offset` in `text`.
int lineOfOffset(std::string_view text, size_t offset);

}  // namespace musco::internal
