#include "io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/error.hpp"

namespace musco {

namespace fs = std::filesystem;

void checkOutputPath(const std::string& path) {
  const fs::path target(path);
  fs::path folder = target.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(path, 0, "cannot write: the folder '" + folder.string() + "' does not exist");
  if (fs::is_directory(target, ec))
    throw InputError(path, 0, "cannot write: expected a file name, found a folder");
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  checkOutputPath(path);
  const fs::path target(path);
  fs::path folder = target.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;

  std::string temp = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0)
    throw Error("cannot create a temporary file in '" + folder.string() +
                "': " + std::strerror(errno));
  FILE* file = fdopen(fd, "wb");
  bool ok = file != nullptr;
  if (ok) ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  if (ok) ok = std::fflush(file) == 0;
  const int savedErrno = errno;
  if (file != nullptr) {
    if (std::fclose(file) != 0) ok = false;
  } else {
    ::close(fd);
  }
  if (ok) {
    // mkstemp creates 0600; give the output the permissions an ordinary file would get.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    fs::permissions(temp, static_cast<fs::perms>(0666 & ~mask), ec);
    fs::rename(temp, target, ec);
    if (!ec) return;
  }
  const std::string reason = ec ? ec.message() : std::strerror(savedErrno);
  std::remove(temp.c_str());
  throw Error("cannot write '" + path + "': " + reason);
}

}  // namespace musco
