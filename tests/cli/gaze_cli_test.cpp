// `dtec gaze synth` and `dtec gaze build`: the happy path end to end, and
// exit code 2 with file:line and no output left behind on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/run_command.hpp"
#include "dtec/gaze/gaze.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;

class GazeCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtec-gaze-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Short videos keep the test fast; everything else is the paper's.
    std::ofstream(dir_ / "short.toml") << "[gaze]\nsynthetic_video_duration_s = [2.0, 3.0]\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  test::CommandResult gaze(const std::string& args) {
    return test::run_command(test::dtec_binary() + " gaze " + args);
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(GazeCli, SynthThenBuildThenLoad) {
  const auto s = gaze("synth --out " + path("data") + " --viewers 2 --videos 3 --seed 5 --config " +
                      path("short.toml"));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_TRUE(fs::exists(dir_ / "data/Gaze_txt_files/p002/v003.txt"));

  const auto b = gaze("build --dataset " + path("data") +
                      " --users 3 --frames 8 --slots 50 --seed 1 --out " + path("trace.bin"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("3 users x 50 slots"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("mean N_1"), std::string::npos) << b.output;
  const gaze::AttentionTrace t = gaze::load_trace(dir_ / "trace.bin");
  EXPECT_EQ(t.users, 3);
  EXPECT_EQ(t.slots, 50);
  EXPECT_EQ(t.tiling.frames_per_gop, 8);
  for (const auto& c : t.counts) EXPECT_EQ(c[0] + c[1] + c[2], 16);

  // The cache equals the in-memory build of the same data set.
  Config c = load_config(path("short.toml"));
  c.gaze.synthetic_viewers = 2;
  c.gaze.synthetic_videos = 3;
  c.system.frames_per_gop = 8;
  EXPECT_EQ(gaze::build_synthetic_trace(c, 3, 50, 5, 1).counts, t.counts);
}

TEST_F(GazeCli, MalformedFileExitsTwoNamingFileAndLine) {
  fs::create_directories(dir_ / "bad/p001");
  std::ofstream(dir_ / "bad/p001/v001.txt")
      << "0,0,0,0.5,0.5,0,0.5,0.5\n0,1,0,0.5,0.5,0,0.5,0.5\n0,2,0,0.5,0.5,0,nan,0.5\n";
  const auto r = gaze("build --dataset " + path("bad") +
                      " --users 1 --frames 16 --slots 4 --seed 1 "
                      "--out " +
                      path("bad.bin"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "bad/p001/v001.txt").string() + ":3:"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad.bin"));
  // No temporary file either.
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find(".bad.bin"), std::string::npos) << e.path();
  }
}

TEST_F(GazeCli, BadArgumentsExitTwo) {
  struct Case {
    std::string args, says;
  };
  std::ofstream(dir_ / "plain") << "x";
  const std::string ok_data = " --dataset " + path("plain");
  const std::vector<Case> cases = {
      {"synth --viewers 2 --videos 2", "--out"},
      {"synth --out " + path("d") + " --viewers 0", "--viewers"},
      {"synth --out " + path("d") + " --videos -3", "--videos"},
      {"synth --out " + path("d") + " --seed -1", "--seed"},
      {"synth --out " + path("d") + " --config " + path("absent.toml"), "absent.toml"},
      {"build --out " + path("o.bin") + " --seed 1", "--dataset"},
      {"build --dataset " + path("nowhere") + " --seed 1 --out " + path("o.bin"), "nowhere"},
      {"build" + ok_data + " --seed 1 --out " + path("o.bin"), "not a directory"},
      {"build --dataset " + path(".") + " --users 0 --seed 1 --out " + path("o.bin"), "--users"},
      {"build --dataset " + path(".") + " --frames 0 --seed 1 --out " + path("o.bin"), "--frames"},
      {"build --dataset " + path(".") + " --slots 0 --seed 1 --out " + path("o.bin"), "--slots"},
      {"build --dataset " + path(".") + " --slots abc --seed 1 --out " + path("o.bin"), "--slots"},
      {"build --dataset " + path(".") + " --out " + path("o.bin"), "--seed"},
  };
  for (const auto& c : cases) {
    const auto r = gaze(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o.bin"));
  EXPECT_FALSE(fs::exists(dir_ / "d"));
}

}  // namespace
}  // namespace dtec
