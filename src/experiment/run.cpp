#include "dtec/experiment/run.hpp"

#include <fmt/format.h>

#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/experiment/episode.hpp"
#include "dtec/experiment/output_dir.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/policy_file.hpp"
#include "dtec/experiment/summary.hpp"
#include "dtec/nn/kernels.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/build_info.hpp"
#include "dtec/util/dir_lock.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/memory.hpp"
#include "dtec/util/sections.hpp"
#include "dtec/util/strict_json.hpp"
#include "dtec/util/version.hpp"

namespace dtec::experiment {
namespace fs = std::filesystem;
namespace {

constexpr const char* kCheckpointFile = "checkpoint.bin";
constexpr const char* kRunFile = "run.json";
constexpr int kMaxRounds = 100000000;  // as --rounds and --checkpoint-every accept

void write_run_spec(const fs::path& dir, const RunSpec& spec) {
  const nlohmann::json j = {{"algorithm", spec.algorithm},   {"profile", spec.profile},
                            {"rounds", spec.rounds},         {"seed", spec.seed},
                            {"checkpoint_every", spec.checkpoint_every},
                            {"dtec_version", kDtecVersion},
                            {"provenance", provenance_json(nn::product_kernels())}};
  write_file_atomic(dir / kRunFile, j.dump(2) + "\n");
}

/// The memory pre-flight: refuses (InputError, before any allocation) a
/// run whose estimated memory exceeds what the machine or its cgroup has
/// available, naming the keys that drive it. Without the check such a run
/// dies of std::bad_alloc, or is killed by the kernel mid-run.
void check_memory(const registry::Registry& table, const Config& config, const RunSpec& spec,
                  long long slots, const PolicyOptions& po, const ArgumentNames& names) {
  const auto available = available_memory();
  if (!available) return;  // no figure to check against (not Linux)
  const double trace = static_cast<double>(slots) * config.system.users * sizeof(gaze::TileCounts);
  const double policy = static_cast<double>(policy_bytes(table, spec.algorithm, config, po));
  // Per round: its metrics row, and twice its metrics.csv line as text;
  // per (round, user): its users.csv row, and twice its line as text.
  const double metrics =
      static_cast<double>(spec.rounds) *
      (sizeof(RoundMetrics) + 2 * 240 +
       static_cast<double>(config.system.users) * (sizeof(UserRoundMetrics) + 2 * 48));
  const double fixed = 64e6;  // program, libraries, per-user scratch
  const double total = trace + policy + metrics + fixed;
  if (total <= static_cast<double>(available->bytes)) return;
  std::string parts;
  auto part = [&](double bytes, const std::string& what) {
    if (bytes < 0.1 * total) return;
    parts += fmt::format("{}{} for {}", parts.empty() ? "" : "; ", bytes_text(bytes), what);
  };
  if (policy > 0) {
    const AgentConfig& a = config.agent.profile(spec.profile);
    part(policy, fmt::format("the replay and networks (agent.{}.buffer_size = {} rows; the run "
                             "stores {} transitions; system.users = {})",
                             spec.profile, a.replay.capacity, po.max_transitions,
                             config.system.users));
  }
  const std::string rounds = names.given(names.rounds, std::to_string(spec.rounds));
  part(trace, fmt::format("the attention data (system.users = {} x {} slots: {} x "
                          "system.slots_per_round = {})",
                          config.system.users, slots, rounds, config.system.slots_per_round));
  part(metrics, fmt::format("the per-round metrics and per-user rows ({} x system.users = {})",
                            rounds, config.system.users));
  throw InputError(fmt::format("{}: the run needs about {} of memory but {} are available ({}): "
                               "{}; lower these",
                               spec.algorithm, bytes_text(total),
                               bytes_text(static_cast<double>(available->bytes)),
                               available->source, parts));
}

/// Everything a run needs in memory, built before anything is written so
/// that a bad input (a gaze file, a cache) leaves no output behind.
struct Prepared {
  RunOptions options;
  std::shared_ptr<const gaze::AttentionTrace> trace;
  std::unique_ptr<env::DtecEnv> env;
  std::unique_ptr<policy::Policy> policy;
};

/// The run's episode (experiment/episode.hpp).
EpisodeSpec episode_of(const RunSpec& spec) {
  return {spec.algorithm, spec.profile, spec.rounds, spec.seed};
}

/// The run's episode, with the memory pre-flight between the builder's
/// checks and its allocations.
Prepared prepare(const registry::Registry& table, const Config& config, const RunSpec& spec,
                 const fs::path& dir, bool progress, const ArgumentNames& names) {
  Prepared p;
  p.options.algorithm = spec.algorithm;
  p.options.profile = spec.profile;
  p.options.rounds = spec.rounds;
  p.options.seed = spec.seed;
  p.options.out_dir = dir;
  p.options.progress = progress;
  const EpisodeSpec episode = episode_of(spec);
  const long long slots = check_episode(table, config, episode, names);
  check_memory(table, config, spec, slots, episode_policy_options(table, config, episode), names);
  Episode e = build_episode(table, config, episode, names);
  p.trace = std::move(e.trace);
  p.env = std::move(e.env);
  p.policy = std::move(e.policy);
  return p;
}

/// Removes temporary files that a killed atomic write left behind.
void sweep_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && name.find(".tmp.") != std::string::npos) fs::remove(entry, ec);
  }
}

