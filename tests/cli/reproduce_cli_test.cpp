// `dtec reproduce` and `dtec merge` end to end on a tiny profile: results do
// not depend on --jobs, two shards merged equal one unsharded run, a killed
// reproduction resumes to the same results, and bad inputs exit 2 naming
// what is wrong.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <regex>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../support/run_command.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;


const std::string kTinyPath = test::source_dir() + "/tests/data/reproduce/tiny.toml";
const std::string kTiny = test::quoted(kTinyPath);  // as a shell word

/// Every aggregated and raw CSV of a reproduction, by path relative to it.
std::map<std::string, std::string> figure_csvs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.starts_with("runs") || e.path().extension() != ".csv") continue;
    if (rel == "table4/table4.csv") continue;  // timings differ between measurements
    out[rel] = test::slurp(e.path());
  }
  return out;
}

class Reproduce : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtec-reproduce-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static test::CommandResult reproduce(const std::string& args) {
    return test::run_command(test::dtec_binary() + " -q reproduce --profile " + kTiny + " " + args);
  }

  /// The unsharded reference, made once per test that needs it.
  std::map<std::string, std::string> reference() {
    const auto r = reproduce("--jobs 1 --out " + (dir_ / "ref").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return figure_csvs(dir_ / "ref");
  }

  fs::path dir_;
};

TEST_F(Reproduce, WritesEveryFigureAndTheReport) {
  const auto ref = reference();
  for (const char* f : {"fig4/aggregate.csv", "fig4/raw.csv", "fig5/aggregate.csv", "gap/aggregate.csv",
                        "fig6/aggregate-mu.csv", "fig7/aggregate.csv", "fig8/aggregate.csv",
                        "fig10/aggregate.csv"}) {
    EXPECT_TRUE(ref.contains(f)) << f;
  }
  EXPECT_FALSE(ref.contains("fig9/aggregate.csv"));  // tiny.toml has no f_max sweep
  // Fig. 8's fairness panels: one row per (K, algorithm), Jain's index in [1/K, 1].
  const std::string fairness = test::slurp(dir_ / "ref" / "fig8" / "fairness.csv");
  EXPECT_TRUE(fairness.starts_with("parameter,value,algorithm,n,jain_delivered_mean,"
                                   "jain_delivered_ci95,starved_users_mean,starved_users_ci95,"
                                   "longest_starvation_slots_mean,"
                                   "longest_starvation_slots_ci95\n"))
      << fairness;
  EXPECT_EQ(std::count(fairness.begin(), fairness.end(), '\n'),
            std::count(ref.at("fig8/aggregate.csv").begin(), ref.at("fig8/aggregate.csv").end(),
                       '\n'));
  for (const char* png : {"fig4/fig4.png", "fig5/fig5.png", "fig6/fig6.png", "fig7/fig7.png",
                          "fig8/fig8.png", "fig10/fig10.png", "fig4/fig4.svg"}) {
    EXPECT_GT(fs::file_size(dir_ / "ref" / png), 1000u) << png;
  }
  const std::string report = test::slurp(dir_ / "ref" / "REPORT.md");
  for (const char* s : {"![Fig. 4](fig4/fig4.png)", "## Gap to the oracle", "## Table IV",
                        "Fig. 9: CPU capacity f_max\n\nNot in this profile", "**agrees**",
                        "Jain's index of the users' delivered fractions, per round",
                        "starved users per round"}) {
    EXPECT_NE(report.find(s), std::string::npos) << s;
  }
  // The aggregate is the mean of the raw runs: check one cell by hand.
  const std::string agg = ref.at("fig5/aggregate.csv");
  EXPECT_NE(agg.find("\navg2k,2,"), std::string::npos) << agg;
  // With the causal bound in the run list, the gap table also shows each
  // algorithm's gap to it and which algorithms are deployable.
  EXPECT_NE(report.find("| gap to causal |"), std::string::npos) << report;
  const std::string gap = ref.at("gap/aggregate.csv");
  EXPECT_NE(gap.find("\ndt-opt,1,2,"), std::string::npos) << gap;
  EXPECT_NE(gap.find("\ncausal,0,2,"), std::string::npos) << gap;
  const std::size_t causal_row = gap.find("\ncausal,");
  ASSERT_NE(causal_row, std::string::npos) << gap;
  const std::string row = gap.substr(causal_row + 1, gap.find('\n', causal_row + 1) - causal_row - 1);
  EXPECT_TRUE(row.ends_with(",0,0")) << row;  // causal's gap to itself
}

