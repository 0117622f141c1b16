#include "dtec/util/dir_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "dtec/util/error.hpp"

namespace dtec {
namespace {

/// The pid a holder wrote into the lock file ("" before it has).
std::string holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.find_first_not_of("0123456789") == std::string::npos ? s : std::string();
}

}  // namespace

DirLock::DirLock(const std::filesystem::path& dir, std::string_view what)
    : path_(dir / kFileName) {
  // A holder removes the file as it releases: a lock taken on a file that
  // has just been removed would lock nothing, so retry until the locked
  // file is the one at the path.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw InputError(fmt::format("{}: cannot create the lock file of the {} ({})",
                                   path_.string(), what, std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = holder_pid(fd);
      ::close(fd);
      if (err != EWOULDBLOCK) {
        throw InputError(fmt::format("{}: cannot lock ({})", path_.string(), std::strerror(err)));
      }
      throw InputError(fmt::format(
          "{}: {} is in use by another dtec process{}; wait for it to finish, or choose another "
          "directory",
          dir.string(), what, pid.empty() ? "" : " (pid " + pid + ")"));
    }
    struct stat held {}, now {};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev) {
      fd_ = fd;
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // The pid is only for messages: the lock holds without it.
      }
      return;
    }
    ::close(fd);
  }
  throw InputError(fmt::format("{}: could not take the lock (the file keeps being replaced)",
                               path_.string()));
}

DirLock::~DirLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace dtec