/// Positions the environment at slot 0 and prepares the policy (offline
/// DDPG trains here, before any checkpoint can exist).
void start_from_scratch(const Config& config, const RunSpec& spec, const fs::path& dir,
                        Prepared& p) {
  p.env->reset(spec.seed);
  try {
    p.policy->prepare(config, p.trace, spec.seed);
  } catch (const RunFailure& e) {
    throw RunFailure(dir.string() + ": " + e.what());
  }
}

/// metrics.csv and users.csv of the rounds so far.
void write_tables(const Config& config, const fs::path& dir, const RunResult& result) {
  write_file_atomic(dir / "metrics.csv", metrics_csv(result.rounds));
  write_file_atomic(dir / "users.csv", users_csv(result.users, config.system.users));
}

/// Runs the remaining rounds with checkpoints, then writes the results.
/// `checkpointed` is the round count of the checkpoint restored (0: none).
RunResult execute(const Config& config, const RunSpec& spec, const fs::path& dir, Prepared& p,
                  RunResult result, int checkpointed, const RoundObserver& on_round) {
  const fs::path checkpoint = dir / kCheckpointFile;
  try {
    run_rounds(config, p.options, *p.policy, *p.env, result, [&](int round) {
      const int done = round + 1;
      if (spec.checkpoint_every > 0 && done % spec.checkpoint_every == 0 && done < spec.rounds) {
        // The tables first: a kill between them and the checkpoint leaves
        // rows the checkpoint does not know yet, which a resume rewrites.
        write_tables(config, dir, result);
        write_checkpoint(checkpoint, checkpoint_payload(spec, result, *p.env, *p.policy));
        checkpointed = done;
      }
      if (on_round) on_round(round);
    });
  } catch (const RunFailure& e) {
    throw RunFailure(fmt::format(
        "{}: {}; {}", dir.string(), e.what(),
        checkpointed > 0
            ? fmt::format("the last good checkpoint, {} (after round {}), is kept",
                          checkpoint.string(), checkpointed)
            : std::string("no checkpoint was written before it (see --checkpoint-every)")));
  }
  write_tables(config, dir, result);
  write_file_atomic(dir / "summary.json", summary_json(config, p.options, result).dump(2) + "\n");
  return result;
}

/// A run.json field, with the file and key in every complaint.
class SpecReader {
public:
  SpecReader(const nlohmann::json& j, std::string file) : j_(j), file_(std::move(file)) {}

  const nlohmann::json& field(const char* key, const std::string& expected) const {
    if (!j_.contains(key)) fail(key, "missing (expected " + expected + ")");
    return j_.at(key);
  }
  std::string text(const char* key, const std::set<std::string>& allowed,
                   const std::string& expected) const {
    const nlohmann::json& v = field(key, expected);
    if (!v.is_string() || (!allowed.empty() && !allowed.contains(v.get<std::string>()))) {
      fail(key, "expected " + expected + ", got " + v.dump());
    }
    return v.get<std::string>();
  }
  std::uint64_t integer(const char* key, std::uint64_t lo, std::uint64_t hi) const {
    const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
    const nlohmann::json& v = field(key, expected);
    // nlohmann reads every integer >= 0 as unsigned: negatives and
    // decimals ("5.0") fail is_number_unsigned.
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() < lo || v.get<std::uint64_t>() > hi) {
      fail(key, "expected " + expected + ", got " + v.dump());
    }
    return v.get<std::uint64_t>();
  }
  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    throw InputError(fmt::format("{}: /{}: {}", file_, key, what));
  }

