#pragma once
// Whether some process holds the flock(2) of a file (a DirLock's).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

namespace dtec::test {

/// True when another open file description holds an exclusive or shared
/// flock on `file`; false when it can be locked (the probe releases it at
/// once) or cannot be opened.
inline bool is_locked(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // closing drops the probe's own lock, if it took one
  return locked;
}

}  // namespace dtec::test
