#pragma once
/// One served cell (docs/serve.md, "Sessions"): the DTEC of K users as
/// `dtec run` runs it — an env::EdgeState and a registry policy — fed by a
/// client's reports instead of a simulated world. Each session runs its
/// policy on a thread of its own, in the policy's own step(): the
/// environment it steps is the stream (ServedEnvironment), whose execute()
/// publishes the slot's decision and waits for the next report. So a served
/// run computes exactly what `dtec run` computes on the same reports.
///
/// Checkpoints (atomic, checksummed: experiment/checkpoint.hpp; written by
/// the server's CheckpointWriter, from a payload taken at the instant named) hold the
/// DTEC's state, the policy's, the last decision and the slot expected
/// next; a restored session resends that decision and continues. A
/// controller that does not train is checkpointed as it waits for a
/// report: after its first decision, every round and every
/// checkpoint_interval_s, each written once that decision went out (the
/// next decision announces it as Decision.durable_slot), and when the
/// session stops. A learner is checkpointed between two slots, after each round's on_round_end (its
/// learning state is consistent only there): a restart loses at most the
/// round in progress, which the client's reports replay.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "dtec/config/config.hpp"
#include "dtec/env/edge_state.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/checkpoint_writer.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/v1/edge.pb.h"

namespace dtec::serve {

/// What the server sets for every session.
struct SessionOptions {
  std::string algorithm;            ///< a deployable row of the registry
  std::string profile = "tuned";    ///< agent profile (learners)
  std::uint64_t seed = 1;           ///< the policy's streams
  double decision_deadline_s = 0.1; ///< beyond it, the 2K fallback
  double checkpoint_interval_s = 10;
  /// A learner trains on a thread of its own and decides with the actor it
  /// last published (policy::Policy::learn_asynchronously); false: it
  /// trains in its step(), as `dtec run` does, so that a served run equals
  /// the in-process one byte for byte (--learning sync).
  bool asynchronous_learning = true;
};

/// Where a session's decisions go: the stream attached to it, if any.
/// Called with the session's lock held, so that a sink cannot be detached
/// (and destroyed) during a call.
class DecisionSink {
public:
  virtual ~DecisionSink() = default;
  /// On the session's thread.
  virtual void send(const v1::Decision& decision) = 0;
  /// Another sink was attached in this one's place (a resume on another
  /// stream); on the thread that attached it.
  virtual void replaced() = 0;
};

/// The session was stopped while it waited (server shutdown).
struct SessionStopped {};

/// What a session does with the report of a slot after slot 0 (`report`,
/// decoded): prices the previous slot as the headsets measured it (the
/// users' acknowledgements, latency and rate overriding the model where they
/// differ), records it into `edge` and begins the reported slot (at a
/// round's start, the DT update with its attention). `measured` and
/// `physical` are scratch of K users.
void record_report(env::EdgeState& edge, const SlotReport& report,
                   model::SlotConditions& measured, model::SlotOutcome& physical);

class Session {
public:
  /// A new session `id` of `tenant`; its thread starts and waits for slot 0.
  Session(const Config& config, const registry::Registry& table, SessionOptions options,
          std::string id, std::string tenant, std::filesystem::path checkpoint_path,
          CheckpointWriter& writer,
          std::function<void(double latency_s, bool fallback)> on_decision = {},
          std::function<void()> on_checkpoint = {});
  /// The session stored at `checkpoint_path`: InputError naming the file
  /// unless it is one of this configuration and algorithm.
  static std::unique_ptr<Session> restore(
      const Config& config, const registry::Registry& table, const SessionOptions& options,
      const std::filesystem::path& checkpoint_path, CheckpointWriter& writer,
      std::function<void(double, bool)> on_decision = {}, std::function<void()> on_checkpoint = {});
  /// Stops the thread; writes a final checkpoint if the session is waiting
  /// for a report (the state a restart resumes).
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// The registry row of `name` if a session can serve it: deployable, and
  /// not trained offline; InputError naming --algorithm otherwise.
  static const policy::PolicyInfo& check_algorithm(const registry::Registry& table,
                                                   const std::string& name);

  const std::string& id() const { return id_; }
  const std::string& tenant() const { return tenant_; }
  const SessionShape& shape() const { return shape_; }

  /// Attaches `sink` once the session waits for a report, replacing any
  /// other (whose replaced() it calls); fills the Welcome (next slot, last
  /// decision).
  void attach(DecisionSink* sink, v1::Welcome& welcome);
  /// Detaches `sink` if it is the attached one.
  void detach(DecisionSink* sink);

