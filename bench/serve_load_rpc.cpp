// dtec-serve-load over gRPC: one reactor per session on the callback API
// (no thread per session), a timer thread that releases each session's
// slots at their scheduled times (open loop), and the flood of refused calls.
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <thread>

#include "dtec/model/system.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/serve/server.hpp"
#include "dtec/util/atomic_file.hpp"
#include "client.hpp"  // src/serve: status_name
#include "dtec/v1/edge.grpc.pb.h"
#include "serve_load.hpp"
#include "serve_load_clock.hpp"

namespace dtec::serve_load {
namespace {

/// A channel as dtec headsets makes it (TLS with --tls-ca, else local
/// credentials); `own_connection`: a TCP connection of its own, not one
/// shared with the process's other channels to the same address.
std::shared_ptr<grpc::Channel> make_channel(const Options& o, bool own_connection) {
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  if (!o.tls_ca.empty()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = read_file(o.tls_ca);
    credentials = grpc::SslCredentials(ssl);
  } else {
    if (!serve::is_loopback(o.connect)) {
      throw std::invalid_argument("--connect " + o.connect + ": not loopback; give --tls-ca");
    }
    credentials = grpc::experimental::LocalCredentials(LOCAL_TCP);
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(1 << 20);
  if (!o.tls_server_name.empty()) args.SetSslTargetNameOverride(o.tls_server_name);
  if (own_connection) args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return grpc::CreateCustomChannel(o.connect, credentials, args);
}

class Driver;

/// One session: Hello, then one report per released slot (open loop) or
/// per decision (closed loop), each decision checked and timed.
class LoadSession final : public grpc::ClientBidiReactor<v1::ClientMessage, v1::ServerMessage> {
public:
  LoadSession(const Config& config, const Options& o, const Schedule& schedule, int index)
      : system_(config.system),
        options_(o),
        schedule_(schedule),
        index_(static_cast<std::size_t>(index)),
        source_(config, o.seed, index),
        received_(config.system.users),
        greedy_(config.system.users),
        channel_(make_channel(o, true)),
        stub_(v1::EdgeController::NewStub(channel_)) {
    context_.AddMetadata("authorization", "Bearer " + o.token);
    v1::Hello* h = hello_.mutable_hello();
    h->set_protocol_version(serve::kProtocolVersion);
    h->set_config_hash(serve::config_hash(config));
    h->set_users(static_cast<std::uint32_t>(config.system.users));
  }

  void start() {
    stub_->async()->Session(&context_, this);
    std::lock_guard lock(mu_);
    writing_ = true;
    StartWrite(&hello_);
    StartRead(&in_);
    StartCall();
  }
  /// Open loop: `slot`'s time has come.
  void release(std::int64_t slot) {
    std::lock_guard lock(mu_);
    released_ = slot;
    pump_locked();
  }
  /// Closed loop: start sending.
  void go(Clock::time_point count_from) {
    std::lock_guard lock(mu_);
    count_from_ = count_from;
    go_ = true;
    pump_locked();
  }
  void set_count_window(Clock::time_point from) {
    std::lock_guard lock(mu_);
    count_from_ = from;
  }
  /// No more slots: finish the backlog, then close.
  void stop() {
    std::lock_guard lock(mu_);
    stopping_ = true;
    pump_locked();
  }
  void cancel() { context_.TryCancel(); }
  /// With mu_ held (wait_all).
  bool welcomed_or_done_locked() const { return welcomed_ || done_; }
  bool done_locked() const { return done_; }
  /// What the session measured (once done).
  void collect(Result& r) {
    std::lock_guard lock(mu_);
    r.latency_s.insert(r.latency_s.end(), latency_.begin(), latency_.end());
    r.slot_of.insert(r.slot_of.end(), slots_.begin(), slots_.end());
    r.session_of.insert(r.session_of.end(), slots_.size(), static_cast<int>(index_));
    r.send_late_s.insert(r.send_late_s.end(), late_.begin(), late_.end());
    r.decisions += static_cast<std::int64_t>(latency_.size());
    r.fallbacks += fallbacks_;
    r.learner_updates += learner_updates_;
    r.errors += errors_;
    if (!status_.ok() && status_.error_code() != grpc::StatusCode::CANCELLED) ++r.errors;
    if (r.first_error.empty() && !status_.ok()) {
      r.first_error = std::string(serve::status_name(status_.error_code())) + ": " +
                      status_.error_message();
    }
    if (r.first_error.empty()) r.first_error = error_;
    // Open loop: slots whose time came that were never answered.
    if (!closed_loop()) r.unsent += std::max<std::int64_t>(0, released_ + 1 - answered_);
  }

  void OnWriteDone(bool ok) override {
    std::lock_guard lock(mu_);
    writing_ = false;
    if (ok) pump_locked();
  }
  void OnWritesDoneDone(bool) override {}
  void OnReadDone(bool ok) override {
    if (!ok) return;  // the stream ended: OnDone follows
    const auto now = Clock::now();
    std::lock_guard lock(mu_);
    if (in_.has_welcome()) {
      if (in_.welcome().next_slot() != 0) {
        error_ = "the Welcome of a new session does not start at slot 0";
        ++errors_;
      }
      welcomed_ = true;
      next_ = 0;
      prepare_locked();
      cv_.notify_all();
    } else if (in_.has_decision() && awaiting_) {
      const std::int64_t slot = next_;
      if (serve::decode_decision(in_.decision(), system_, slot, received_, greedy_, &has_greedy_,
                                 stats_)) {
        ++errors_;
      }
      const auto from = closed_loop() ? sent_at_ : schedule_.due(index_, slot);
      if (from >= count_from_) {
        latency_.push_back(std::chrono::duration<double>(now - from).count());
        slots_.push_back(slot);
        if (in_.decision().fallback()) ++fallbacks_;
      }
      // A learner's round statistics ride on each round's first decision.
      if (in_.decision().has_round_stats()) {
        learner_updates_ += static_cast<std::int64_t>(in_.decision().round_stats().updates());
      }
      awaiting_ = false;
      answered_ = slot + 1;
      ++next_;
      prepare_locked();
    } else {
      error_ = "an unexpected message";
      ++errors_;
    }
    StartRead(&in_);
    pump_locked();
  }
  void OnDone(const grpc::Status& status) override {
    std::lock_guard lock(mu_);
    status_ = status;
    done_ = true;
    cv_.notify_all();
  }

  std::mutex mu_;
  std::condition_variable cv_;

private:
  bool closed_loop() const { return options_.mode == Mode::closed_loop; }
  /// The next slot's report, into the buffer the write in flight does not use.
  void prepare_locked() {
    serve::encode_report(source_.next(next_), *out_[next_ & 1].mutable_report());
  }
  /// Sends the next report if its time has come and the stream is free;
  /// closes once stopping with nothing left.
  void pump_locked() {
    if (!welcomed_ || done_ || closing_ || awaiting_ || writing_) return;
    const bool due = closed_loop() ? go_ && !stopping_ : next_ <= released_;
    if (due) {
      awaiting_ = writing_ = true;
      sent_at_ = Clock::now();
      if (!closed_loop()) {
        const auto scheduled = schedule_.due(index_, next_);
        if (scheduled >= count_from_) {
          late_.push_back(std::chrono::duration<double>(sent_at_ - scheduled).count());
        }
      }
      StartWrite(&out_[next_ & 1]);
    } else if (stopping_) {
      closing_ = true;
      StartWritesDone();
    }
  }

  SystemConfig system_;
  const Options& options_;
  const Schedule& schedule_;
  std::size_t index_;
  ReportSource source_;
  model::Allocation received_, greedy_;
  bool has_greedy_ = false;
  policy::RoundStats stats_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::EdgeController::Stub> stub_;
  grpc::ClientContext context_;
  v1::ClientMessage hello_, out_[2];
  v1::ServerMessage in_;
  bool welcomed_ = false, writing_ = false, awaiting_ = false, go_ = false, stopping_ = false,
       closing_ = false, done_ = false;
  std::int64_t next_ = 0, released_ = -1, answered_ = 0;
  Clock::time_point sent_at_, count_from_ = Clock::time_point::max();
  std::vector<double> latency_, late_;
  std::vector<std::int64_t> slots_;
  std::int64_t fallbacks_ = 0, errors_ = 0, learner_updates_ = 0;
  std::string error_;
  grpc::Status status_;
};

template <class Pred>
bool wait_all(std::vector<std::unique_ptr<LoadSession>>& sessions, Clock::time_point until,
              Pred pred) {
  for (auto& s : sessions) {
    std::unique_lock lock(s->mu_);
    if (!s->cv_.wait_until(lock, until, [&] { return pred(*s); })) return false;
  }
  return true;
}

}  // namespace

Result run_rpc(const Config& config, const Options& o) {
  // The schedule's start is set once every session is welcomed.
  Schedule schedule(Clock::time_point::max(), o.rate_hz, o.sessions);
  std::vector<std::unique_ptr<LoadSession>> sessions;
  for (int s = 0; s < o.sessions; ++s) {
    sessions.push_back(std::make_unique<LoadSession>(config, o, schedule, s));
  }
  for (auto& s : sessions) s->start();
  const auto welcome_by = Clock::now() + std::chrono::seconds(30);
  wait_all(sessions, welcome_by, [](LoadSession& s) { return s.welcomed_or_done_locked(); });
  schedule.t0 = Clock::now() + std::chrono::milliseconds(50);
  const auto count_from = schedule.t0 + seconds(o.warmup_s);
  const auto end = count_from + seconds(o.duration_s);
  for (auto& s : sessions) s->set_count_window(count_from);
  if (o.mode == Mode::closed_loop) {
    std::this_thread::sleep_until(schedule.t0);
    for (auto& s : sessions) s->go(count_from);
    std::this_thread::sleep_until(end);
  } else {
    // The timer: each session's next slot in order of their times.
    using Item = std::pair<Clock::time_point, std::pair<std::size_t, std::int64_t>>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::size_t s = 0; s < sessions.size(); ++s) queue.push({schedule.due(s, 0), {s, 0}});
    const auto spin = spin_for(o.spin, o.rate_hz * o.sessions);
    while (!queue.empty()) {
      const auto [due, what] = queue.top();
      if (due >= end) break;
      queue.pop();
      wait_until(due, spin);
      sessions[what.first]->release(what.second);
      queue.push({schedule.due(what.first, what.second + 1), {what.first, what.second + 1}});
    }
  }
  for (auto& s : sessions) s->stop();
  if (!wait_all(sessions, end + seconds(o.drain_s), [](LoadSession& s) { return s.done_locked(); })) {
    for (auto& s : sessions) s->cancel();
    wait_all(sessions, Clock::time_point::max(), [](LoadSession& s) { return s.done_locked(); });
  }
  Result r;
  for (auto& s : sessions) s->collect(r);
  r.measured_s = o.duration_s;
  // gRPC 1.51 can still touch a call's ClientContext on its own thread just
  // after OnDone (src/serve/client.cpp, Connection::retire): the sessions
  // are freed a moment later.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return r;
}

namespace {

/// One refused call: a new connection, a Hello with the given token, and
/// the status it ends with.
class Attempt final : public grpc::ClientBidiReactor<v1::ClientMessage, v1::ServerMessage> {
public:
  /// `shared`: the connection to use, else one of its own.
  Attempt(const Options& o, std::shared_ptr<grpc::Channel> shared, const v1::ClientMessage& hello,
          std::function<void(Attempt*)> done)
      : channel_(shared ? std::move(shared) : make_channel(o, true)),
        stub_(v1::EdgeController::NewStub(channel_)),
        hello_(hello),
        done_(std::move(done)) {
    context_.AddMetadata("authorization", "Bearer " + o.token);
    context_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    stub_->async()->Session(&context_, this);
    StartWrite(&hello_);
    StartRead(&in_);
    StartCall();
  }
  void OnReadDone(bool ok) override {
    if (ok) context_.TryCancel();  // accepted: not what this mode is for; end the call
  }
  void OnDone(const grpc::Status& status) override {
    status_ = status;
    done_(this);
  }
  grpc::Status status_;

private:
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::EdgeController::Stub> stub_;
  grpc::ClientContext context_;
  v1::ClientMessage hello_;
  v1::ServerMessage in_;
  std::function<void(Attempt*)> done_;
};

}  // namespace

Result run_attempts(const Config& config, const Options& o) {
  v1::ClientMessage hello;
  hello.mutable_hello()->set_protocol_version(serve::kProtocolVersion);
  hello.mutable_hello()->set_config_hash(serve::config_hash(config));
  hello.mutable_hello()->set_users(static_cast<std::uint32_t>(config.system.users));
  std::mutex mu;
  std::condition_variable cv;
  std::deque<Attempt*> finished;  // destroyed here, not in gRPC's callback,
  // and a second after their end (gRPC 1.51 may still touch a call's
  // context just after OnDone: src/serve/client.cpp, Connection::retire)
  std::deque<std::pair<Clock::time_point, std::unique_ptr<Attempt>>> retired;
  int in_flight = 0;
  Result r;
  const auto record = [&](Attempt* a) {
    std::lock_guard lock(mu);
    finished.push_back(a);
    cv.notify_all();
  };
  const auto reap = [&] {  // with mu held
    while (!finished.empty()) {
      Attempt* a = finished.front();
      finished.pop_front();
      --in_flight;
      ++r.attempts;
      if (a->status_.error_code() == grpc::StatusCode::UNAUTHENTICATED) {
        ++r.refused;
      } else {
        ++r.other;
        if (r.first_error.empty()) {
          r.first_error = std::string(serve::status_name(a->status_.error_code())) + ": " +
                          a->status_.error_message();
        }
      }
      retired.emplace_back(Clock::now(), a);
    }
    while (!retired.empty() && Clock::now() - retired.front().first > std::chrono::seconds(1)) {
      retired.pop_front();
    }
  };
  const auto shared = o.reuse_connection ? make_channel(o, true) : nullptr;
  const auto t0 = Clock::now();
  const auto end = t0 + seconds(o.duration_s);
  for (std::int64_t i = 0;; ++i) {
    const auto due = t0 + seconds(static_cast<double>(i) / o.attempt_rate_hz);
    if (due >= end) break;
    std::unique_lock lock(mu);
    reap();
    if (in_flight >= o.max_in_flight) {  // the server is slower than the rate: skip this one
      ++r.unsent;
      continue;
    }
    lock.unlock();
    wait_until(due, Clock::duration::zero());
    lock.lock();
    ++in_flight;
    lock.unlock();
    new Attempt(o, shared, hello, record);
  }
  std::unique_lock lock(mu);
  cv.wait_for(lock, std::chrono::seconds(10), [&] {
    reap();
    return in_flight == 0;
  });
  lock.unlock();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  r.measured_s = o.duration_s;
  return r;
}

}  // namespace dtec::serve_load
