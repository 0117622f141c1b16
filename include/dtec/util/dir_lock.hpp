#pragma once
/// One writer per output directory: an exclusive flock(2) on DIR/.dtec.lock,
/// held while a run or reproduction writes there. The kernel drops the lock
/// with its process, so a SIGKILLed run leaves no stale lock and can be
/// resumed at once; the holder's pid is written into the file for the
/// message of the one refused.
#include <filesystem>
#include <string_view>

namespace dtec {

class DirLock {
public:
  /// Takes the lock of `dir` (which must exist), without waiting. Throws
  /// InputError naming `dir` (as `what`, e.g. "output directory") and the
  /// holder's pid if another process holds it.
  DirLock(const std::filesystem::path& dir, std::string_view what);
  /// Releases it and removes the lock file.
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

  /// The lock file's name inside the directory.
  static constexpr const char* kFileName = ".dtec.lock";

private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace dtec
