#include "dtec/serve/session.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sstream>
#include <stdexcept>
#include <utility>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/model/equations.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/error.hpp"

namespace dtec::serve {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

policy::PolicyOptions Session::policy_options() const {
  policy::PolicyOptions p;
  p.profile = options_.profile;
  p.seed = options_.seed;
  p.state_dim = edge_.state_dim();
  p.action_dim = edge_.action_dim();
  return p;
}

/// The stream as the policy's environment: the decision context is the
/// session's EdgeState; executing a slot publishes its decision and returns
/// once the next report has been recorded.
class Session::ServedEnvironment final : public policy::Environment {
public:
  explicit ServedEnvironment(Session& s) : s_(s) {}
  int slot() const override { return s_.edge_.slot(); }
  std::span<const float> observation() const override { return s_.edge_.observation(); }
  int state_dim() const override { return s_.edge_.state_dim(); }
  int action_dim() const override { return s_.edge_.action_dim(); }
  const model::SystemParams& params() const override { return s_.edge_.params(); }
  const twin::DigitalTwin& twin() const override { return s_.edge_.twin(); }
  const model::HorizonFairness& fairness() const override { return s_.edge_.fairness(); }
  const model::HorizonFairness& twin_fairness() const override {
    return s_.edge_.twin_fairness();
  }
  const world::Feedback& last_feedback() const override { return s_.edge_.last_feedback(); }
  const model::DeliveryLedger& deliveries() const override { return s_.edge_.deliveries(); }
  void map_action(std::span<const float> action, model::Allocation& out) const override {
    s_.edge_.map_action(action, out);
  }
  void action_of(const model::Allocation& a, std::span<float> action) const override {
    s_.edge_.action_of(a, action);
  }

  policy::StepResult execute(const model::Allocation& allocation) override {
    // A decision later than the deadline is replaced by the 2K fallback
    // (decided on the same context: it needs no solver).
    const double decision_s = seconds_since(s_.report_time_);
    const bool late = decision_s > s_.options_.decision_deadline_s;
    if (late) {
      s_.fallback_->decide(*this, s_.fallback_allocation_);
      spdlog::warn("event=fallback session={} slot={} decision_s={:.6f}", s_.id_, slot(),
                   decision_s);
    }
    s_.publish_and_wait(late ? s_.fallback_allocation_ : allocation, late);
    policy::StepResult r;
    r.state = s_.edge_.observation();
    r.reward = s_.edge_.info().twin_reward;
    r.truncated = s_.edge_.round_starts();
    r.info = &s_.edge_.info();
    return r;
  }

private:
  Session& s_;
};

Session::Session(const Config& config, const registry::Registry& table, SessionOptions options,
                 std::string id, std::string tenant, std::filesystem::path checkpoint_path,
                 CheckpointWriter& writer, std::function<void(double, bool)> on_decision,
                 std::function<void()> on_checkpoint)
    : Session(config, table, std::move(options), std::move(id), std::move(tenant),
              std::move(checkpoint_path), writer, std::move(on_decision),
              std::move(on_checkpoint), nullptr) {}

Session::Session(const Config& config, const registry::Registry& table, SessionOptions options,
                 std::string id, std::string tenant, std::filesystem::path checkpoint_path,
                 CheckpointWriter& writer, std::function<void(double, bool)> on_decision,
                 std::function<void()> on_checkpoint, const std::string* payload)
    : config_(config),
      options_(std::move(options)),
      id_(std::move(id)),
      tenant_(std::move(tenant)),
      config_hash_(config_hash(config)),
      checkpoint_path_(std::move(checkpoint_path)),
      shape_(config),
      on_decision_(std::move(on_decision)),
      on_checkpoint_(std::move(on_checkpoint)),
      edge_(config),
      report_(shape_),
      allocation_(config.system.users),
      fallback_allocation_(config.system.users),
      physical_(config.system.users),
      measured_(config.system.users),
      writer_(writer) {
  const policy::PolicyInfo& row = check_algorithm(table, options_.algorithm);
  learning_ = row.training == policy::Training::kContinual;
  policy_ = row.make(row, config_, policy_options());
  if (learning_ && row.bytes) {
    // A learner's checkpoint is megabytes: the first one's storage is
    // prepared before its round ends (prepare_payload_storage), as every later one's.
    payload_bytes_ = row.bytes(row, config_, policy_options());
  }
  const policy::PolicyInfo& fb = table.at(policy::kAvg2k);
  fallback_ = fb.make(fb, config_, policy_options());
  policy_->prepare(config_, std::make_shared<gaze::AttentionTrace>(), options_.seed);
  env_ = std::make_unique<ServedEnvironment>(*this);
  last_checkpoint_ = checkpoint_taken_ = Clock::now();
  if (payload) load_payload(*payload, checkpoint_path_.string());
  // After the restore: the training thread starts on the state it loaded.
  if (learning_ && options_.asynchronous_learning) policy_->learn_asynchronously();
  thread_ = std::thread([this] { run(); });
}

const policy::PolicyInfo& Session::check_algorithm(const registry::Registry& table,
                                                  const std::string& name) {
  const policy::PolicyInfo& row = table.at(name);
  if (!row.deployable()) {
    throw InputError(fmt::format(
        "--algorithm {}: not deployable (it reads the physical world's truth); a served DTEC "
        "runs a deployable controller",
        row.name));
  }
  if (row.training == policy::Training::kOffline) {
    throw InputError(fmt::format(
        "--algorithm {}: trains offline on a run's attention data before its first slot; "
        "serve a continual learner or a controller that does not train",
        row.name));
  }
  return row;
}

std::unique_ptr<Session> Session::restore(const Config& config, const registry::Registry& table,
                                          const SessionOptions& options,
                                          const std::filesystem::path& path,
                                          CheckpointWriter& writer,
                                          std::function<void(double, bool)> on_decision,
                                          std::function<void()> on_checkpoint) {
  const std::string payload = experiment::read_checkpoint(path);
  spdlog::info("event=checkpoint_read file={} state_hash={:016x}", path.filename().string(),
               bin::fnv1a64(payload));
  // The id and tenant are read from the payload by load_payload.
  return std::unique_ptr<Session>(new Session(config, table, options, "", "", path, writer,
                                              std::move(on_decision), std::move(on_checkpoint),
                                              &payload));
}

Session::~Session() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
    if (waiting_ && started_ && !learning_) checkpoint_locked(Phase::kAwaitingReport);
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  writer_.wait_idle(this);  // its last checkpoint written (the writer calls back into it)
}

