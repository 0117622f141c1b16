#include "dtec/experiment/run.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace fs = std::filesystem;
namespace {

constexpr const char* kCheckpointFile = "checkpoint.bin";

void write_run_spec(const fs::path& dir, const RunSpec& spec) {
  const nlohmann::json j = {{"algorithm", spec.algorithm},   {"profile", spec.profile},
                            {"rounds", spec.rounds},         {"seed", spec.seed},
                            {"checkpoint_every", spec.checkpoint_every},
                            {"dtec_version", "0.1.0"}};
  write_file_atomic(dir / "run.json", j.dump(2) + "\n");
}

std::string checkpoint_payload(const RunSpec& spec, const RunResult& result,
                               const env::DtecEnv& env, const baseline::Policy& policy) {
  std::ostringstream out;
  bin::write_string(out, spec.algorithm);
  bin::write_string(out, spec.profile);
  bin::write(out, spec.seed);
  bin::write<std::int32_t>(out, spec.rounds);
  bin::write_vector(out, result.rounds);
  env.save(out);
  policy.save(out);
  return out.str();
}

/// Restores a checkpoint's rows, environment and policy.
void restore(const fs::path& file, const RunSpec& spec, RunResult& result, env::DtecEnv& env,
             baseline::Policy& policy) {
  std::istringstream in(read_checkpoint(file));
  try {
    const std::string algorithm = bin::read_string(in, "algorithm");
    const std::string profile = bin::read_string(in, "profile");
    const auto seed = bin::read<std::uint64_t>(in, "seed");
    const auto rounds = bin::read<std::int32_t>(in, "rounds");
    if (algorithm != spec.algorithm || profile != spec.profile || seed != spec.seed ||
        rounds != spec.rounds) {
      throw std::runtime_error(fmt::format(
          "written by another run ({} / {} / seed {} / {} rounds; run.json says {} / {} / seed {} "
          "/ {} rounds)",
          algorithm, profile, seed, rounds, spec.algorithm, spec.profile, spec.seed, spec.rounds));
    }
    result.rounds = bin::read_vector<RoundMetrics>(in, "metrics", -1, 100000000);
    if (static_cast<int>(result.rounds.size()) > spec.rounds) {
      throw std::runtime_error("holds more rounds than the run has");
    }
    env.load(in);
    policy.load(in);
    if (in.peek() != std::char_traits<char>::eof()) {
      throw std::runtime_error("has trailing data");
    }
  } catch (const std::runtime_error& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

/// Removes temporary files that a killed atomic write left behind.
void sweep_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && name.find(".tmp.") != std::string::npos) fs::remove(entry, ec);
  }
}

RunResult execute(const Config& config, const RunSpec& spec, const fs::path& dir, bool resume,
                  bool progress, const RoundObserver& on_round) {
  sweep_temporaries(dir);
  RunOptions options;
  options.algorithm = spec.algorithm;
  options.profile = spec.profile;
  options.rounds = spec.rounds;
  options.seed = spec.seed;
  options.out_dir = dir;
  options.progress = progress;
  const long long slots =
      static_cast<long long>(rounds_of_data(spec.algorithm, config, spec.profile, spec.rounds)) *
      config.system.slots_per_round;
  if (slots > 2'000'000'000LL) throw InputError("--rounds: too many slots for one run");
  auto trace = make_attention_trace(config, static_cast<int>(slots), spec.seed);
  env::DtecEnv env(config, trace);
  auto policy = make_policy(spec.algorithm, config,
                            {spec.profile, spec.seed, env.state_dim(), env.action_dim()});
  RunResult result;
  const fs::path checkpoint = dir / kCheckpointFile;
  if (resume && fs::exists(checkpoint)) {
    restore(checkpoint, spec, result, env, *policy);
  } else {
    env.reset(spec.seed);
    policy->prepare(config, trace, spec.seed);
  }
  run_rounds(config, options, *policy, env, result, [&](int round) {
    const int done = round + 1;
    if (spec.checkpoint_every > 0 && done % spec.checkpoint_every == 0 && done < spec.rounds) {
      write_file_atomic(dir / "metrics.csv", metrics_csv(result.rounds));
      write_checkpoint(checkpoint, checkpoint_payload(spec, result, env, *policy));
    }
    if (on_round) on_round(round);
  });
  write_file_atomic(dir / "metrics.csv", metrics_csv(result.rounds));
  write_file_atomic(dir / "summary.json", summary_json(config, options, result).dump(2) + "\n");
  return result;
}

}  // namespace

RunSpec read_run_spec(const fs::path& dir) {
  const fs::path file = dir / "run.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": invalid JSON: " + e.what());
  }
  RunSpec spec;
  try {
    spec.algorithm = j.at("algorithm").get<std::string>();
    spec.profile = j.at("profile").get<std::string>();
    spec.rounds = j.at("rounds").get<int>();
    spec.seed = j.at("seed").get<std::uint64_t>();
    spec.checkpoint_every = j.at("checkpoint_every").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  if (spec.rounds < 1 || spec.checkpoint_every < 0) {
    throw InputError(file.string() + ": rounds must be >= 1 and checkpoint_every >= 0");
  }
  check_policy_name(spec.algorithm);
  return spec;
}

RunResult start_run(const Config& config, const RunSpec& spec, const fs::path& dir, bool force,
                    bool progress, const RoundObserver& on_round) {
  check_policy_name(spec.algorithm);
  config.agent.profile(spec.profile);
  prepare_output_dir(dir, force);
  std::error_code ec;
  fs::remove(dir / kCheckpointFile, ec);  // a forced restart must not resume an old run
  write_file_atomic(dir / "config.toml", to_toml(config));
  write_run_spec(dir, spec);
  return execute(config, spec, dir, false, progress, on_round);
}

RunResult resume_run(const fs::path& dir, bool progress, bool* finished,
                     const RoundObserver& on_round) {
  const RunSpec spec = read_run_spec(dir);
  const Config config = load_config((dir / "config.toml").string());
  if (fs::exists(dir / "summary.json")) {
    if (finished) *finished = true;
    return {};
  }
  if (finished) *finished = false;
  return execute(config, spec, dir, true, progress, on_round);
}

}  // namespace dtec::experiment
