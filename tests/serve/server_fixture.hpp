#pragma once
// In-process tests of dtec::serve::Server over real sockets on 127.0.0.1:
// a server on a free port, a temporary state directory and tokens file, and
// a raw gRPC client on the sync API whose every call has a deadline, so
// that no test can hang on a server that does not answer.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "../support/temp_dir.hpp"
#include "dtec/config/config.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/metrics.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/serve/server.hpp"
#include "dtec/v1/edge.grpc.pb.h"
#include "exposition.hpp"

namespace dtec::serve::test {

inline constexpr char kTokenA[] = "token-of-tenant-a-0123456789";
inline constexpr char kTokenB[] = "token-of-tenant-b-0123456789";
/// The longest any one call may take: far beyond what a healthy call needs.
inline constexpr int kCallDeadlineS = 60;

inline const Config& paper_config() {
  static const Config config = load_config(DTEC_SOURCE_DIR "/configs/paper.toml");
  return config;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

/// Options of a server on a free loopback port, state and tokens under
/// `dir`, a controller that needs no solver, and a deadline no machine
/// misses (a fallback would make decisions depend on timing).
inline ServerOptions loopback_options(const dtec::test::TempDir& dir,
                                      const std::string& algorithm = "avg2k") {
  ServerOptions o;
  o.listen = "127.0.0.1:0";
  o.state_dir = dir / "state";
  o.tokens = dir / "tokens";
  o.session.algorithm = algorithm;
  o.session.decision_deadline_s = 3600;
  o.session.checkpoint_interval_s = 3600;
  return o;
}

/// Writes the tokens file of tenants a and b.
inline void write_tokens(const std::filesystem::path& path) {
  write_text(path, std::string("# test tenants\ntenant-a ") + kTokenA + "\ntenant-b " + kTokenB +
                       "\n");
}

inline std::shared_ptr<grpc::Channel> local_channel(int port) {
  return grpc::CreateChannel("127.0.0.1:" + std::to_string(port),
                             grpc::experimental::LocalCredentials(LOCAL_TCP));
}

/// One Session call; reads and writes block at most until its deadline.
class Call {
public:
  Call(v1::EdgeController::Stub& stub, const std::string& token, int deadline_s = kCallDeadlineS) {
    if (!token.empty()) context_.AddMetadata("authorization", "Bearer " + token);
    context_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(deadline_s));
    stream_ = stub.Session(&context_);
  }
  ~Call() {
    if (!finished_) {
      context_.TryCancel();
      stream_->Finish();
    }
  }
  Call(const Call&) = delete;
  Call& operator=(const Call&) = delete;

  bool write(const v1::ClientMessage& m) { return stream_->Write(m); }
  std::optional<v1::ServerMessage> read() {
    v1::ServerMessage m;
    if (!stream_->Read(&m)) return std::nullopt;
    return m;
  }
  /// Writes `m` and reads one answer; nothing when the stream ended (a
  /// failed write means it did: the read then returns at once).
  std::optional<v1::ServerMessage> exchange(const v1::ClientMessage& m) {
    write(m);
    return read();
  }
  /// Closes this side and returns the call's status: OK for a stream the
  /// client ended, else the server's (or the transport's) refusal.
  grpc::Status finish() {
    if (finished_) return status_;
    finished_ = true;
    stream_->WritesDone();
    status_ = stream_->Finish();
    return status_;
  }

private:
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::ClientMessage, v1::ServerMessage>> stream_;
  bool finished_ = false;
  grpc::Status status_;
};

inline v1::ClientMessage hello(const Config& config, const std::string& session_id = "") {
  v1::ClientMessage m;
  v1::Hello* h = m.mutable_hello();
  h->set_protocol_version(kProtocolVersion);
  h->set_config_hash(config_hash(config));
  h->set_users(static_cast<std::uint32_t>(config.system.users));
  h->set_session_id(session_id);
  return m;
}

/// User k's tiles in `slot`: a few HD and UHD, the rest SD, summing to N.
inline gaze::TileCounts tiles_of(std::int64_t slot, int k, int tiles) {
  const int uhd = 1 + static_cast<int>((slot + k) % 3);
  const int hd = 2 + static_cast<int>((slot * 7 + k) % 4);
  return {static_cast<std::uint16_t>(tiles - hd - uhd), static_cast<std::uint16_t>(hd),
          static_cast<std::uint16_t>(uhd)};
}

/// A valid report of `slot`, built as the headsets emulator builds its
/// reports (SlotReport, then encode_report): the round's attention at a
/// round's first slot, the previous slot's feedback from slot 1 on. The
/// same slot always gives the same report.
inline v1::SlotReport valid_report(const Config& config, std::int64_t slot) {
  const SessionShape shape(config);
  SlotReport r(shape);
  r.slot = slot;
  if (slot % shape.slots_per_round == 0) {
    r.round_attention.resize(static_cast<std::size_t>(shape.slots_per_round * shape.users));
    for (std::size_t i = 0; i < r.round_attention.size(); ++i) {
      r.round_attention[i] = tiles_of(slot + static_cast<std::int64_t>(i) / shape.users,
                                      static_cast<int>(i) % shape.users, shape.tiles);
    }
  }
  r.has_feedback = slot > 0;
  if (slot > 0) {
    for (int k = 0; k < shape.users; ++k) {
      r.shown[k] = tiles_of(slot - 1, k, shape.tiles);
      r.measured[k] = {true, 0.004 + 0.001 * k, 2e7 + 1e6 * static_cast<double>((slot + k) % 5)};
      r.feedback.channel_gain[k] = 0.6 + 0.1 * static_cast<double>((slot + k) % 5);
      r.feedback.rate_bias_fraction[k] = 0.05;
      r.feedback.cpu_bias_fraction[k] = 0.1;
    }
  }
  v1::SlotReport out;
  encode_report(r, out);
  return out;
}

inline v1::ClientMessage report_message(const v1::SlotReport& report) {
  v1::ClientMessage m;
  *m.mutable_report() = report;
  return m;
}

/// A stream with its session open: `welcome` set, or `status` the refusal.
struct Opened {
  std::unique_ptr<Call> call;
  std::optional<v1::Welcome> welcome;
  grpc::Status status;
};

/// Opens (or, with `session_id`, resumes) a session.
inline Opened open_session(v1::EdgeController::Stub& stub, const std::string& token,
                           const Config& config, const std::string& session_id = "") {
  Opened o;
  o.call = std::make_unique<Call>(stub, token);
  const auto m = o.call->exchange(hello(config, session_id));
  if (m && m->has_welcome()) {
    o.welcome = m->welcome();
    return o;
  }
  o.status = o.call->finish();
  if (m) ADD_FAILURE() << "the answer to a Hello is not a Welcome: " << m->DebugString();
  return o;
}

/// Sends the valid report of `slot`; the decision, or nothing.
inline std::optional<v1::Decision> decide(Call& call, const Config& config, std::int64_t slot) {
  const auto m = call.exchange(report_message(valid_report(config, slot)));
  if (!m || !m->has_decision()) return std::nullopt;
  return m->decision();
}

/// Decides slots [from, to) on `call`; true if each got its own decision.
inline bool decide_slots(Call& call, const Config& config, std::int64_t from, std::int64_t to,
                         v1::Decision* last = nullptr) {
  for (std::int64_t s = from; s < to; ++s) {
    const auto d = decide(call, config, s);
    if (!d || d->slot() != s || d->users_size() != config.system.users) return false;
    if (last) *last = *d;
  }
  return true;
}

/// A sample of the server's metrics (-1 if absent).
inline long long metric(Server& server, const std::string& series) {
  return sample_count(server.metrics().render(), series);
}

/// A server of tenants a and b on a free loopback port, with its client.
class ServerTest : public ::testing::Test {
protected:
  void SetUp() override { write_tokens(dir_ / "tokens"); }

  /// Starts the server (options from loopback_options, then `edit`).
  template <class Edit>
  void start(Edit edit) {
    ServerOptions o = loopback_options(dir_, algorithm_);
    edit(o);
    server_ = std::make_unique<Server>(config(), registry::builtin(), o);
    channel_ = local_channel(server_->port());
    stub_ = v1::EdgeController::NewStub(channel_);
  }
  void start() {
    start([](ServerOptions&) {});
  }
  const Config& config() const { return paper_config(); }
  Server& server() { return *server_; }
  v1::EdgeController::Stub& stub() { return *stub_; }

  dtec::test::TempDir dir_{"dtec-serve"};
  std::string algorithm_ = "avg2k";
  std::unique_ptr<Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::EdgeController::Stub> stub_;
};

}  // namespace dtec::serve::test