TEST_F(Reproduce, ARerunReportsTheTimeOfTheRunsNotOfItself) {
  (void)reference();
  const std::string first = test::slurp(dir_ / "ref" / "REPORT.md");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(first, m, std::regex(R"(wall time of the runs (\d+) s\.)")))
      << first;
  const int seconds = std::stoi(m[1]);
  // Everything is finished: the second call runs nothing, and its report
  // says so instead of "0 s".
  const auto r = reproduce("--jobs 1 --out " + (dir_ / "ref").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string again = test::slurp(dir_ / "ref" / "REPORT.md");
  ASSERT_TRUE(std::regex_search(
      again, m,
      std::regex(R"(wall time of the runs (\d+) s over 2 invocations \(the last resumed the )"
                 R"(reproduction: 26 of 26 runs were already finished, 0 continued from a )"
                 R"(checkpoint\))")))
      << again;
  // The first call's time plus the second's few milliseconds: the same
  // whole seconds, or one more where the sum crosses a rounding boundary.
  EXPECT_GE(std::stoi(m[1]), seconds);
  EXPECT_LE(std::stoi(m[1]), seconds + 1);
  // Provenance of the runs, from their run.json.
  EXPECT_NE(again.find("Provenance of the runs"), std::string::npos) << again;
  EXPECT_NE(again.find("| all | `"), std::string::npos) << again;
}

TEST_F(Reproduce, SetOverridesAreRecordedAndMustMatchToResume) {
  const fs::path out = dir_ / "set";
  const auto r = reproduce("--jobs 2 --out " + test::quoted(out.string()) +
                           " --set system.deadline_s=0.16");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto manifest = nlohmann::json::parse(test::slurp(out / "shard.json"));
  EXPECT_EQ(manifest["overrides"], nlohmann::json::array({"system.deadline_s=0.16"}));
  // Every run has it, but the T_th sweep's, which sets its own value.
  int runs = 0;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    if (e.path().filename().string().find("deadline") != std::string::npos) continue;
    ++runs;
    EXPECT_NE(test::slurp(e.path() / "config.toml").find("deadline_s = 0.16  #"), std::string::npos)
        << e.path();
  }
  EXPECT_GT(runs, 10);
  EXPECT_NE(test::slurp(out / "REPORT.md").find("`--set system.deadline_s=0.16`"),
            std::string::npos);
  // Without the same --set it is another reproduction: refused.
  const auto other = reproduce("--jobs 2 --out " + test::quoted(out.string()));
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("holds a reproduction of another profile or configuration"),
            std::string::npos)
      << other.output;
}

TEST_F(Reproduce, ResultsDoNotDependOnJobs) {
  const auto ref = reference();
  const auto r = reproduce("--jobs 3 --out " + (dir_ / "j3").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(figure_csvs(dir_ / "j3"), ref);
}

TEST_F(Reproduce, TwoShardsMergedEqualOneUnshardedRun) {
  const auto ref = reference();
  for (int i : {1, 2}) {
    const auto r = reproduce("--jobs 2 --shard " + std::to_string(i) + "/2 --out " +
                             (dir_ / ("shard" + std::to_string(i))).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("dtec merge"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / ("shard" + std::to_string(i)) / "REPORT.md"));
  }
  const auto m = test::run_command(test::dtec_binary() + " -q merge --out " +
                                   (dir_ / "merged").string() + " " + (dir_ / "shard2").string() +
                                   " " + (dir_ / "shard1").string());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(figure_csvs(dir_ / "merged"), ref);
  EXPECT_TRUE(fs::exists(dir_ / "merged" / "REPORT.md"));
  EXPECT_TRUE(fs::exists(dir_ / "merged" / "fig4" / "fig4.png"));
}

TEST_F(Reproduce, AKilledReproductionResumesToTheSameResults) {
  const auto ref = reference();
  const fs::path out = dir_ / "killed";
  const std::string cmd = test::dtec_binary() + " -q reproduce --profile " + kTiny +
                          " --jobs 2 --out " + out.string();
  int kills = 0;
  for (int attempt = 0; attempt < 40 && kills < 3; ++attempt) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >/dev/null 2>&1").c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Kill once some run has written a checkpoint or finished.
    for (int i = 0; i < 400; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) goto finished;
      bool progress = false;
      if (fs::exists(out / "runs")) {
        for (const auto& e : fs::directory_iterator(out / "runs")) {
          progress = progress || fs::exists(e.path() / "checkpoint.bin") ||
                     fs::exists(e.path() / "summary.json");
        }
      }
      if (progress && i % 7 == static_cast<int>(attempt % 7)) break;
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ++kills;
    continue;
  finished:
    break;
  }
  EXPECT_GE(kills, 1);
  const auto r = test::run_command(test::dtec_binary() + " reproduce --profile " + kTiny +
                                   " --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(figure_csvs(out), ref);
  // A second call finds everything done and runs nothing again.
  const auto again = test::run_command(test::dtec_binary() + " reproduce --profile " + kTiny +
                                       " --jobs 2 --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 runs started, 0 resumed, 26 already finished"), std::string::npos)
      << again.output;
}

