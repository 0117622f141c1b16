#pragma once
// The client side of the protocol (private to src/serve): one stream with
// timed exchanges, and a connection that survives the server's restarts.
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>

#include "dtec/config/config.hpp"
#include "dtec/model/system.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/serve/headsets.hpp"
#include "dtec/v1/edge.grpc.pb.h"

namespace dtec::serve {

/// "UNAUTHENTICATED" for grpc::StatusCode::UNAUTHENTICATED, and so on.
const char* status_name(grpc::StatusCode code);

/// One Session stream on the callback API: each exchange sends one
/// message and waits, at most a timeout, for one back.
class Stream final : public grpc::ClientBidiReactor<v1::ClientMessage, v1::ServerMessage> {
public:
  Stream(v1::EdgeController::Stub& stub, const std::string& token);
  /// Cancels the call if it is still open and waits for its end.
  ~Stream() override;
  /// The same, without freeing the call (Connection::retire says why).
  void end();
  /// Sends `out`, then waits for one message into `in`. False when the
  /// stream ended (status() says why) or no answer came within `timeout_s`
  /// (the call is then cancelled).
  bool exchange(const v1::ClientMessage& out, v1::ServerMessage& in, double timeout_s);
  /// The call's final status (valid once an exchange returned false).
  grpc::Status status();

  void OnWriteDone(bool ok) override;
  void OnReadDone(bool ok) override;
  void OnDone(const grpc::Status& status) override;

private:
  grpc::ClientContext context_;
  v1::ClientMessage out_;
  v1::ServerMessage* in_ = nullptr;
  std::mutex mu_;
  std::condition_variable cv_;
  bool writing_ = false, reading_ = false, read_ok_ = false, done_ = false;
  grpc::Status status_;
};

/// A session that survives the server's restarts (headsets.hpp).
class Connection {
public:
  Connection(const Config& config, const HeadsetsOptions& options);
  /// Ends every stream, and frees them only a while after their ends.
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  /// Opens the session (before the first report: the Welcome says whether
  /// the controller explores).
  void open();
  /// The server's decision for `report` (slot report.slot()), checked:
  /// the allocation to execute, the greedy one where the controller
  /// explored (*has_greedy) and, at a round's first slot, the last round's
  /// learning statistics.
  void decide(const v1::SlotReport& report, model::Allocation& out, model::Allocation& greedy,
              bool* has_greedy, policy::RoundStats& stats);
  const std::string& session_id() const { return session_id_; }
  bool explores() const { return explores_; }

private:
  /// (Re)connects and resumes until the server can take report `slot`, or
  /// until `pending_` holds its decision.
  void connect(std::int64_t slot);
  /// Ends stream_, keeping it alive a while (client.cpp says why).
  void retire();
  /// Throws the InputError of a refusal that retrying cannot change; with
  /// `sent`, the report whose exchange ended with `status`.
  void give_up_if_final(const grpc::Status& status, const v1::SlotReport* sent = nullptr) const;

  SystemConfig system_;
  HeadsetsOptions options_;
  std::string token_, config_hash_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::EdgeController::Stub> stub_;
  std::unique_ptr<Stream> stream_;
  std::deque<std::pair<std::chrono::steady_clock::time_point, std::unique_ptr<Stream>>> retired_;
  std::string session_id_;
  std::deque<v1::SlotReport> log_;  ///< reports from the server's durable slot on
  std::optional<v1::Decision> pending_;
  bool explores_ = false;
  v1::ClientMessage out_;
  v1::ServerMessage in_;
  std::mt19937_64 jitter_;
};

}  // namespace dtec::serve
