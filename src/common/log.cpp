#include "common/log.hpp"

#include <atomic>
#include <mutex>
#include <set>

namespace musco {
namespace {
std::atomic<bool> quiet{false};
}
void setQuiet(bool q) { quiet = q; }
bool isQuiet() { return quiet; }

void warningOnce(const std::string& text) {
  static std::mutex mutex;
  static std::set<std::string> warned;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!warned.insert(text).second) return;
  }
  warning("{}", text);
}
}  // namespace musco
