#pragma once
// What an input file is, judged by its content rather than its extension: an XML document
// (first non-blank character '<') is an ExternalLoads, a Model or a FunctionBasedPathSet
// (`Set_FunctionBasedPath_`) by the element inside
// <OpenSimDocument> (or its root element); anything else is taken for a table.
#include <string>

namespace musco {

enum class FileKind { Table, ExternalLoads, Model, FunctionBasedPathSet, OtherXml };

/// Throws InputError if the file is missing or is malformed XML. For OtherXml, `element`
/// (if given) receives the name of the element found.
FileKind detectFileKind(const std::string& path, std::string* element = nullptr);

}  // namespace musco
