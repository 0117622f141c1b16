#include "dtec/experiment/simulation.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "dtec/experiment/learner.hpp"
#include "dtec/nn/kernels.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/build_info.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/version.hpp"

namespace dtec::experiment {

void RoundAccumulator::add(const env::DtecEnv& env, const env::StepInfo& info) {
  const int users = env.params().users();
  const double th = env.params().config.hfqoe_th;
  ++slots_;
  reward_ += info.physical_reward;
  twin_reward_ += info.twin_reward;
  desync_ += info.desync_s;
  hfqoe_ = info.physical_hfqoe;
  hf_penalties_ += info.physical_hfqoe < th ? 1 : 0;
  infinite_ += info.infinite_latencies;
  for (int k = 0; k < users; ++k) {
    const model::UserOutcome& p = info.physical->users[k];
    const model::UserOutcome& t = info.twin->users[k];
    ++user_slots_;
    if (std::isfinite(p.t_total_s)) {
      latency_ += p.t_total_s;
      ++finite_;
    }
    if (std::isfinite(t.t_total_s)) {
      twin_latency_ += t.t_total_s;
      ++twin_finite_;
    }
    delivered_ += p.delivered ? 1 : 0;
    qoe_ += p.qoe;
    qoe_penalties_ += p.qoe < env.params().config.qoe_th ? 1 : 0;
    // The feedback of the slot just executed is the bias that acted on it.
    rate_true_ += env.world().feedback().rate_bias_fraction[k];
    cpu_true_ += env.world().feedback().cpu_bias_fraction[k];
    rate_est_ += env.twin().rate_bias_estimate(k);
    cpu_est_ += env.twin().cpu_bias_estimate(k);
  }
}

RoundMetrics RoundAccumulator::finish(int round) {
  RoundMetrics m;
  auto mean = [](double sum, int n) { return n > 0 ? sum / n : 0.0; };
  m.round = round;
  m.reward = mean(reward_, slots_);
  m.latency_ms = 1e3 * mean(latency_, finite_);
  m.delivery_rate = mean(delivered_, user_slots_);
  m.qoe = mean(qoe_, user_slots_);
  m.hfqoe = hfqoe_;
  m.twin_reward = mean(twin_reward_, slots_);
  m.desync_ms = 1e3 * mean(desync_, slots_);
  m.twin_latency_ms = 1e3 * mean(twin_latency_, twin_finite_);
  m.qoe_penalty_rate = mean(qoe_penalties_, user_slots_);
  m.hfqoe_penalty_rate = mean(hf_penalties_, slots_);
  m.rate_bias_true = mean(rate_true_, user_slots_);
  m.rate_bias_est = mean(rate_est_, user_slots_);
  m.cpu_bias_true = mean(cpu_true_, user_slots_);
  m.cpu_bias_est = mean(cpu_est_, user_slots_);
  m.infinite_latencies = infinite_;
  *this = RoundAccumulator{};
  return m;
}

std::shared_ptr<const gaze::AttentionTrace> make_attention_trace(const Config& config, int slots,
                                                                 std::uint64_t seed) {
  const int users = config.system.users;
  const std::uint64_t assembly_seed = seed;
  if (config.gaze.source == GazeSource::kSynthetic) {
    return std::make_shared<const gaze::AttentionTrace>(gaze::build_synthetic_trace(
        config, users, slots, config.gaze.synthetic_seed, assembly_seed));
  }
  if (config.gaze.source == GazeSource::kDataset) {
    const auto files = gaze::list_dataset(config.gaze.dataset_dir);
    return std::make_shared<const gaze::AttentionTrace>(
        gaze::build_trace(files, gaze::tiling_params(config), users, slots, assembly_seed));
  }
  auto trace = gaze::load_trace(config.gaze.cache_file);
  const std::string& f = config.gaze.cache_file;
  if (!(trace.tiling == gaze::tiling_params(config))) {
    throw InputError(f + ": the cache was tiled with other parameters than " +
                     config.source_name + " (tile_rows, tile_cols, frames_per_gop, FoV or "
                     "neighbourhood); rebuild it with `dtec gaze build --config`");
  }
  if (trace.users < users) {
    throw InputError(fmt::format("{}: holds {} users, the configuration needs {}", f, trace.users,
                                 users));
  }
  if (trace.slots < slots) {
    throw InputError(fmt::format("{}: holds {} slots, the run needs {} ({} rounds x {} slots)", f,
                                 trace.slots, slots, slots / config.system.slots_per_round,
                                 config.system.slots_per_round));
  }
  if (trace.users > users) {  // keep the first K users
    gaze::AttentionTrace cut;
    cut.users = users;
    cut.slots = trace.slots;
    cut.tiling = trace.tiling;
    cut.counts.reserve(static_cast<std::size_t>(users) * trace.slots);
    for (int t = 0; t < trace.slots; ++t) {
      for (int k = 0; k < users; ++k) cut.counts.push_back(trace.at(t, k));
    }
    trace = std::move(cut);
  }
  return std::make_shared<const gaze::AttentionTrace>(std::move(trace));
}

void run_rounds(const Config& config, const RunOptions& options, baseline::Policy& policy,
                env::DtecEnv& env, RunResult& result,
                const std::function<void(int round)>& after_round) {
  const auto start = std::chrono::steady_clock::now();
  const int first = static_cast<int>(result.rounds.size());
  result.rounds.reserve(static_cast<std::size_t>(options.rounds));
  RoundAccumulator acc;
  const int per_round = config.system.slots_per_round;
  auto* learner = dynamic_cast<LearnerPolicy*>(&policy);
  for (int round = first; round < options.rounds; ++round) {
    try {
      for (int i = 0; i < per_round; ++i) {
        const env::StepResult r = policy.step(env);
        acc.add(env, *r.info);
      }
      // Before the round's row and checkpoint: only finite states are kept.
      if (learner) learner->agent().check_finite();
    } catch (const agent::DivergenceError& e) {
      throw RunFailure(fmt::format("training diverged in round {} of {}: {}", round + 1,
                                   options.rounds, e.what()));
    }
    RoundMetrics m = acc.finish(round);
    if (learner) {
      const LearnerPolicy::Stats st = learner->take_stats();
      m.critic_loss = st.critic_loss;
      m.mean_abs_td = st.mean_abs_td;
      m.updates = st.updates;
    }
    result.rounds.push_back(m);
    if (after_round) after_round(round);
    if (options.progress && ((round + 1) % 10 == 0 || round + 1 == options.rounds)) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = (round + 1 - first) / std::max(s, 1e-9);
      std::fprintf(stderr, "\r%s: round %d/%d, %.1f rounds/s, ETA %.0f s   ",
                   std::string(policy.name()).c_str(), round + 1, options.rounds, rate,
                   (options.rounds - round - 1) / std::max(rate, 1e-9));
      if (round + 1 == options.rounds) std::fprintf(stderr, "\n");
    }
  }
  result.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RunResult simulate(const Config& config, const RunOptions& options, baseline::Policy& policy,
                   env::DtecEnv& env) {
  RunResult result;
  env.reset(options.seed);
  run_rounds(config, options, policy, env, result);
  return result;
}

void check_output_dir(const std::filesystem::path& dir, bool force) {
  require_creatable_dir(dir, "output directory");
  std::error_code ec;
  if (force || !std::filesystem::exists(dir, ec)) return;
  for (const char* name : {"run.json", "checkpoint.bin", "metrics.csv", "summary.json"}) {
    if (std::filesystem::exists(dir / name, ec)) {
      throw InputError((dir / name).string() +
                       ": the output directory already holds a run; choose another --out, "
                       "continue it with `dtec run --resume DIR`, or pass --force to overwrite");
    }
  }
}

void prepare_output_dir(const std::filesystem::path& dir, bool force) {
  check_output_dir(dir, force);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory (" + ec.message() + ")");
}

std::string metrics_csv(const std::vector<RoundMetrics>& rounds) {
  std::string out =
      "round,reward,latency_ms,delivery_rate,qoe,hfqoe,twin_reward,desync_ms,twin_latency_ms,"
      "qoe_penalty_rate,hfqoe_penalty_rate,rate_bias_true,rate_bias_est,cpu_bias_true,"
      "cpu_bias_est,infinite_latencies,critic_loss,mean_abs_td,updates\n";
  for (const RoundMetrics& m : rounds) {
    out += fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
                       "{:.6f},{:.6f},{:.6f},{:.6f},{},{:.6g},{:.6g},{}\n",
                       m.round + 1, m.reward, m.latency_ms, m.delivery_rate, m.qoe, m.hfqoe,
                       m.twin_reward, m.desync_ms, m.twin_latency_ms, m.qoe_penalty_rate,
                       m.hfqoe_penalty_rate, m.rate_bias_true, m.rate_bias_est, m.cpu_bias_true,
                       m.cpu_bias_est, m.infinite_latencies, m.critic_loss, m.mean_abs_td,
                       m.updates);
  }
  return out;
}

