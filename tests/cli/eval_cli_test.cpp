// `dtec eval` (docs/eval.md): the documented output, and one clear
// message with exit code 2 for every kind of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/run_command.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The binary and the paper's configuration, quoted for the shell.
std::string dtec_command() { return test::dtec_binary(); }
std::string paper_toml() { return test::source_file("configs/paper.toml"); }

class EvalCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtec-eval-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static json table3_slot() {
    const double r = 4.0 / 9.0;
    return json{{"tiles", {{0, 13, 3}, {4, 11, 1}, {7, 8, 1}, {11, 4, 1}}},
                {"resolution", {{r, r, r}, {r, r, r}, {r, r, r}, {r, r, r}}},
                {"bandwidth_hz", {2.5e6, 2.5e6, 2.5e6, 2.5e6}},
                {"cpu_hz", {3.75e9, 3.75e9, 3.75e9, 3.75e9}},
                {"channel_gain", {1, 1, 1, 1}},
                {"rate_bias_bps", {0, 0, 0, 0}},
                {"cpu_bias_hz", {0, 0, 0, 0}}};
  }
  test::CommandResult eval_text(const std::string& text) {
    const fs::path f = dir_ / "slot.json";
    std::ofstream(f) << text;
    return test::run_command(dtec_command() + " eval --config " + paper_toml() + " --slot " +
                             test::quoted(f.string()));
  }
  fs::path dir_;
};

TEST_F(EvalCli, TableIIIFirstSlot) {
  const auto r = eval_text(table3_slot().dump());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  EXPECT_NEAR(out["qoe_sum"].get<double>(), 52.36, 0.005);
  EXPECT_EQ(out["qoe_penalties"].get<int>(), 0);
  ASSERT_EQ(out["users"].size(), 4u);
  for (const auto& u : out["users"]) {
    EXPECT_TRUE(u["delivered"].get<bool>());
    EXPECT_NEAR(u["psnr_db"].get<double>(), 3.0103, 1e-4);
    EXPECT_NEAR(u["t_total_s"].get<double>(),
                u["t_download_s"].get<double>() + u["t_render_s"].get<double>(), 1e-12);
    for (const char* key : {"rate_bps", "gop_bits", "qoe"}) EXPECT_TRUE(u.contains(key));
  }
}

