#include "batch/job_hash.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace musco::batch {
namespace {

namespace fs = std::filesystem;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The data files an ExternalLoads XML names (<datafile>…</datafile>), relative to its folder.
std::vector<std::string> dataFilesOf(const std::string& xmlPath, const std::string& text) {
  std::vector<std::string> files;
  const std::string open = "<datafile>", close = "</datafile>";
  for (size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const size_t end = text.find(close, at);
    if (end == std::string::npos) break;
    std::string name = text.substr(at + open.size(), end - at - open.size());
    name.erase(0, name.find_first_not_of(" \t\r\n"));
    name.erase(name.find_last_not_of(" \t\r\n") + 1);
    if (name.empty()) continue;
    files.push_back(fs::path(name).is_absolute()
                        ? name
                        : (fs::path(xmlPath).parent_path() / name).lexically_normal().string());
  }
  return files;
}

uint64_t hashText(const std::string& text, uint64_t hash) {
  // A length prefix keeps ("ab","c") and ("a","bc") apart.
  return fnv1a(text, fnv1a(std::to_string(text.size()) + ":", hash));
}

}  // namespace

uint64_t fnv1a(const std::string& bytes, uint64_t hash) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

uint64_t hashFileContent(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    const std::string bytes = readBytes(path);
    uint64_t hash = hashText(bytes, fnv1a("file"));
    if (fs::path(path).extension() == ".xml")
      for (const std::string& data : dataFilesOf(path, bytes))
        hash = hashText(fmt::format("{:016x}", hashFileContent(data)), hashText(data, hash));
    return hash;
  }
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path, ec))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    uint64_t hash = fnv1a("folder");
    for (const std::string& n : names)
      hash = hashText(fmt::format("{:016x}", hashFileContent((fs::path(path) / n).string())),
                      hashText(n, hash));
    return hash;
  }
  return fnv1a("missing");
}

std::string hashJob(const Job& job, const std::string& version) {
  uint64_t hash = hashText(version, fnv1a("musco"));
  hash = hashText(job.command, hash);
  for (const std::string& input : job.inputs)
    hash = hashText(fmt::format("{:016x}", hashFileContent(input)), hashText(input, hash));
  for (const JobArgument& a : job.arguments) {
    hash = hashText(std::to_string(static_cast<int>(a.kind)) + a.key + "=" + a.value, hash);
    if (a.kind == ArgumentKind::InputPath)
      for (size_t start = 0; start <= a.value.size();) {  // a list of paths: each one
        const size_t end = std::min(a.value.find(',', start), a.value.size());
        const std::string path = a.value.substr(start, end - start);
        if (!path.empty()) hash = hashText(fmt::format("{:016x}", hashFileContent(path)), hash);
        start = end + 1;
      }
  }
  return fmt::format("{:016x}", hash);
}

}  // namespace musco::batch