private:
  const nlohmann::json& j_;
  std::string file_;
};

/// The policy section's identity in a run's checkpoint: the run's profile
/// and its environment's shape.
PolicyIdentity run_policy_identity(const RunSpec& spec, const env::DtecEnv& env,
                                   const policy::Policy& policy) {
  return {std::string(policy.name()), spec.profile, env.params().users(), env.state_dim(),
          env.action_dim()};
}

}  // namespace

// The rows are stored as their memory image: a changed RoundMetrics is
// another metrics section, which this size makes hard to forget.
static_assert(sizeof(RoundMetrics) == 208,
              "RoundMetrics changed: raise kMetricsSectionVersion, then this size");
static_assert(sizeof(UserRoundMetrics) == 24,
              "UserRoundMetrics changed: raise kMetricsSectionVersion, then this size");

std::string checkpoint_payload(const RunSpec& spec, const RunResult& result,
                               const env::DtecEnv& env, const policy::Policy& policy) {
  bin::SectionWriter out;
  out.add(kRunSection, kRunSectionVersion, [&](bin::ArchiveWriter& a) {
    a.field("algorithm", spec.algorithm);
    a.field("profile", spec.profile);
    a.field("seed", spec.seed);
    a.field("rounds", static_cast<std::int32_t>(spec.rounds));
  });
  out.add(kMetricsSection, kMetricsSectionVersion,
          [&](bin::ArchiveWriter& a) {
            a.field("metrics", result.rounds);
            a.field("users", result.users);
          });
  env.save(out);
  write_policy_section(out, run_policy_identity(spec, env, policy), policy);
  return out.payload();
}

void restore_checkpoint(std::string_view payload, std::string_view name, const RunSpec& spec,
                        const Config& config, RunResult& result, env::DtecEnv& env,
                        policy::Policy& policy) {
  try {
    bin::SectionReader in(payload);
    // The run's identity first: another run's checkpoint is refused as such,
    // whatever else differs.
    in.read(kRunSection, kRunSectionVersion, [&](bin::ArchiveReader& a) {
      std::string algorithm, profile;
      std::uint64_t seed = 0;
      std::int32_t rounds = 0;
      a.field("algorithm", algorithm);
      a.field("profile", profile);
      a.field("seed", seed);
      a.field("rounds", rounds);
      if (algorithm != spec.algorithm || profile != spec.profile || seed != spec.seed ||
          rounds != spec.rounds) {
        a.fail(fmt::format(
            "written by another run ({} / {} / seed {} / {} rounds; run.json says {} / {} / seed "
            "{} / {} rounds)",
            algorithm, profile, seed, rounds, spec.algorithm, spec.profile, spec.seed,
            spec.rounds));
      }
    });
    in.read(kMetricsSection, kMetricsSectionVersion, [&](bin::ArchiveReader& a) {
      a.field("metrics", result.rounds, bin::at_most(static_cast<std::uint64_t>(spec.rounds)));
      for (std::size_t i = 0; i < result.rounds.size(); ++i) {
        if (result.rounds[i].round != static_cast<int>(i)) {
          a.fail(fmt::format("metrics row {} is labelled round {}", i, result.rounds[i].round));
        }
      }
      const auto users = static_cast<std::uint64_t>(config.system.users);
      a.field("users", result.users,
              bin::at_most(static_cast<std::uint64_t>(spec.rounds) * users));
      if (result.users.size() != result.rounds.size() * users) {
        a.fail(fmt::format("{} users' rows for {} rounds of {} users", result.users.size(),
                           result.rounds.size(), users));
      }
    });
    env.load(in);
    // Checkpoints are written at the end of a round, so the environment
    // stands at the first slot of the next one.
    const long long next =
        static_cast<long long>(result.rounds.size()) * config.system.slots_per_round;
    if (static_cast<long long>(env.slot()) != next) {
      in.fail(env::DtecEnv::kSection,
              fmt::format("at slot {}, but the metrics hold {} rounds (the next is slot {})",
                          env.slot(), result.rounds.size(), next));
    }
    read_policy_section(in, run_policy_identity(spec, env, policy), policy);
    in.expect_all_read("a run's checkpoint");
  } catch (const std::runtime_error& e) {
    throw InputError(std::string(name) + ": " + e.what());
  }
}