/// `file` with each line replaced by what `edit` maps it to (nullopt
/// drops it).
void edit_lines(const fs::path& file,
                const std::function<std::optional<std::string>(const std::string&)>& edit) {
  std::istringstream in(test::slurp(file));
  std::string out, line;
  while (std::getline(in, line)) {
    if (const std::optional<std::string> e = edit(line)) out += *e + "\n";
  }
  std::ofstream(file, std::ios::trunc) << out;
}

/// The first run directory whose name starts with `prefix`.
fs::path run_named(const fs::path& runs, const std::string& prefix) {
  std::vector<fs::path> all;
  for (const auto& e : fs::directory_iterator(runs)) {
    if (e.path().filename().string().starts_with(prefix)) all.push_back(e.path());
  }
  std::sort(all.begin(), all.end());
  if (all.empty()) throw std::runtime_error("no run named " + prefix + "*");
  return all.front();
}

// A stored run of a controller that does not learn is reused whatever its
// agent sections hold (none reaches it); a learner's run whose agent
// sections differ, by a value or by a key its file lacks, is another run.
TEST_F(Reproduce, AStoredRunIsReusedWhereOnlyWhatCannotReachItDiffers) {
  (void)reference();
  const fs::path runs = dir_ / "ref" / "runs";
  const fs::path dt_opt = run_named(runs, "dt-opt_"), learner = run_named(runs, "fper-cddpg_");
  int dropped = 0;
  edit_lines(dt_opt / "config.toml", [&](const std::string& l) -> std::optional<std::string> {
    if (l.starts_with("hidden_units = ")) return "hidden_units = 8";
    if (!l.starts_with("channel_belief = ")) return l;
    ++dropped;
    return std::nullopt;
  });
  ASSERT_GT(dropped, 0);
  const auto same = test::run_command(test::dtec_binary() + " reproduce --profile " + kTiny +
                                      " --jobs 1 --out " + (dir_ / "ref").string());
  ASSERT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("0 runs started, 0 resumed, 26 already finished"), std::string::npos)
      << same.output;
  // A learner's file without a key: the key's value today need not be the
  // one the run used, so it is not the run the plan asks for.
  const std::string kept = test::slurp(learner / "config.toml");
  edit_lines(learner / "config.toml", [](const std::string& l) -> std::optional<std::string> {
    if (l.starts_with("channel_belief = ")) return std::nullopt;
    return l;
  });
  const auto lacking = reproduce("--jobs 1 --out " + (dir_ / "ref").string());
  EXPECT_EQ(lacking.exit_code, 2) << lacking.output;
  EXPECT_NE(lacking.output.find(learner.string() + ": holds a different run"), std::string::npos)
      << lacking.output;
  // Its own profile's value changed: likewise.
  std::ofstream(learner / "config.toml", std::ios::trunc) << kept;
  edit_lines(learner / "config.toml", [](const std::string& l) -> std::optional<std::string> {
    return l.starts_with("hidden_units = 16") ? std::string("hidden_units = 8") : l;
  });
  const auto other = reproduce("--jobs 1 --out " + (dir_ / "ref").string());
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find(learner.string() + ": holds a different run"), std::string::npos)
      << other.output;
}

