// The checkpoint loader, as `dtec run --resume` uses it: decode_checkpoint
// on the file's bytes, then restore_checkpoint into an environment and
// policy built for the run, then the rest of the run from there.
//
// The first byte picks the mode. Even: the rest is a checkpoint file. Odd:
// the rest is a payload (its sections), sealed by encode_checkpoint first,
// because a mutated file almost never keeps a valid checksum and the fuzzer
// would never get past it to the state behind. The run is
// fuzz/checkpoint.toml, profile paper, seed 1, 3 rounds; its algorithm is
// the one the payload's run section names (if it names one), so that every
// policy's state is reached.
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/sections.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace dtec;

const Config& fuzz_config() {
  static const Config c = load_config(DTEC_SOURCE_DIR "/fuzz/checkpoint.toml");
  return c;
}

/// The algorithm a payload's run section names, or fper-cddpg.
std::string algorithm_of(const std::string& payload) {
  try {
    for (const bin::Section& s : bin::list_sections(payload)) {
      if (s.tag != experiment::kRunSection) continue;
      std::istringstream in(payload.substr(s.offset, s.size));
      const std::string name = bin::read_string(in, "algorithm");
      (void)registry::builtin().at(name);
      return name;
    }
  } catch (const std::exception&) {
  }
  return "fper-cddpg";
}

/// The attention data of a run, built once per algorithm (as a resume does).
std::shared_ptr<const gaze::AttentionTrace> trace_for(const experiment::RunSpec& spec) {
  static std::map<std::string, std::shared_ptr<const gaze::AttentionTrace>> traces;
  auto& t = traces[spec.algorithm];
  if (!t) {
    const Config& c = fuzz_config();
    const int rounds = experiment::rounds_of_data(registry::builtin(), spec.algorithm, c,
                                                  spec.profile, spec.rounds);
    t = experiment::make_attention_trace(c, rounds * c.system.slots_per_round, spec.seed);
  }
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(fuzz::as_text(data + 1, size - 1));
  const std::string file = (data[0] & 1) != 0 ? experiment::encode_checkpoint(rest) : rest;
  fuzz::expect_only_input_errors<RunFailure>([&] {
    const std::string payload = experiment::decode_checkpoint(file, "fuzz/checkpoint.bin");
    const Config& config = fuzz_config();
    experiment::RunSpec spec;
    spec.algorithm = algorithm_of(payload);
    spec.profile = "paper";
    spec.rounds = 3;
    spec.seed = 1;
    spec.checkpoint_every = 1;
    env::DtecEnv env(config, trace_for(spec));
    auto policy = experiment::make_policy(
        registry::builtin(), spec.algorithm, config,
        {spec.profile, spec.seed, env.state_dim(), env.action_dim()}, env);
    experiment::RunResult result;
    experiment::restore_checkpoint(payload, "fuzz/checkpoint.bin", spec, config, result, env,
                                   *policy);
    // A restored state must carry the run on; training that diverges from
    // it stops with RunFailure (exit code 3), also an outcome, not a crash.
    experiment::RunOptions options;
    options.algorithm = spec.algorithm;
    options.profile = spec.profile;
    options.rounds = spec.rounds;
    options.seed = spec.seed;
    experiment::run_rounds(config, options, *policy, env, result);
    fuzz::require(static_cast<int>(result.rounds.size()) == spec.rounds, "the resumed run is short");
  });
  return 0;
}
