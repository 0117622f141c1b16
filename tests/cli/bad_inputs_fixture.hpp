#pragma once
// The fixture of the bad-input tables (bad_input_test.cpp and
// bad_resume_input_test.cpp, one test suite in two files): a scratch
// directory an unprivileged run can use, the dtec binary, a resumable run.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/bad_input.hpp"
#include "../support/run_command.hpp"
#include "../support/temp_dir.hpp"

namespace dtec::test {

namespace fs = std::filesystem;

inline void write(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

/// Four bytes little-endian at `at`.
inline void put32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

class BadInputs : public ::testing::Test {
protected:
  /// `dtec -q ARGS`, run unprivileged (on a copy of the binary) when
  /// `prefix` is unprivileged().
  CommandResult dtec(const std::string& prefix, const std::string& args) {
    const std::string binary = prefix.empty() ? dtec_binary() : runnable_copy(dir_.path());
    return run_command(prefix + binary + " -q " + args);
  }
  /// configs/paper.toml, copied where an unprivileged run can read it.
  std::string paper_toml() const { return path("paper.toml"); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// A finished short run of `algorithm` with a checkpoint after every round
  /// but the last, made resumable again by removing its summary.
  fs::path resumable_run(const std::string& name, const std::string& algorithm, int seed) {
    write(dir_ / "small.toml",
          "[system]\nslots_per_round = 10\n"
          "[agent.paper]\nhidden_layers = 1\nhidden_units = 8\nbatch_size = 4\n"
          "buffer_size = 50\nlearning_starts = 8\n");
    const fs::path run = dir_ / name;
    const auto r = dtec("", "run --config " + path("small.toml") + " --algorithm " + algorithm +
                                " --profile paper --rounds 3 --seed " + std::to_string(seed) +
                                " --checkpoint-every 1 --out " + run.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    fs::remove(run / "summary.json");
    world_writable(run);
    return run;
  }

  void SetUp() override {
    world_writable(dir_.path());
    fs::copy_file(source_dir() + "/configs/paper.toml", dir_ / "paper.toml");
  }

  TempDir dir_{"dtec-bad-input"};
};

}  // namespace dtec::test