// The example of docs/eval.md, run as the doc shows it: the committed file
// is Table III's first slot at 2K with uniform shares, and its output is
// the one printed there.
TEST_F(EvalCli, CommittedExampleMatchesTheDocs) {
  const fs::path example = fs::path(test::source_dir()) / "configs/examples/slot-table3.json";
  EXPECT_EQ(json::parse(test::slurp(example)), table3_slot());
  const auto r = test::run_command(dtec_command() + " eval --config " + paper_toml() +
                                   " --slot " + test::quoted(example.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  EXPECT_EQ(out.size(), 3u) << out.dump();
  EXPECT_NEAR(out["qoe_sum"].get<double>(), 52.36, 0.005);
  EXPECT_EQ(out["qoe_penalties"].get<int>(), 0);
  // docs/eval.md: per user T_k (ms) and QoE_k, to the digits it discusses.
  const double t_total_ms[4] = {129.9, 125.5, 121.3, 120.2};
  const double qoe[4] = {16.363, 13.558, 12.156, 10.285};
  ASSERT_EQ(out["users"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const json& u = out["users"][k];
    EXPECT_EQ(u.size(), 8u) << u.dump();
    EXPECT_TRUE(u["delivered"].get<bool>()) << k;
    EXPECT_NEAR(u["gop_bits"].get<double>(), 1415577600.0, 1e-3) << k;
    EXPECT_NEAR(u["t_total_s"].get<double>() * 1e3, t_total_ms[k], 0.05) << k;
    EXPECT_NEAR(u["qoe"].get<double>(), qoe[k], 5e-4) << k;
    EXPECT_NEAR(u["psnr_db"].get<double>(), 3.0103, 1e-4) << k;
  }
  EXPECT_NEAR(out["users"][0]["t_download_s"].get<double>(), 0.0380, 5e-5);
  EXPECT_NEAR(out["users"][0]["t_render_s"].get<double>(), 0.0919, 5e-5);
  EXPECT_NEAR(out["users"][0]["rate_bps"].get<double>(), 1.2417e8, 1e4);
}

TEST_F(EvalCli, RateBelowBiasGivesNullLatencyAndNoDelivery) {
  json s = table3_slot();
  s["rate_bias_bps"][2] = 1e12;
  const auto r = eval_text(s.dump());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  EXPECT_TRUE(out["users"][2]["t_download_s"].is_null());
  EXPECT_TRUE(out["users"][2]["t_total_s"].is_null());
  EXPECT_TRUE(out["users"][2]["t_render_s"].is_number());
  EXPECT_FALSE(out["users"][2]["delivered"].get<bool>());
  EXPECT_EQ(out["users"][2]["qoe"].get<double>(), 0.0);
  EXPECT_EQ(out["qoe_penalties"].get<int>(), 1);
}

TEST_F(EvalCli, ResolutionIsTakenAsGiven) {
  json s = table3_slot();
  s["resolution"][0] = {0.9, 0.9, 0.9};  // outside the ranges: evaluated, not clamped
  const auto r = eval_text(s.dump());
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

struct BadSlot {
  const char* name;
  std::function<void(json&)> edit;
  const char* message;
};

TEST_F(EvalCli, BadInputsExitTwoWithThePath) {
  const std::vector<BadSlot> cases = {
      {"missing key", [](json& s) { s.erase("cpu_hz"); }, "/cpu_hz: missing"},
      {"unknown key", [](json& s) { s["power"] = 1; }, "/power: unknown key"},
      {"short array", [](json& s) { s["bandwidth_hz"].erase(3); }, "/bandwidth_hz: expected an array of 4"},
      {"tiles sum", [](json& s) { s["tiles"][1] = {4, 11, 2}; }, "/tiles/1: expected 3 non-negative"},
      {"tiles negative", [](json& s) { s["tiles"][0][0] = -1; }, "/tiles/0/0"},
      {"tiles fractional", [](json& s) { s["tiles"][3][1] = 4.5; }, "/tiles/3/1"},
      {"tiles not triple", [](json& s) { s["tiles"][2] = {7, 9}; }, "/tiles/2"},
      {"resolution zero", [](json& s) { s["resolution"][1][2] = 0; }, "/resolution/1/2: expected a finite number > 0"},
      {"resolution text", [](json& s) { s["resolution"][0][0] = "high"; }, "/resolution/0/0"},
      {"negative bandwidth", [](json& s) { s["bandwidth_hz"][0] = -1; }, "/bandwidth_hz/0"},
      {"bandwidth over budget", [](json& s) { s["bandwidth_hz"][0] = 3e6; }, "/bandwidth_hz: sum"},
      {"cpu over budget", [](json& s) { s["cpu_hz"][3] = 4e9; }, "/cpu_hz: sum"},
      {"zero gain", [](json& s) { s["channel_gain"][2] = 0; }, "/channel_gain/2: expected a finite number > 0"},
      {"bias null", [](json& s) { s["cpu_bias_hz"][1] = nullptr; }, "/cpu_bias_hz/1"},
      {"not an object", [](json& s) { s = json::array({1, 2}); }, "/: expected a JSON object"},
  };
  for (const auto& c : cases) {
    json s = table3_slot();
    c.edit(s);
    const auto r = eval_text(s.dump());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("slot.json"), std::string::npos) << c.name << ": " << r.output;
    EXPECT_EQ(r.output.find("terminate"), std::string::npos) << c.name;
  }
}

TEST_F(EvalCli, BrokenFilesExitTwo) {
  auto r = eval_text("{\"tiles\": [\n[1, 2,\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("slot.json:3: invalid JSON"), std::string::npos) << r.output;
  r = eval_text("");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_command(dtec_command() + " eval --config " + paper_toml() + " --slot " +
                        test::quoted(dir_.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
  r = test::run_command(dtec_command() + " eval --config /nonexistent.toml --slot x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent.toml: no such file"), std::string::npos) << r.output;
  r = test::run_command(dtec_command() + " eval --slot x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--config"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dtec
