// Every reader of the dtec binary against a table of bad inputs: each ends
// with exit code 2 and one message naming the file, the line or key, and
// what was expected (tests/support/bad_input.hpp has the contract and the
// pattern for a new reader). The readers' unit tests (tests/config,
// tests/gaze, ...) cover finer cases; these check the program end to end.
// What --resume reads (checkpoint.bin, run.json): bad_resume_input_test.cpp.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bad_inputs_fixture.hpp"
#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze.hpp"
#include "dtec/world/channel_trace.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;
using test::BadCommand;
using test::BadInput;
using test::BadInputs;
using test::Place;
using test::put32;
using test::write;

/// Table III's first slot (tests/cli/eval_cli_test.cpp has its outputs).
std::string good_slot() {
  const double r = 4.0 / 9.0;
  return nlohmann::json{{"tiles", {{0, 13, 3}, {4, 11, 1}, {7, 8, 1}, {11, 4, 1}}},
                        {"resolution", {{r, r, r}, {r, r, r}, {r, r, r}, {r, r, r}}},
                        {"bandwidth_hz", {2.5e6, 2.5e6, 2.5e6, 2.5e6}},
                        {"cpu_hz", {3.75e9, 3.75e9, 3.75e9, 3.75e9}},
                        {"channel_gain", {1, 1, 1, 1}},
                        {"rate_bias_bps", {0, 0, 0, 0}},
                        {"cpu_bias_hz", {0, 0, 0, 0}}}
      .dump();
}

TEST_F(BadInputs, ConfigFile) {
  write(dir_ / "slot.json", good_slot());
  const fs::path file = dir_ / "c.toml";
  const std::string f = file.string();
  const std::vector<BadInput> cases = {
      {"missing", "", {f + ": no such file"}, Place::kMissing},
      {"a directory", "", {f + ": is a directory"}, Place::kDirectory},
      {"unreadable", "[system]\nusers = 4\n", {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ": empty configuration"}},
      {"truncated inside a key", "[system]\nusers = 4\ndeadline_", {f + ":3: invalid TOML"}},
      {"truncated inside a value", "[system]\ndeadline_s = ", {f + ":2: invalid TOML"}},
      {"truncated table header", "[syst", {f + ":1: invalid TOML"}},
      {"binary garbage", std::string("\x7f\x45\x4c\x46\x02\x00\xff\xfe", 8), {f + ":1: invalid TOML"}},
      {"wrong type", "[system]\nusers = \"four\"\n",
       {f + ":2: system.users: expected an integer in [1, 1024], got \"four\""}},
      {"integer out of range", "[system]\nusers = 0\n", {f + ":2: system.users", "[1, 1024]"}},
      {"number out of range", "[system]\ndeadline_s = -0.1\n",
       {f + ":2: system.deadline_s: expected a number in (0, inf]"}},
      {"NaN", "[system]\ndeadline_s = nan\n", {f + ":2: system.deadline_s", "nan"}},
      {"Inf", "[system]\nbandwidth_max_hz = inf\n", {f + ":2: system.bandwidth_max_hz", "inf"}},
      {"wrong length", "[system]\ncycles_per_bit = [800, 900]\n",
       {f + ":2: system.cycles_per_bit: expected an array of 3 numbers"}},
      {"unknown key", "[system]\nuserz = 4\n", {f + ":2: unknown key 'system.userz'"}},
      {"unknown section", "[sytem]\nusers = 4\n", {f + ":1: unknown section or key 'sytem'"}},
      {"key given twice", "[system]\nusers = 4\nusers = 3\n", {f + ":3: invalid TOML"}},
      {"resource scaling that is not one", "[system]\nresource_scaling = \"x\"\n",
       {f + ":2: system.resource_scaling: expected one of \"fixed\", \"per_user\", got \"x\""}},
      {"no reference users", "[system]\nresource_reference_users = 0\n",
       {f + ":2: system.resource_reference_users", "[1, 1024]"}},
      {"too few user positions", "[system]\nusers = 5\n",
       {f + ": system.user_positions_m has 4 entries but system.users = 5"}},
      {"nested too deep", "a = " + std::string(300, '[') + std::string(300, ']') + "\n",
       {f + ":1: invalid TOML", "nested"}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "eval --config " + f + " --slot " + path("slot.json"));
  });
}