namespace {

/// One field of a metrics.csv row; InputError naming the file, line and column.
template <class T>
T parse_field(std::string_view cell, std::string_view name, int line, std::string_view column) {
  T value{};
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  bool ok = ec == std::errc() && ptr == end;
  if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);
  if (!ok) {
    throw InputError(fmt::format("{}:{}: column {}: expected a finite number, got '{}'", name,
                                 line, column, cell));
  }
  return value;
}

}  // namespace

std::vector<RoundMetrics> parse_metrics_csv(std::string_view text, std::string_view name) {
  static constexpr std::array<std::string_view, 19> kColumns = {
      "round",           "reward",          "latency_ms",         "delivery_rate",
      "qoe",             "hfqoe",           "twin_reward",        "desync_ms",
      "twin_latency_ms", "qoe_penalty_rate", "hfqoe_penalty_rate", "rate_bias_true",
      "rate_bias_est",   "cpu_bias_true",   "cpu_bias_est",       "infinite_latencies",
      "critic_loss",     "mean_abs_td",     "updates"};
  std::vector<RoundMetrics> rows;
  std::array<std::string_view, kColumns.size()> cells;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) {
      throw InputError(fmt::format("{}:{}: truncated: the last line has no newline", name,
                                   line + 1));
    }
    const std::string_view row = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line;
    std::size_t n = 0, start = 0;
    for (;;) {
      const std::size_t comma = row.find(',', start);
      if (n < cells.size()) cells[n] = row.substr(start, comma - start);
      ++n;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (n != cells.size()) {
      throw InputError(fmt::format("{}:{}: expected {} columns, got {}", name, line,
                                   cells.size(), n));
    }
    if (line == 1) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c] != kColumns[c]) {
          throw InputError(fmt::format("{}:1: not a dtec metrics.csv: column {} is '{}', "
                                       "expected '{}'",
                                       name, c + 1, cells[c], kColumns[c]));
        }
      }
      continue;
    }
    RoundMetrics m;
    m.round = parse_field<int>(cells[0], name, line, kColumns[0]) - 1;
    if (m.round != static_cast<int>(rows.size())) {
      throw InputError(fmt::format("{}:{}: expected round {}, got {}", name, line,
                                   rows.size() + 1, cells[0]));
    }
    double* doubles[] = {&m.reward,           &m.latency_ms,      &m.delivery_rate,
                         &m.qoe,              &m.hfqoe,           &m.twin_reward,
                         &m.desync_ms,        &m.twin_latency_ms, &m.qoe_penalty_rate,
                         &m.hfqoe_penalty_rate, &m.rate_bias_true, &m.rate_bias_est,
                         &m.cpu_bias_true,    &m.cpu_bias_est};
    for (std::size_t c = 0; c < std::size(doubles); ++c) {
      *doubles[c] = parse_field<double>(cells[c + 1], name, line, kColumns[c + 1]);
    }
    m.infinite_latencies = parse_field<int>(cells[15], name, line, kColumns[15]);
    m.critic_loss = parse_field<double>(cells[16], name, line, kColumns[16]);
    m.mean_abs_td = parse_field<double>(cells[17], name, line, kColumns[17]);
    m.updates = parse_field<std::uint64_t>(cells[18], name, line, kColumns[18]);
    rows.push_back(m);
  }
  if (line == 0) throw InputError(fmt::format("{}: empty file, expected a metrics.csv", name));
  return rows;
}

