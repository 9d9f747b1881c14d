#pragma once
// `musco solve --write-setup F.toml`: a problem file (docs/solve.md) with every table and key,
// each under a one-line comment, set to its default. The defaults are read from ProblemFile's
// and TranscriptionOptions' own initialisers, so the template cannot drift from the reader;
// the keys a problem names itself ([bounds], [goals.<name>], [parameters], [constraints.<name>],
// [path-constraints.<name>]) are written as commented-out examples. Only [model] file is a
// placeholder to replace: with it the file reads back (readProblemFile) as the defaults.
#include <string>

namespace musco {

/// The template's text; `modelFile` is written as [model] file (e.g. "model.osim").
std::string problemFileTemplate(const std::string& modelFile);

}  // namespace musco