TEST_F(BadInputs, SlotJsonOfEval) {
  const fs::path file = dir_ / "slot.json";
  const std::string f = file.string();
  auto edited = [](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json s = nlohmann::json::parse(good_slot());
    edit(s);
    return s.dump();
  };
  const std::string good = good_slot();
  const std::vector<BadInput> cases = {
      {"missing", "", {f + ": no such file"}, Place::kMissing},
      {"a directory", "", {f + ": is a directory"}, Place::kDirectory},
      {"unreadable", good, {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ":1: invalid JSON"}},
      {"truncated", good.substr(0, good.size() / 2), {f + ":1: invalid JSON"}},
      {"truncated on line 3", "{\"tiles\": [\n[1, 2,\n", {f + ":3: invalid JSON"}},
      {"not an object", "[1, 2]", {f + ": /: expected a JSON object"}},
      {"missing key", edited([](auto& s) { s.erase("cpu_hz"); }), {f + ": /cpu_hz: missing"}},
      {"unknown key", edited([](auto& s) { s["power_w"] = 1; }), {f + ": /power_w: unknown key"}},
      {"key given twice", "{\"tiles\": 1, \"tiles\": 2}", {f + ": /tiles: duplicate key"}},
      {"wrong length", edited([](auto& s) { s["bandwidth_hz"].erase(3); }),
       {f + ": /bandwidth_hz: expected an array of 4 entries (system.users), got 3 entries"}},
      {"wrong type", edited([](auto& s) { s["resolution"][0][0] = "high"; }),
       {f + ": /resolution/0/0: expected a finite number > 0, got \"high\""}},
      {"out of range", edited([](auto& s) { s["channel_gain"][2] = 0; }),
       {f + ": /channel_gain/2: expected a finite number > 0, got 0"}},
      {"tiles do not sum to N", edited([](auto& s) { s["tiles"][1] = {4, 11, 2}; }),
       {f + ": /tiles/1: expected 3 non-negative integers", "got sum 17"}},
      {"fractional tile count", edited([](auto& s) { s["tiles"][3][1] = 4.5; }),
       {f + ": /tiles/3/1"}},
      {"over the bandwidth budget", edited([](auto& s) { s["bandwidth_hz"][0] = 3e6; }),
       {f + ": /bandwidth_hz: sum", "B_max"}},
      {"NaN (null in JSON)", edited([](auto& s) { s["cpu_bias_hz"][1] = nullptr; }),
       {f + ": /cpu_bias_hz/1: expected a finite number (Hz), got null"}},
      {"Inf (overflowing literal)", [&] {
         std::string s = good;
         s.replace(s.find("3750000000.0"), 12, "1e999");
         return s;
       }(),
       {f + ": invalid JSON: number overflow parsing '1e999'"}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "eval --config " + paper_toml() + " --slot " + f);
  });
}