RunSpec read_run_spec(const registry::Registry& table, const fs::path& dir) {
  const fs::path file = dir / kRunFile;
  const nlohmann::json j = parse_json_strict(read_file(file), file.string());
  SpecReader in(j, file.string());
  if (!j.is_object()) in.fail("", "expected a JSON object, as `dtec run` writes");
  const std::set<std::string> known{"algorithm",        "profile",      "rounds",    "seed",
                                    "checkpoint_every", "dtec_version", "provenance"};
  for (const auto& [key, value] : j.items()) {
    if (!known.contains(key)) in.fail(key, "unknown key");
  }
  RunSpec spec;
  spec.algorithm = in.text("algorithm", {}, "an algorithm name");
  if (table.find(spec.algorithm) == nullptr) {
    in.fail("algorithm", table.unknown(spec.algorithm));
  }
  spec.profile = in.text("profile", {kAgentProfileNames.begin(), kAgentProfileNames.end()},
                         agent_profile_names_text());
  spec.rounds = static_cast<int>(in.integer("rounds", 1, kMaxRounds));
  spec.seed = in.integer("seed", 0, std::numeric_limits<std::uint64_t>::max());
  spec.checkpoint_every = static_cast<int>(in.integer("checkpoint_every", 0, kMaxRounds));
  // Another version may simulate differently: resuming with it would splice
  // two programs' results into one run.
  // Provenance is a record, not an input: only its shape is checked.
  if (j.contains("provenance") && !j["provenance"].is_object()) {
    in.fail("provenance", "expected a JSON object, got " + j["provenance"].dump());
  }
  in.text("dtec_version", {kDtecVersion},
          fmt::format("\"{}\" (this dtec; resume a run with the version that started it)",
                      kDtecVersion));
  return spec;
}

RunResult start_run(const registry::Registry& table, const Config& config, const RunSpec& spec,
                    const fs::path& dir, bool force, bool progress, const RoundObserver& on_round,
                    const ArgumentNames& names) {
  check_episode(table, config, episode_of(spec), names);
  check_output_dir(dir, force);
  Prepared p = prepare(table, config, spec, dir, progress, names);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory (" + ec.message() + ")");
  const DirLock lock(dir, "output directory");
  check_output_dir(dir, force);  // again, under the lock: another run may have started there
  sweep_temporaries(dir);
  // A forced restart must not resume or report the old run: its run.json
  // goes first, so a kill in between leaves no run.json beside old results.
  for (const char* old :
       {kRunFile, kCheckpointFile, "summary.json", "metrics.csv", "users.csv"}) {
    fs::remove(dir / old, ec);
  }
  write_file_atomic(dir / "config.toml", to_toml(config));
  write_run_spec(dir, spec);
  start_from_scratch(config, spec, dir, p);
  return execute(config, spec, dir, p, RunResult{}, 0, on_round);
}

RunResult resume_run(const registry::Registry& table, const fs::path& dir, bool progress,
                     bool* finished, const RoundObserver& on_round) {
  const RunSpec spec = read_run_spec(table, dir);
  const Config config = load_config((dir / "config.toml").string());
  if (fs::exists(dir / "summary.json")) {
    if (finished) *finished = true;
    return {};
  }
  if (finished) *finished = false;
  require_writable_dir(dir, "run directory");
  const DirLock lock(dir, "run directory");
  if (fs::exists(dir / "summary.json")) {  // finished by another process meanwhile
    if (finished) *finished = true;
    return {};
  }
  Prepared p = prepare(table, config, spec, dir, progress, kCliArguments);
  RunResult result;
  const fs::path checkpoint = dir / kCheckpointFile;
  int checkpointed = 0;
  std::error_code ec;
  if (fs::exists(checkpoint, ec) || fs::is_symlink(checkpoint, ec)) {
    restore_checkpoint(read_checkpoint(checkpoint), checkpoint.string(), spec, config, result,
                       *p.env, *p.policy);
    checkpointed = static_cast<int>(result.rounds.size());
  } else {
    start_from_scratch(config, spec, dir, p);
  }
  sweep_temporaries(dir);
  return execute(config, spec, dir, p, std::move(result), checkpointed, on_round);
}

}  // namespace dtec::experiment