void Session::run() {
  try {
    if (!started_) {
      wait_report(0);
      edge_.reset(report_.round_attention);
      // A learner's first checkpoint is its first round's: before it there
      // is nothing learned, and a server that lost the session answers
      // NOT_FOUND, to which a client holding every report since slot 0
      // opens a new one and sends them again. (Taken here, 64 sessions'
      // first payloads of megabytes delayed their first decisions.)
      started_ = true;
    } else if (restored_phase_ == Phase::kAwaitingReport) {
      wait_report(next_slot_);  // restored: its last decision went out with the Welcome
      record_report();
    } else {
      // Restored between two slots: the next decision is made at once, its
      // deadline counted from now (no report started it).
      std::lock_guard lock(mu_);
      report_time_ = Clock::now();
    }
    for (;;) {
      if (!policy_->step(*env_).truncated) continue;
      stats_ = policy_->on_round_end();
      if (learning_) {
        std::lock_guard lock(mu_);
        checkpoint_locked(Phase::kBetweenSteps);
      }
    }
  } catch (const SessionStopped&) {
  } catch (const std::exception& e) {
    // A bug: the session ends, the server and the other sessions carry on.
    spdlog::error("session={} event=session_failed error=\"{}\"", id_, e.what());
    std::lock_guard lock(mu_);
    stop_ = true;
    cv_.notify_all();
  }
}

void Session::wait_report(std::int64_t slot) {
  std::unique_lock lock(mu_);
  next_slot_ = slot;
  waiting_ = true;
  cv_.notify_all();  // attach() waits for this
  cv_.wait(lock, [this] { return report_ready_ || stop_; });
  if (stop_) throw SessionStopped{};
  waiting_ = false;
  report_ready_ = false;
}

void Session::publish_and_wait(const model::Allocation& allocation, bool fallback) {
  const std::int64_t slot = edge_.slot();
  edge_.predict(allocation);
  double latency_s = 0;
  {
    std::lock_guard lock(mu_);
    next_slot_ = slot + 1;
    const bool round_ends = next_slot_ % shape_.slots_per_round == 0;
    const bool due = !learning_ && (slot == 0 || round_ends ||
                                    seconds_since(checkpoint_taken_) >= options_.checkpoint_interval_s);
    // The decision goes out first, then the checkpoint is written (a write
    // and two fsyncs, milliseconds, are not the slot's latency). So the
    // decision names the durable slot of the checkpoint before (the client
    // keeps its reports from there: correct if the server dies before the
    // new one is complete); the next decision names the new one.
    DecisionExtras extras;
    extras.greedy = policy_->greedy_allocation();
    if (slot > 0 && slot % shape_.slots_per_round == 0) extras.round_stats = &stats_;
    encode_decision(slot, allocation, fallback, durable_slot_, extras, last_decision_);
    has_decision_ = true;
    waiting_ = true;  // the state a checkpoint holds: waiting for next_slot_'s report
    if (sink_) sink_->send(last_decision_);
    latency_s = seconds_since(report_time_);
    if (due) checkpoint_locked(Phase::kAwaitingReport);
  }
  // An asynchronous learner's updates run from now until the next report's
  // transition is stored: never while a decision is computed.
  policy_->decision_published();
  if (learning_) prepare_payload_storage();
  if (on_decision_) on_decision_(latency_s, fallback);
  wait_report(slot + 1);
  record_report();
}

