#pragma once
// A scratch directory for one test: fresh on construction, removed with its
// contents on destruction.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dtec::test {

class TempDir {
public:
  explicit TempDir(const std::string& prefix = "dtec-test") {
    static int counter = 0;
    // pid and a counter: ctest runs test binaries in parallel, and one test
    // may hold several directories.
    path_ = std::filesystem::temp_directory_path() /
            (prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

}  // namespace dtec::test
