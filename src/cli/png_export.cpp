#include "cli/png_export.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <set>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

extern char** environ;

namespace musco::cli {
namespace {

namespace fs = std::filesystem;

/// Runs `rsvg-convert -o png svg`; throws Error when it cannot run or fails.
void convert(const std::string& svg, const std::string& png) {
  std::vector<std::string> args = {"rsvg-convert", "-o", png, svg};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv.data(), environ) != 0)
    throw Error("--png: cannot run rsvg-convert (Debian's librsvg2-bin: tools/install-deps.sh)");
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("--png: rsvg-convert failed on " + svg);
}

}  // namespace

std::string pngFileStem(const ReportFigure& figure) {
  if (figure.pairKey.empty()) return figure.section;
  std::string stem = figure.section + "_";
  bool underscore = true;
  for (const char c : figure.figure.title) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-';
    if (ok) {
      stem += c;
      underscore = false;
    } else if (!underscore) {
      stem += '_';
      underscore = true;
    }
  }
  while (!stem.empty() && stem.back() == '_') stem.pop_back();
  return stem;
}

std::vector<std::string> writePngFigures(const std::string& dir,
                                         const std::vector<ReportFigure>& figures) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--png " + dir + ": not a folder (a file of that name exists)");
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError("--png " + dir + ": cannot create the folder: " + ec.message());
  std::vector<std::pair<std::string, std::string>> done;  // temporary → final
  std::set<std::string> names;
  try {
    for (const ReportFigure& f : figures) {
      std::string stem = pngFileStem(f);
      for (int k = 2; names.count(stem); ++k) stem = pngFileStem(f) + "_" + std::to_string(k);
      names.insert(stem);
      const std::string svg = (fs::path(dir) / (".musco-" + stem + ".svg")).string();
      const std::string png = (fs::path(dir) / (".musco-" + stem + ".png")).string();
      writeFileAtomically(svg, renderSvg(f.figure));
      convert(svg, png);
      fs::remove(svg, ec);
      done.emplace_back(png, (fs::path(dir) / (stem + ".png")).string());
    }
  } catch (...) {
    for (const auto& [temporary, final] : done) fs::remove(temporary, ec);
    for (const std::string& n : names) fs::remove(fs::path(dir) / (".musco-" + n + ".svg"), ec);
    throw;
  }
  std::vector<std::string> written;
  for (const auto& [temporary, final] : done) {
    fs::rename(temporary, final);
    written.push_back(final);
  }
  return written;
}

}  // namespace musco::cli