  /// Decodes `message` into the waiting report and hands it to the session
  /// thread; the decision goes to the attached sink. A ProtocolError leaves
  /// the session as it was.
  /// `from` is the stream it came on: a stream that another one replaced
  /// delivers nothing more.
  std::optional<ProtocolError> deliver(const v1::SlotReport& message, const DecisionSink* from);

  /// Writes a checkpoint now if the session waits for a report (drain).
  void checkpoint_if_waiting();
  /// Seconds since the session's last checkpoint.
  double checkpoint_age_s() const;
  /// How far its learner's training is behind the transitions it stored, in
  /// rounds (0 for a controller that does not train, or trains in step()).
  double learner_lag_rounds() const;

private:
  class ServedEnvironment;
  Session(const Config& config, const registry::Registry& table, SessionOptions options,
          std::string id, std::string tenant, std::filesystem::path checkpoint_path,
          CheckpointWriter& writer, std::function<void(double, bool)> on_decision,
          std::function<void()> on_checkpoint, const std::string* payload);

  /// The options its policies are made with.
  policy::PolicyOptions policy_options() const;
  void run();
  /// Blocks the session thread until deliver() hands it the report of
  /// `slot`; throws SessionStopped on stop.
  void wait_report(std::int64_t slot);
  /// Publishes `allocation` as slot's decision, then waits for the next
  /// report and records it into the edge state.
  void publish_and_wait(const model::Allocation& allocation, bool fallback);
  void record_report();
  /// Where a checkpoint is taken (docs/serve.md, "Checkpoints"): waiting
  /// for a report (controllers that do not train: any time), or between two
  /// slots of a learner, after a round's last on_round_end.
  enum class Phase : std::uint8_t { kAwaitingReport = 0, kBetweenSteps = 1 };
  /// Takes the checkpoint of this instant (its payload) and hands it to the
  /// server's writer: the file's write and fsyncs are off the decision path.
  void checkpoint_locked(Phase phase);
  /// The writer wrote (or failed to write) the checkpoint of `durable_slot`.
  void checkpoint_done(std::string&& storage, std::int64_t durable_slot, bool written);
  std::string checkpoint_payload(Phase phase, std::int64_t durable_slot);
  /// A learner, after a decision went out: has the writer prepare the next
  /// checkpoint's storage once the round's end is kPrepareSlotsAhead reports away.
  void prepare_payload_storage();
  static constexpr std::int64_t kPrepareSlotsAhead = 8;
  bool preparing_payload_ = false;  ///< a prepare() is queued (mu_)
  std::size_t payload_bytes_ = 0;  ///< the last checkpoint payload's size
  void load_payload(const std::string& payload, const std::string& name);

  Config config_;
  SessionOptions options_;
  std::string id_, tenant_, config_hash_;
  std::filesystem::path checkpoint_path_;
  SessionShape shape_;
  std::function<void(double, bool)> on_decision_;
  std::function<void()> on_checkpoint_;

  env::EdgeState edge_;
  std::unique_ptr<policy::Policy> policy_;
  std::unique_ptr<policy::Policy> fallback_;  ///< avg2k
  std::unique_ptr<ServedEnvironment> env_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  DecisionSink* sink_ = nullptr;
  bool waiting_ = false;       ///< the thread waits for the report of next_slot_
  bool report_ready_ = false;  ///< deliver() filled report_
  bool stop_ = false;
  bool started_ = false;       ///< slot 0 was reported (edge_ was reset)
  std::int64_t next_slot_ = 0;
  SlotReport report_;
  model::Allocation allocation_, fallback_allocation_;
  model::SlotOutcome physical_;
  model::SlotConditions measured_;  ///< the previous slot as the headsets measured it
  v1::Decision last_decision_;
  bool has_decision_ = false;
  bool learning_ = false;  ///< the policy trains (checkpoints between steps only)
  Phase restored_phase_ = Phase::kAwaitingReport;
  policy::RoundStats stats_;  ///< the last round's, sent with the next round's first decision
  std::chrono::steady_clock::time_point report_time_, last_checkpoint_;
  std::chrono::steady_clock::time_point checkpoint_taken_;  ///< the last handed to the writer
  std::int64_t durable_slot_ = 0;  ///< of the last checkpoint written whole
  CheckpointWriter& writer_;
  std::string spare_payload_;  ///< storage for the next payload (prepared, or a written one's)
  std::thread thread_;
};

}  // namespace dtec::serve
