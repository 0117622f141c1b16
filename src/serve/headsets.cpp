#include "dtec/serve/headsets.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <thread>

#include "client.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/trace_assembly.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/twin/attention_reports.hpp"
#include "dtec/util/error.hpp"

namespace dtec::serve {
namespace {

/// The emulator's controller: each slot it reports what the headsets know
/// (the round's attention reports, the previous slot's tiles and
/// measurements) and executes the server's decision. It is a row with the
/// world's truth only because the headsets are the world: they know what
/// they showed.
class ServedPolicy final : public policy::Policy {
public:
  ServedPolicy(const Config& config, std::shared_ptr<Connection> connection, bool realtime,
               bool send_gaze)
      : shape_(config),
        twin_(config.twin),
        send_gaze_(send_gaze),
        connection_(std::move(connection)),
        report_(shape_),
        now_(config.system.users),
        next_(config.system.users),
        last_(config.system.users),
        slot_s_(config.system.frames_per_gop / config.system.frame_rate_hz),
        realtime_(realtime) {}

  std::string_view name() const override { return kServedAlgorithm; }
  void decide(const policy::DecisionContext&, model::Allocation&) override {
    throw std::logic_error("ServedPolicy: the server decides; step() asks it");
  }
  void prepare(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace,
               std::uint64_t seed) override {
    trace_ = std::move(trace);
    if (send_gaze_) {
      // The samples the run's trace was tiled from (the same assembly,
      // recorded); checked against its counts, so that the server, tiling
      // them, receives what `dtec run`'s twin receives.
      gaze_ = experiment::make_gaze_trace(config, trace_->slots, seed);
      gaze::TileCounter counter(shape_.tiling);
      for (int t = 0; t < trace_->slots; ++t) {
        for (int k = 0; k < shape_.users; ++k) {
          if (gaze::gop_tile_counts(gaze_.at(t, k), counter) != trace_->at(t, k)) {
            throw std::logic_error(fmt::format(
                "headsets: the gaze samples of slot {} user {} do not tile to the trace's counts",
                t, k));
          }
        }
      }
    }
    start_ = std::chrono::steady_clock::now();
  }
  bool explores() const override { return connection_->explores(); }
  const model::Allocation* greedy_allocation() const override {
    return now_.has_greedy ? &now_.greedy : nullptr;
  }
  policy::RoundStats on_round_end() override { return next_.stats; }

  policy::StepResult step(policy::Environment& env) override {
    const int slot = env.slot();
    if (next_.slot == slot) {
      std::swap(now_, next_);  // asked for when the last round ended
    } else {
      if (realtime_) {  // a GoP of F frames at the frame rate per slot
        std::this_thread::sleep_until(
            start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(slot * slot_s_)));
      }
      ask(env, slot, now_);
    }
    const policy::StepResult r = env.execute(now_.allocation);
    last_.users = r.info->physical->users;
    // A round's first report goes out as soon as the round's last slot
    // ended: its decision carries what the controller learned in the round,
    // which the round's metrics row needs.
    if ((slot + 1) % shape_.slots_per_round == 0) ask(env, slot + 1, next_);
    return r;
  }

private:
  struct Asked {
    std::int64_t slot = -1;
    model::Allocation allocation, greedy;
    bool has_greedy = false;
    policy::RoundStats stats;
    explicit Asked(int users) : allocation(users), greedy(users) {}
  };

  /// What the headsets report before slot `slot`: the round's attention
  /// reports at its first slot, and the previous slot's tiles and
  /// measurements (env has executed slot − 1).
  void ask(const policy::Environment& env, int slot, Asked& into) {
    const int users = shape_.users;
    report_.slot = slot;
    if (slot % shape_.slots_per_round == 0) {
      report_.round_attention.resize(static_cast<std::size_t>(shape_.slots_per_round * users));
      env.twin().round_reports(slot / shape_.slots_per_round, *trace_, report_.round_attention);
      if (send_gaze_) round_gaze(slot / shape_.slots_per_round);
    } else {
      report_.round_attention.clear();
      report_.round_gaze.clear();
    }
    report_.has_feedback = slot > 0;
    if (slot > 0) {
      for (int k = 0; k < users; ++k) {
        report_.shown[k] = trace_->at(slot - 1, k);
        const model::UserOutcome& u = last_.users[k];
        report_.measured[k] = {u.delivered, u.t_total_s, u.rate_bps};
      }
      report_.feedback = env.last_feedback();
    }
    encode_report(report_, message_);
    connection_->decide(message_, into.allocation, into.greedy, &into.has_greedy, into.stats);
    into.slot = slot;
  }

  /// The gaze form of round `round`'s reports: each entry the samples of
  /// the slot whose counts round_reports gives for it.
  void round_gaze(int round) {
    const int users = shape_.users;
    report_.round_gaze.resize(report_.round_attention.size());
    for (int i = 0; i < shape_.slots_per_round; ++i) {
      const int source =
          twin::attention_report_slot(twin_, shape_.slots_per_round, round, i, trace_->slots);
      for (int k = 0; k < users; ++k) {
        report_.round_gaze[static_cast<std::size_t>(i) * users + k] = gaze_.at(source, k);
      }
    }
  }

  SessionShape shape_;
  TwinConfig twin_;
  bool send_gaze_;
  gaze::GazeTrace gaze_;
  std::shared_ptr<Connection> connection_;
  SlotReport report_;
  v1::SlotReport message_;
  Asked now_, next_;
  model::SlotOutcome last_;
  std::shared_ptr<const gaze::AttentionTrace> trace_;
  double slot_s_;
  bool realtime_;
  std::chrono::steady_clock::time_point start_;
};

struct Served {
  std::shared_ptr<Connection> connection;
  bool realtime = false;
  bool send_gaze = false;
};

std::unique_ptr<policy::Policy> make_served(const policy::PolicyInfo& self, const Config& config,
                                            const policy::PolicyOptions&,
                                            const policy::WorldTruth&) {
  const auto* served = static_cast<const Served*>(self.context.get());
  return std::make_unique<ServedPolicy>(config, served->connection, served->realtime,
                                        served->send_gaze);
}

}  // namespace

experiment::RunResult run_headsets(const Config& config, const HeadsetsOptions& options) {
  const bool send_gaze = options.attention == AttentionForm::kGaze;
  if (send_gaze && !experiment::attention_has_gaze(config)) {
    throw InputError("--attention gaze: " + config.source_name +
                     " takes its attention data from a trace cache (gaze.source = \"cache\"), "
                     "which holds tile counts, not gaze samples; use --attention counts, or "
                     "gaze.source = \"synthetic\" or \"dataset\"");
  }
  auto served = std::make_shared<Served>();
  served->send_gaze = send_gaze;
  served->connection = std::make_shared<Connection>(config, options);
  served->connection->open();
  served->realtime = options.realtime;
  policy::PolicyInfo row{.name = kServedAlgorithm,
                         .display_name = "served (dtec serve)",
                         .make_with_truth = make_served,
                         .round_cost = [](double) { return 1.0; }};
  row.context = served;
  const registry::Registry table = registry::builtin().with(row);
  experiment::RunSpec spec;
  spec.algorithm = kServedAlgorithm;
  spec.profile = config.agent.default_profile;
  spec.rounds = options.rounds;
  spec.seed = options.seed;
  auto result = experiment::start_run(table, config, spec, options.out, options.force,
                                      /*progress=*/false);
  spdlog::info("event=headsets_done session={} rounds={}", served->connection->session_id(),
               options.rounds);
  return result;
}

}  // namespace dtec::serve