void record_report(env::EdgeState& edge, const SlotReport& report,
                   model::SlotConditions& measured, model::SlotOutcome& physical) {
  // The previous slot as the headsets measured it: its tiles, the effective
  // gain and the shortfalls price it with the model's own equations; the
  // users' acknowledgements (delivered or not) and measured latency and rate
  // are the truth where they differ from that pricing.
  const int users = edge.params().users();
  for (int k = 0; k < users; ++k) {
    measured.tiles[k] = report.shown[k];
    measured.channel_gain[k] = report.feedback.channel_gain[k];
    measured.rate_bias[k] = report.feedback.rate_bias_fraction[k];
    measured.cpu_bias[k] = report.feedback.cpu_bias_fraction[k];
  }
  const model::SystemParams& p = edge.params();
  model::evaluate_slot(p, measured, edge.last_allocation(), physical);
  for (int k = 0; k < users; ++k) {
    model::UserOutcome& u = physical.users[k];
    const Measurement& m = report.measured[k];
    u.t_total_s = m.latency_s;
    u.rate_bps = m.rate_bps;
    if (u.delivered != m.delivered) {
      std::array<double, model::kLevels> bits{};
      for (int a = 0; a < model::kLevels; ++a) {
        bits[a] = model::tile_bits(edge.last_allocation().resolution[k][a],
                                   p.config.tile_bits_max);
      }
      u.delivered = m.delivered;
      u.psnr_db = model::psnr_db(u.delivered, p.config.psnr_epsilon);
      u.qoe = model::qoe(u.psnr_db, measured.tiles[k], bits, p.config.tile_bits_th);
    }
  }
  model::summarise(p, physical);
  edge.record(physical, report.feedback);
  edge.begin_slot(report.round_attention);
}

void Session::record_report() { serve::record_report(edge_, report_, measured_, physical_); }

void Session::attach(DecisionSink* sink, v1::Welcome& welcome) {
  std::unique_lock lock(mu_);
  cv_.wait(lock, [this] { return (waiting_ && !report_ready_) || stop_; });
  if (stop_) throw SessionStopped{};
  // Under the lock: the old sink's stream may be ending, and it detaches
  // itself (taking this lock) before it is destroyed.
  if (sink_ && sink_ != sink) sink_->replaced();
  sink_ = sink;
  welcome.set_protocol_version(kProtocolVersion);
  welcome.set_session_id(id_);
  welcome.set_next_slot(next_slot_);
  welcome.set_decision_deadline_s(options_.decision_deadline_s);
  welcome.set_slots_per_round(static_cast<std::uint32_t>(shape_.slots_per_round));
  welcome.set_algorithm(options_.algorithm);
  welcome.set_explores(policy_->explores());
  if (has_decision_) *welcome.mutable_last_decision() = last_decision_;
}

void Session::detach(DecisionSink* sink) {
  std::lock_guard lock(mu_);
  if (sink_ == sink) sink_ = nullptr;
}

std::optional<ProtocolError> Session::deliver(const v1::SlotReport& message,
                                             const DecisionSink* from) {
  {
    std::lock_guard lock(mu_);
    if (stop_) return ProtocolError{"slot", "the session has stopped"};
    if (from != sink_) {
      return ProtocolError{"session_id", "the session was resumed on another stream"};
    }
    if (!waiting_ || report_ready_) {
      return ProtocolError{"slot", fmt::format("slot {}: the decision of the previous report is "
                                               "not out yet (one report at a time)",
                                               message.slot())};
    }
    if (auto e = decode_report(message, shape_, next_slot_, report_)) return e;
    report_time_ = Clock::now();
    report_ready_ = true;
  }
  // Woken after the unlock: a session thread woken under the lock would
  // block on it at once (two more context switches on a busy core).
  cv_.notify_all();
  return std::nullopt;
}

void Session::checkpoint_if_waiting() {
  std::lock_guard lock(mu_);
  if (waiting_ && !report_ready_ && started_ && !learning_) {
    checkpoint_locked(Phase::kAwaitingReport);
  }
}

double Session::checkpoint_age_s() const {
  std::lock_guard lock(mu_);
  return seconds_since(last_checkpoint_);
}

double Session::learner_lag_rounds() const {
  // The policy reads an atomic of its training thread: no session lock.
  return policy_->learner_lag_slots() / shape_.slots_per_round;
}

}  // namespace dtec::serve
