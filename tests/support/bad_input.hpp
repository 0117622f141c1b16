#pragma once
// Table-driven bad-input tests of the dtec binary (docs/reliability.md).
//
// The contract every reader keeps: a bad input ends the command with exit
// code 2 and exactly one line of output, "dtec: ...", naming the file, the
// line or key, and what was expected; never a crash, a trace or a default.
//
// A reader's test is a table. Each BadInput case says what to put where the
// command reads its input (bytes, nothing, a directory, an unreadable
// file) and which parts the message must hold; expect_all_rejected places
// each case in turn, runs the command and checks the contract. To cover a
// new reader (say `dtec merge`'s shard outputs): prepare a good input in a
// fixture, list at least 10 bad cases, and pass a function that runs the
// command with the placed file. Bad command lines use BadCommand and
// expect_commands_rejected the same way.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace dtec::test {

/// What a case puts at the input's path.
enum class Place {
  kContents,    ///< a regular file holding `contents`
  kMissing,     ///< nothing
  kDirectory,   ///< an empty directory
  kUnreadable,  ///< a file holding `contents`, mode 000, read by an unprivileged user
};

struct BadInput {
  std::string name;               ///< what is wrong (shown when the case fails)
  std::string contents;           ///< the file's bytes (kContents, kUnreadable)
  std::vector<std::string> says;  ///< parts the one message must contain
  Place place = Place::kContents;
};

struct BadCommand {
  std::string name;
  std::string args;               ///< everything after the binary
  std::vector<std::string> says;
  bool unprivileged = false;      ///< run without root's privileges (permission cases)
};

/// A command prefix that drops root's privileges, empty when not root. Root
/// reads and writes whatever the permission bits say, so a permission case
/// run as root would pass without testing anything. setpriv is util-linux
/// (essential in Debian); uid/gid 65534 is nobody/nogroup.
inline std::string unprivileged() {
  return ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
}

/// The dtec binary as the unprivileged user can run it, quoted for the
/// shell: a copy in `dir` (world-readable, see world_writable), made once.
/// The clone itself may sit where only root can enter (a 0700 home
/// directory, a `mktemp -d`), so the binary under test cannot be used.
inline std::string runnable_copy(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path bin = dir / "unprivileged-bin" / "dtec";
  if (!fs::exists(bin)) {
    fs::create_directories(bin.parent_path());
    fs::copy_file(dtec_binary_path(), bin);
    const auto rx = fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                    fs::perms::others_read | fs::perms::others_exec;
    fs::permissions(bin.parent_path(), rx);
    fs::permissions(bin, rx);
  }
  return quoted(bin.string());
}

/// Opens `dir` to every user, for commands run unprivileged().
inline void world_writable(const std::filesystem::path& dir) {
  std::filesystem::permissions(dir, std::filesystem::perms::all, std::filesystem::perm_options::add);
}

/// Puts case `c`'s input at `path`, replacing what a previous case left.
inline void place_input(const std::filesystem::path& path, const BadInput& c) {
  namespace fs = std::filesystem;
  fs::remove_all(path);
  fs::create_directories(path.parent_path());
  switch (c.place) {
    case Place::kMissing:
      return;
    case Place::kDirectory:
      fs::create_directory(path);
      return;
    case Place::kContents:
    case Place::kUnreadable: {
      std::ofstream(path, std::ios::binary) << c.contents;
      if (c.place == Place::kUnreadable) fs::permissions(path, fs::perms::none);
      return;
    }
  }
}

/// The bad-input contract on one command's result (stdout and stderr).
inline void expect_bad_input(const CommandResult& r, const std::vector<std::string>& says) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("dtec: ", 0), 0u) << "expected one message \"dtec: ...\", got:\n"
                                              << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "expected exactly one line, got:\n"
                                                      << r.output;
  for (const std::string& part : says) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "no \"" << part << "\" in: " << r.output;
  }
}

/// Runs every case of a reader's table: places its input at `path`, runs
/// `run(prefix)` (a command starting with `prefix`, which drops privileges
/// for Place::kUnreadable), and checks the contract. What the command writes
/// must be writable by the unprivileged user (world_writable).
inline void expect_all_rejected(const std::vector<BadInput>& cases,
                                const std::filesystem::path& path,
                                const std::function<CommandResult(const std::string& prefix)>& run) {
  EXPECT_GE(cases.size(), 10u) << "a reader's table holds at least 10 bad cases";
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    place_input(path, c);
    expect_bad_input(run(c.place == Place::kUnreadable ? unprivileged() : ""), c.says);
  }
}

/// The same for command lines: `dtec -q ARGS` for each case (-q: progress
/// logs would make the one message several lines). Unprivileged cases run
/// runnable_copy(`scratch`), so whatever they read must be readable there too.
inline void expect_commands_rejected(const std::vector<BadCommand>& cases,
                                     const std::filesystem::path& scratch) {
  EXPECT_GE(cases.size(), 10u) << "a table holds at least 10 bad cases";
  for (const BadCommand& c : cases) {
    SCOPED_TRACE(c.name + ": dtec " + c.args);
    const std::string binary =
        c.unprivileged && !unprivileged().empty() ? runnable_copy(scratch) : dtec_binary();
    expect_bad_input(run_command((c.unprivileged ? unprivileged() : "") + binary + " -q " + c.args),
                     c.says);
  }
}

}  // namespace dtec::test