TEST_F(Reproduce, BadInputsExitTwoNamingTheProblem) {
  const auto ref = reference();  // a complete output to damage copies of
  const fs::path shard1 = dir_ / "s1";
  ASSERT_EQ(reproduce("--jobs 2 --shard 1/2 --out " + shard1.string()).exit_code, 0);
  std::ofstream(dir_ / "afile") << "x";
  auto copy = [&](const std::string& name) {
    fs::copy(dir_ / "ref", dir_ / name, fs::copy_options::recursive);
    return (dir_ / name).string();
  };
  const std::string bad_json = copy("badjson");
  std::ofstream(fs::path(bad_json) / "shard.json") << "{\"format\": ";
  const std::string wrong_format = copy("wrongformat");
  std::ofstream(fs::path(wrong_format) / "shard.json") << "{\"format\": \"other\", \"version\": 1}";
  const std::string missing_key = copy("missingkey");
  {
    std::string j = test::slurp(fs::path(missing_key) / "shard.json");
    j.replace(j.find("\"complete\""), 10, "\"finished\"");
    std::ofstream(fs::path(missing_key) / "shard.json") << j;
  }
  const std::string damaged = copy("damaged");
  {
    const fs::path runs = fs::path(damaged) / "runs";
    const fs::path one = fs::directory_iterator(runs)->path() / "metrics.csv";
    std::string m = test::slurp(one);
    std::ofstream(one) << m.substr(0, m.size() / 2);
  }
  const std::string unfinished = copy("unfinished");
  {
    std::string j = test::slurp(fs::path(unfinished) / "shard.json");
    j.replace(j.find("\"complete\": true"), 16, "\"complete\": false");
    std::ofstream(fs::path(unfinished) / "shard.json") << j;
  }
  const std::string other_profile = dir_ / "other.toml";
  {
    std::string p = test::slurp(kTinyPath);
    p.replace(p.find("rounds = 6"), 10, "rounds = 5");
    p.replace(p.find("../../../configs/paper.toml"), 27, test::source_dir() + "/configs/paper.toml");
    std::ofstream(other_profile) << p;
  }
  // A scenarios profile naming a world file that is not there.
  const std::string missing_world = dir_ / "missing-world.toml";
  std::ofstream(missing_world)
      << "[reproduce]\nbase_config = \"" << test::source_dir() << "/configs/paper.toml\"\n"
      << "description = \"d\"\nagent_profile = \"tuned\"\nseeds = [1]\ncheckpoint_every = 0\n"
      << "timing_repetitions = 0\n[reproduce.scenarios]\nconfigs = [\"no-such-world.toml\"]\n"
      << "algorithms = [\"avg2k\"]\nrounds = 2\ntail_rounds = 1\n";
  const std::string bin = test::dtec_binary() + " ";
  struct Case {
    const char* name;
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"no_profile", "reproduce --out " + (dir_ / "x").string(), "--profile is required"},
      {"unknown_profile", "reproduce --profile huge --out " + (dir_ / "x").string(), "huge: no such profile"},
      // Every profile of configs/reproduce/, read from the folder.
      {"unknown_profile_lists_all", "reproduce --profile huge --out " + (dir_ / "x").string(),
       "give one of full, long, paper-length, quick, realistic-sweeps, scenarios, scenarios-long, smoke, "
       "users or the "
       "path"},
      {"scenario_world_missing", "reproduce --profile " + missing_world + " --out " + (dir_ / "x").string(),
       "reproduce.scenarios.configs: expected scenario configuration files (relative to the profile); "
       "there is no " + dir_.string() + "/no-such-world.toml"},
      {"profile_is_dir", "reproduce --profile " + dir_.string() + "/ --out " + (dir_ / "x").string(), dir_.string() + "/: is a directory"},
      {"bad_shard", "reproduce --profile " + kTiny + " --shard 3/2 --out " + (dir_ / "x").string(), "--shard 3/2: expected I/N"},
      {"bad_jobs", "reproduce --profile " + kTiny + " --jobs 0 --out " + (dir_ / "x").string(), "--jobs"},
      {"out_is_file", "reproduce --profile " + kTiny + " --out " + (dir_ / "afile").string(), "exists and is not a directory"},
      {"out_holds_other", "reproduce --profile " + other_profile + " --out " + (dir_ / "ref").string(), "holds a reproduction of another profile"},
      {"merge_nothing", "merge --out " + (dir_ / "m").string(), "shards is required"},
      {"merge_missing_shard", "merge --out " + (dir_ / "m").string() + " " + shard1.string(), "no shard holds run"},
      {"merge_not_a_dir", "merge --out " + (dir_ / "m").string() + " " + (dir_ / "afile").string(), "not a directory"},
      {"merge_no_manifest", "merge --out " + (dir_ / "m").string() + " " + dir_.string(), "shard.json"},
      {"merge_bad_json", "merge --out " + (dir_ / "m").string() + " " + bad_json, "shard.json: invalid JSON"},
      {"merge_wrong_format", "merge --out " + (dir_ / "m").string() + " " + wrong_format, "not a dtec reproduce shard manifest"},
      {"merge_missing_key", "merge --out " + (dir_ / "m").string() + " " + missing_key, "key 'complete'"},
      {"merge_unfinished", "merge --out " + (dir_ / "m").string() + " " + unfinished, "did not finish"},
      {"merge_damaged_run", "merge --out " + (dir_ / "m2").string() + " " + damaged, "metrics.csv"},
      {"merge_mixed_profiles", "merge --out " + (dir_ / "m").string() + " " + (dir_ / "ref").string() + " " + shard1.string() + " " + bad_json, "shard.json"},
  };
  for (const Case& c : cases) {
    const auto r = test::run_command(bin + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
    EXPECT_EQ(r.output.find("terminate"), std::string::npos) << c.name;
  }
}

}  // namespace
}  // namespace dtec
