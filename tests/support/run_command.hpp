#pragma once
// Runs a shell command and captures its exit code and output (stdout and
// stderr together), for tests of the dtec binary.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dtec::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// A whole file's bytes ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `s` as one word for /bin/sh, whatever it holds (spaces, quotes, `$`):
/// the clone, and so the binary and the configs, may live at any path.
inline std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The dtec binary under test, quoted as one shell word (for commands).
inline std::string dtec_binary() { return quoted(DTEC_BINARY); }
/// Its path, unquoted (for file operations).
inline std::string dtec_binary_path() { return DTEC_BINARY; }
/// The source tree, unquoted (for file operations; quote it in commands).
inline std::string source_dir() { return DTEC_SOURCE_DIR; }
/// A file of the source tree, quoted as one shell word.
inline std::string source_file(const std::string& relative) {
  return quoted(source_dir() + "/" + relative);
}

}  // namespace dtec::test
