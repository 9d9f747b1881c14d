#pragma once
// Writes a whole file or nothing: the text goes to a temporary file in the target's folder,
// which is renamed over the target only once everything is written. A failure leaves no partial
// output and never clobbers an existing file. Throws InputError for a missing folder or a folder
// given as the target, Error when the write itself fails.
#include <string>

namespace musco {

void writeFileAtomically(const std::string& path, const std::string& text);
/// The InputErrors writeFileAtomically would throw for `path`, checked before a long
/// computation so that a wrong output path fails at once.
void checkOutputPath(const std::string& path);

}  // namespace musco