TEST_F(BadInputs, GazeTextFile) {
  const fs::path data = dir_ / "data";
  const fs::path file = data / "p001" / "v001.txt";
  const std::string f = file.string();
  const std::string line = "0,0,0,0.5,0.5,0,0.5,0.5\n";
  const std::vector<BadInput> cases = {
      {"missing (no gaze file left)", "", {data.string() + ": no gaze files"}, Place::kMissing},
      {"a directory (not a gaze file)", "", {data.string() + ": no gaze files"}, Place::kDirectory},
      {"unreadable", line, {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ": no gaze samples"}},
      {"truncated line", line + "0,1,0,0.5", {f + ":2: expected at least 8 comma-separated columns, got 4"}},
      {"ragged rows", line + "0,1,0,0.5,0.5,0,0.5,0.5,7\n",
       {f + ":2: expected 8 comma-separated columns as on line 1, got 9 (ragged rows)"}},
      {"non-numeric column", line + "0,1,0,left,0.5,0,0.5,0.5\n",
       {f + ":2: column 3 (head x): expected a number in [0, 1], got \"left\""}},
      {"NaN", "0,0,0,0.5,0.5,0,nan,0.5\n", {f + ":1: column 6 (gaze x)", "\"nan\""}},
      {"Inf", "0,0,0,0.5,inf,0,0.5,0.5\n", {f + ":1: column 4 (head y)", "\"inf\""}},
      {"out of range", "0,0,0,0.5,0.5,0,0.5,1.5\n", {f + ":1: column 7 (gaze y): expected a number in [0, 1]"}},
      {"fractional frame", "0,2.5,0,0.5,0.5,0,0.5,0.5\n", {f + ":1: column 1 (frame)"}},
      {"negative frame", "0,-1,0,0.5,0.5,0,0.5,0.5\n", {f + ":1: column 1 (frame)"}},
      {"empty line between samples", line + "\n" + line, {f + ":2:", "empty line"}},
      {"binary garbage", std::string("\x89PNG\r\n\x1a\n\0\0", 10), {f + ":1: expected at least 8"}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "gaze build --dataset " + data.string() +
                            " --users 1 --frames 2 --slots 2 --seed 1 --out " + path("o.bin"));
  });
  EXPECT_FALSE(fs::exists(dir_ / "o.bin"));
}

TEST_F(BadInputs, GazeTraceCache) {
  // A good cache for the paper's tiling: 4 users x 100 slots (one round).
  Config c = default_config();
  const gaze::AttentionTrace trace = gaze::build_synthetic_trace(c, 4, 100, 1, 1);
  gaze::save_trace(dir_ / "good.bin", trace);
  const std::string good = test::slurp(dir_ / "good.bin");
  auto saved = [&](const std::function<void(gaze::AttentionTrace&)>& edit) {
    gaze::AttentionTrace t = trace;
    edit(t);
    gaze::save_trace(dir_ / "edited.bin", t);
    return test::slurp(dir_ / "edited.bin");
  };
  const fs::path file = dir_ / "cache.bin";
  const std::string f = file.string();
  write(dir_ / "cache.toml", "[gaze]\nsource = \"cache\"\ncache_file = \"" + f + "\"\n");
  std::string flipped = good, version = good;
  flipped[100] ^= 0x20;
  put32(version, 8, 7);
  const std::vector<BadInput> cases = {
      {"missing", "", {f + ": no such file"}, Place::kMissing},
      {"a directory", "", {f + ": is a directory"}, Place::kDirectory},
      {"unreadable", good, {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ": truncated gaze cache (0 bytes"}},
      {"truncated by one byte", good.substr(0, good.size() - 1), {f + ": truncated gaze cache"}},
      {"truncated to its header", good.substr(0, 64), {f + ": truncated gaze cache"}},
      {"padded", good + "x", {f + ": oversized gaze cache"}},
      {"not a cache", "hello, this is not a gaze cache at all, but long enough to hold a header..",
       {f + ": not a dtec gaze cache (bad magic bytes"}},
      {"another version", version, {f + ": gaze cache format version 7, this build reads version 1"}},
      {"bad checksum", flipped, {f + ": gaze cache checksum mismatch"}},
      {"tiled otherwise", saved([](auto& t) { t.tiling.frames_per_gop = 8; }),
       {f + ": the cache was tiled with other parameters"}},
      {"too few slots", saved([](auto& t) {
         t.slots = 50;
         t.counts.resize(50 * 4);
       }),
       {f + ": holds 50 slots, the run needs 100"}},
      {"too few users", saved([](auto& t) {
         t.users = 2;
         t.counts.resize(100 * 2);
       }),
       {f + ": holds 2 users, the configuration needs 4"}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "run --config " + path("cache.toml") +
                            " --algorithm avg --rounds 1 --out " + path("run"));
  });
  // The cache is read before the output directory is created.
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

