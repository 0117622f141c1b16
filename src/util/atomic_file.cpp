#include "dtec/util/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "dtec/util/error.hpp"

namespace dtec {
namespace {

std::string errno_text() { return std::strerror(errno); }

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  // fmt rather than operator+: GCC 12 warns falsely (-Wrestrict) on "." + string.
  std::string tmpl = (dir / fmt::format(".{}.tmp.XXXXXX", path.filename().string())).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    throw InputError(path.string() + ": cannot create a file in " + dir.string() + " (" +
                     errno_text() + ")");
  }
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      ::unlink(tmpl.c_str());
      throw InputError(path.string() + ": write failed (" + why + ")");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw InputError(path.string() + ": fsync failed (" + why + ")");
  }
  ::close(fd);
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(tmpl.c_str());
    throw InputError(path.string() + ": cannot replace file (" + why + ")");
  }
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void require_writable_dir(const std::filesystem::path& dir, std::string_view what) {
  // Named like write_file_atomic's temporaries, so that a run killed
  // between the two calls leaves nothing a resume does not sweep.
  std::string probe = (dir / ".dtec-probe.tmp.XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    throw InputError(fmt::format("{}: {} is not writable ({})", dir.string(), what, errno_text()));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void require_creatable_dir(const std::filesystem::path& dir, std::string_view what) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InputError(fmt::format("the {} is an empty path", what));
  std::error_code ec;
  fs::path existing = dir;
  while (!fs::exists(existing, ec) && existing.has_relative_path()) {
    existing = existing.parent_path();
  }
  if (existing.empty()) existing = ".";
  const bool itself = existing == dir;
  if (!fs::is_directory(existing, ec)) {
    throw InputError(existing.string() + ": exists and is not a directory" +
                     (itself ? "" : fmt::format(" (on the way to {} {})", what, dir.string())));
  }
  require_writable_dir(existing,
                       itself ? std::string(what) : fmt::format("parent of {} {}", what, dir.string()));
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string() + ": is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading (" + errno_text() + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read failed");
  return ss.str();
}

}  // namespace dtec