nlohmann::json summary_json(const Config& config, const RunOptions& options,
                            const RunResult& result) {
  auto means = [&](std::size_t from) {
    nlohmann::json j;
    const auto& r = result.rounds;
    const double n = static_cast<double>(r.size() - from);
    auto avg = [&](auto field) {
      double s = 0;
      for (std::size_t i = from; i < r.size(); ++i) s += field(r[i]);
      return n > 0 ? s / n : 0.0;
    };
    j["rounds"] = r.size() - from;
    j["reward"] = avg([](const RoundMetrics& m) { return m.reward; });
    j["latency_ms"] = avg([](const RoundMetrics& m) { return m.latency_ms; });
    j["delivery_rate"] = avg([](const RoundMetrics& m) { return m.delivery_rate; });
    j["qoe"] = avg([](const RoundMetrics& m) { return m.qoe; });
    j["hfqoe"] = avg([](const RoundMetrics& m) { return m.hfqoe; });
    j["twin_reward"] = avg([](const RoundMetrics& m) { return m.twin_reward; });
    j["desync_ms"] = avg([](const RoundMetrics& m) { return m.desync_ms; });
    j["qoe_penalty_rate"] = avg([](const RoundMetrics& m) { return m.qoe_penalty_rate; });
    j["hfqoe_penalty_rate"] = avg([](const RoundMetrics& m) { return m.hfqoe_penalty_rate; });
    return j;
  };
  const std::size_t n = result.rounds.size();
  nlohmann::json j;
  j["algorithm"] = options.algorithm;
  if (!options.profile.empty()) j["profile"] = options.profile;
  j["rounds"] = options.rounds;
  j["seed"] = options.seed;
  j["users"] = config.system.users;
  j["slots_per_round"] = config.system.slots_per_round;
  j["all_rounds"] = means(0);
  j["last_100_rounds"] = means(n > 100 ? n - 100 : 0);
  j["wall_s"] = result.wall_s;
  j["dtec_version"] = kDtecVersion;
  // The binary that finished the run (a resumed run's run.json names the one
  // that started it).
  j["provenance"] = provenance_json(nn::product_kernels());
  return j;
}

void write_outputs(const Config& config, const RunOptions& options, const RunResult& result) {
  write_file_atomic(options.out_dir / "config.toml", to_toml(config));
  write_file_atomic(options.out_dir / "metrics.csv", metrics_csv(result.rounds));
  write_file_atomic(options.out_dir / "summary.json",
                    summary_json(config, options, result).dump(2) + "\n");
}

}  // namespace dtec::experiment