TEST_F(BadInputs, ChannelTraceOfTheTraceWorld) {
  // A good trace for the paper's system: 4 users x 100 slots (one round).
  const SystemConfig sys = default_config().system;
  world::ChannelTrace trace;
  trace.scenario = "InH-OfficeOpen";
  trace.carrier_frequency_hz = 3.5e9;
  trace.bandwidth_hz = 10e6;
  trace.users = 4;
  trace.slots = 100;
  trace.slot_s = sys.slot_duration_s();
  trace.window_s = sys.deadline_s;
  trace.ns3_version = "3.37";
  trace.sub_slots = 2;
  trace.sub_bands = 2;
  trace.mean_large_scale_db.assign(4, -70.0);
  trace.mean_small_scale.assign(4, 1.0);
  trace.values.assign(100 * 4 * 5, 1.0f);
  auto saved = [&](const std::function<void(world::ChannelTrace&)>& edit) {
    world::ChannelTrace t = trace;
    edit(t);
    return world::serialize_channel_trace(t);
  };
  const std::string good = saved([](auto&) {});
  const fs::path file = dir_ / "trace-seed1.dtct";
  const std::string f = file.string();
  write(dir_ / "trace.toml", "[world]\nchannel = \"trace\"\nchannel_trace = \"" +
                                 path("trace-seed{seed}.dtct") + "\"\n");
  std::string version = good;
  put32(version, 8, 7);
  const std::vector<BadInput> cases = {
      {"missing", "", {f + ": no such file"}, Place::kMissing},
      {"a directory", "", {f + ": is a directory"}, Place::kDirectory},
      {"unreadable", good, {f + ": cannot open for reading"}, Place::kUnreadable},
      {"empty", "", {f + ": truncated channel trace (0 bytes"}},
      {"truncated by one byte", good.substr(0, good.size() - 1), {f + ": truncated channel trace"}},
      {"padded", good + "x", {f + ": oversized channel trace"}},
      {"not a trace", "hello, this is not a channel trace at all, but long enough for a header",
       {f + ": not a dtec channel trace (bad magic bytes"}},
      {"another version", version,
       {f + ": channel trace format version 7, this build reads version 1"}},
      {"wrong K", saved([](auto& t) {
         t.users = 3;
         t.values.resize(100 * 3 * 5);
         t.mean_large_scale_db.resize(3);
         t.mean_small_scale.resize(3);
       }),
       {f + ": the channel trace is for 3 users, the configuration has 4"}},
      {"NaN gain", saved([](auto& t) { t.values[7] = std::nanf(""); }),
       {f + ": channel trace: slot 0, user 1: gain nan"}},
      {"non-positive gain", saved([](auto& t) { t.values[25] = 0.0f; }),
       {f + ": channel trace: slot 1, user 1: gain 0"}},
      {"too few slots", saved([](auto& t) {
         t.slots = 50;
         t.values.resize(50 * 4 * 5);
       }),
       {f + ": the channel trace holds 50 slots, the run needs 100"}},
      {"other slots", saved([](auto& t) { t.slot_s = 1.0; }),
       {f + ": the channel trace has 1 s slots"}},
  };
  test::expect_all_rejected(cases, file, [&](const std::string& prefix) {
    return dtec(prefix, "run --config " + path("trace.toml") +
                            " --algorithm avg --rounds 1 --seed 1 --out " + path("run"));
  });
  // The trace is read before the output directory is created.
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

TEST_F(BadInputs, CommandLineArguments) {
  fs::create_directories(dir_ / "data");
  const std::string run = "run --config " + paper_toml() + " --algorithm avg --out " + path("x");
  const std::string build = "gaze build --dataset " + path("data") + " --out " + path("o.bin");
  const std::vector<BadCommand> cases = {
      {"unknown command", "frobnicate", {"unknown command 'frobnicate' for 'dtec'", "eval"}},
      {"unknown gaze command", "gaze frob", {"unknown command 'frob' for 'dtec gaze'", "synth"}},
      {"no gaze command", "gaze", {"'dtec gaze' needs a command", "build"}},
      {"unknown option", run + " --rounds 2 --bogus", {"--bogus"}},
      {"rounds zero", run + " --rounds 0", {"--rounds", "not in range 1 to 100000000"}},
      {"rounds overflowing", run + " --rounds 99999999999", {"--rounds", "99999999999"}},
      {"rounds not a number", run + " --rounds ten", {"--rounds", "ten"}},
      {"rounds fractional", run + " --rounds 1.5", {"--rounds", "1.5"}},
      {"rounds missing", run, {"--rounds is required"}},
      {"seed negative", run + " --rounds 1 --seed -1", {"--seed: expected an integer in [0, 18446744073709551615], got \"-1\""}},
      {"seed overflowing", run + " --rounds 1 --seed 18446744073709551616", {"--seed", "18446744073709551616"}},
      {"seed in exponent form", run + " --rounds 1 --seed 1e3", {"--seed", "\"1e3\""}},
      {"seed empty", run + " --rounds 1 --seed ''", {"--seed", "empty"}},
      {"checkpoint-every negative", run + " --rounds 1 --checkpoint-every -1", {"--checkpoint-every"}},
      {"unknown profile", run + " --rounds 1 --profile fast", {"--profile", "fast"}},
      {"unknown algorithm", "run --config " + paper_toml() + " --algorithm fper --rounds 1",
       {"unknown algorithm 'fper'"}},
      {"empty --out", "run --config " + paper_toml() + " --algorithm avg --rounds 1 --out ''",
       {"--out", "empty"}},
      {"empty --config", "run --config '' --algorithm avg --rounds 1", {"--config", "empty"}},
      {"no --config", "run --algorithm avg --rounds 1", {"--config is required"}},
      {"--resume with --rounds", "run --resume " + path("x") + " --rounds 3", {"do not combine"}},
      {"eval without --slot", "eval --config " + paper_toml(), {"--slot"}},
      {"gaze slots zero", build + " --seed 1 --slots 0", {"--slots"}},
      {"gaze seed missing", build, {"--seed"}},
      {"gaze viewers zero", "gaze synth --out " + path("d") + " --viewers 0", {"--viewers"}},
      {"extra argument", "eval --config a --slot b extra", {"extra"}},
  };
  test::expect_commands_rejected(cases, dir_.path());
  EXPECT_FALSE(fs::exists(dir_ / "x"));  // nothing created for rejected arguments
  EXPECT_FALSE(fs::exists(dir_ / "d"));
}

TEST_F(BadInputs, SetOverrides) {
  const std::string run = "run --config " + paper_toml() + " --algorithm avg --rounds 1 --out " +
                          path("x") + " --set ";
  const std::string reproduce = "reproduce --profile smoke --out " + path("r") + " --set ";
  const std::vector<BadCommand> cases = {
      {"unknown key", run + "system.userz=4", {"--set system.userz=4: unknown key 'system.userz'"}},
      {"unknown section", run + "sytem.users=4",
       {"--set sytem.users=4: unknown section or key 'sytem'"}},
      {"bad type", run + "system.users=four",
       {"--set system.users=four: system.users: expected an integer in [1, 1024], got \"four\""}},
      {"out of range", run + "system.deadline_s=-0.1",
       {"--set system.deadline_s=-0.1: system.deadline_s: expected a number in (0, inf]"}},
      {"NaN", run + "system.deadline_s=nan", {"--set system.deadline_s=nan: system.deadline_s", "nan"}},
      {"Inf", run + "system.bandwidth_max_hz=inf", {"system.bandwidth_max_hz", "inf"}},
      {"fractional integer", run + "system.users=4.5", {"system.users: expected an integer"}},
      {"wrong array length", run + "'system.cycles_per_bit=[800, 900]'",
       {"system.cycles_per_bit: expected an array of 3 numbers"}},
      {"a string for a choice", run + "system.hfqoe_horizon=forever",
       {"system.hfqoe_horizon: expected one of \"run\", \"window\", \"round\""}},
      {"no value", run + "system.users=", {"--set system.users=: system.users: expected a value"}},
      {"no '='", run + "system.users", {"--set system.users: expected section.key=value"}},
      {"no section", run + "users=4", {"--set users=4: expected section.key=value"}},
      {"a whole section", run + "'system={}'", {"--set system={}: expected section.key=value"}},
      {"cross-field", run + "system.users=5",
       {"with --set: system.user_positions_m has 4 entries but system.users = 5"}},
      {"a placement that is not one", run + "system.user_placement=sideways",
       {"--set system.user_placement=sideways: system.user_placement: expected one of "
        "\"listed\", \"extend_uniform\""}},
      {"a resource scaling that is not one", run + "system.resource_scaling=x",
       {"--set system.resource_scaling=x: system.resource_scaling: expected one of \"fixed\", "
        "\"per_user\""}},
      {"no reference users", run + "system.resource_reference_users=0",
       {"--set system.resource_reference_users=0: system.resource_reference_users", "[1, 1024]"}},
      {"an agent profile key", run + "agent.tuned.gamma=1.5", {"agent.tuned.gamma", "[0, 1)"}},
      {"a per-user list of the wrong length", run + "'world.rician_k_factor_db=[4.0, 7.0, 10.0]'",
       {"world.rician_k_factor_db has 3 values but system.users = 4"}},
      {"reproduce: unknown key", reproduce + "system.userz=4", {"unknown key 'system.userz'"}},
      {"reproduce: a profile key", reproduce + "reproduce.curves.rounds=5",
       {"unknown section or key 'reproduce'"}},
      {"with --resume", "run --resume " + path("x") + " --set system.users=4", {"do not combine"}},
  };
  test::expect_commands_rejected(cases, dir_.path());
  EXPECT_FALSE(fs::exists(dir_ / "x"));  // nothing created for rejected overrides
  EXPECT_FALSE(fs::exists(dir_ / "r" / "runs" / "fig4-avg-s1"));
}

TEST_F(BadInputs, RunsThatCannotFitInMemory) {
  // 1024 users (the most a config takes) and a replay of 1e8 rows: about 13
  // TB, more than any machine this runs on. Refused before any allocation,
  // naming the keys; nothing is written.
  std::string positions;
  for (int k = 0; k < 1024; ++k) positions += fmt::format("{}[{}.0, 1.0]", k ? ", " : "", 10 + k % 20);
  write(dir_ / "k1024.toml", "[system]\nusers = 1024\nuser_positions_m = [" + positions + "]\n");
  const std::string run = "run --config " + path("k1024.toml") + " --out " + path("x");
  const std::vector<BadCommand> cases = {
      {"replay of 1e8 rows at K = 1024",
       run + " --algorithm fper-cddpg --rounds 1000000 --set agent.tuned.buffer_size=100000000",
       {"fper-cddpg: the run needs about", "TB of memory but", "are available",
        "agent.tuned.buffer_size = 100000000 rows", "system.users = 1024"}},
      {"the same, uniform replay", run + " --algorithm cddpg --rounds 1000000 "
                                         "--set agent.tuned.buffer_size=100000000",
       {"cddpg: the run needs about", "agent.tuned.buffer_size"}},
      {"offline DDPG's training data",
       run + " --algorithm ddpg --rounds 1 --set agent.tuned.buffer_size=100000000 "
             "--set agent.tuned.offline_rounds=1000000",
       {"ddpg: the run needs about", "agent.tuned.buffer_size"}},
      {"attention data of 2e9 slots x 1024 users", run + " --algorithm avg --rounds 20000000",
       {"avg: the run needs about", "the attention data (system.users = 1024 x 2000000000 slots"}},
  };
  for (const BadCommand& c : cases) {
    SCOPED_TRACE(c.name);
    test::expect_bad_input(dtec("", c.args), c.says);
  }
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(BadInputs, OutputDirectories) {
  // Directories that hold (part of) a run; a start must not touch them.
  for (const char* name : {"run.json", "checkpoint.bin", "metrics.csv", "summary.json"}) {
    write(dir_ / (std::string("holds-") + name) / name, "from another run\n");
  }
  write(dir_ / "file", "x");
  fs::create_directories(dir_ / "locked");
  fs::create_directories(dir_ / "locked-parent");
  // A finished run whose directory became read-only: a resume cannot write.
  const fs::path ro_run = resumable_run("ro-run", "avg", 5);
  for (const fs::path& p : {dir_ / "locked", dir_ / "locked-parent", ro_run}) {
    fs::permissions(p, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  const std::string run = "run --config " + paper_toml() + " --algorithm avg --rounds 1 --out ";
  write(dir_ / "ds" / "p001" / "v001.txt", "0,0,0,0.5,0.5,0,0.5,0.5\n");
  const std::string build = "gaze build --dataset " + path("ds") + " --seed 1 --out ";
  std::vector<BadCommand> cases = {
      {"a file", run + path("file"), {path("file") + ": exists and is not a directory"}},
      {"under a file", run + path("file") + "/out",
       {path("file") + ": exists and is not a directory (on the way to output directory"}},
      {"not writable", run + path("locked"),
       {path("locked") + ": output directory is not writable"}, true},
      {"parent not writable", run + path("locked-parent") + "/out",
       {path("locked-parent") + ": parent of output directory " + path("locked-parent") +
        "/out is not writable"},
       true},
      {"a kernel directory", run + "/proc/self/dtec-out", {"/proc/self: parent of output directory"}},
      {"resume not writable", "run --resume " + ro_run.string(),
       {ro_run.string() + ": run directory is not writable"}, true},
      {"gaze cache into a directory", build + path("locked"), {"is a directory, expected the cache file"}},
      {"gaze cache into a missing folder", build + path("nowhere") + "/c.bin",
       {path("nowhere") + ": folder of the cache file (--out) is not writable"}},
      {"gaze synth under a file", "gaze synth --viewers 1 --videos 1 --out " + path("file") + "/d",
       {path("file") + ": exists and is not a directory"}},
  };
  for (const char* name : {"run.json", "checkpoint.bin", "metrics.csv", "summary.json"}) {
    const std::string d = path(std::string("holds-") + name);
    cases.push_back({std::string("holds ") + name, run + d,
                     {d + "/" + name + ": the output directory already holds a run", "--resume",
                      "--force"}});
  }
  test::expect_commands_rejected(cases, dir_.path());
  for (const char* name : {"run.json", "checkpoint.bin", "metrics.csv", "summary.json"}) {
    const fs::path d = dir_ / (std::string("holds-") + name);
    EXPECT_EQ(test::slurp(d / name), "from another run\n") << name;
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1) << name;
  }
  EXPECT_TRUE(fs::is_empty(dir_ / "locked-parent"));
  EXPECT_FALSE(fs::exists(ro_run / "summary.json"));
  // --force and --resume are the two ways into a directory that holds a run.
  EXPECT_EQ(dtec("", run + path("holds-metrics.csv") + " --force").exit_code, 0);
  for (const fs::path& p : {dir_ / "locked", dir_ / "locked-parent", ro_run}) {
    fs::permissions(p, fs::perms::owner_all, fs::perm_options::add);
  }
}

}  // namespace
}  // namespace dtec
