#include "common/log.hpp"

#include <atomic>

namespace musco {
namespace {
std::atomic<bool> quiet{false};
}
void setQuiet(bool q) { quiet = q; }
bool isQuiet() { return quiet; }
}  // namespace musco
