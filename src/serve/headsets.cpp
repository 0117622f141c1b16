#include "dtec/serve/headsets.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <thread>

#include "client.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/protocol.hpp"

namespace dtec::serve {
namespace {

/// The emulator's controller: each slot it reports what the headsets know
/// (the round's attention reports, the previous slot's tiles and
/// measurements) and executes the server's decision. It is a row with the
/// world's truth only because the headsets are the world: they know what
/// they showed.
class ServedPolicy final : public policy::Policy {
public:
  ServedPolicy(const Config& config, std::shared_ptr<Connection> connection, bool realtime)
      : shape_(config.system),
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
  void prepare(const Config&, std::shared_ptr<const gaze::AttentionTrace> trace,
               std::uint64_t) override {
    trace_ = std::move(trace);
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
    } else {
      report_.round_attention.clear();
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

  SessionShape shape_;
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
};

std::unique_ptr<policy::Policy> make_served(const policy::PolicyInfo& self, const Config& config,
                                            const policy::PolicyOptions&,
                                            const policy::WorldTruth&) {
  const auto* served = static_cast<const Served*>(self.context.get());
  return std::make_unique<ServedPolicy>(config, served->connection, served->realtime);
}

}  // namespace

experiment::RunResult run_headsets(const Config& config, const HeadsetsOptions& options) {
  auto served = std::make_shared<Served>();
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
