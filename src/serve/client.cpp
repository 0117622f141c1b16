#include "client.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "dtec/serve/protocol.hpp"
#include "dtec/serve/server.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::serve {

const char* status_name(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK: return "OK";
    case grpc::StatusCode::CANCELLED: return "CANCELLED";
    case grpc::StatusCode::UNKNOWN: return "UNKNOWN";
    case grpc::StatusCode::INVALID_ARGUMENT: return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED: return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND: return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS: return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED: return "PERMISSION_DENIED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED: return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION: return "FAILED_PRECONDITION";
    case grpc::StatusCode::ABORTED: return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE: return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED: return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL: return "INTERNAL";
    case grpc::StatusCode::UNAVAILABLE: return "UNAVAILABLE";
    case grpc::StatusCode::DATA_LOSS: return "DATA_LOSS";
    case grpc::StatusCode::UNAUTHENTICATED: return "UNAUTHENTICATED";
    default: return "UNKNOWN";
  }
}

Stream::Stream(v1::EdgeController::Stub& stub, const std::string& token) {
  context_.AddMetadata("authorization", "Bearer " + token);
  stub.async()->Session(&context_, this);
  StartCall();
}

Stream::~Stream() { end(); }

void Stream::end() {
  std::unique_lock lock(mu_);
  if (!done_) {
    context_.TryCancel();
    cv_.wait(lock, [this] { return done_; });
  }
}

bool Stream::exchange(const v1::ClientMessage& out, v1::ServerMessage& in, double timeout_s) {
  std::unique_lock lock(mu_);
  if (done_) return false;
  out_ = out;
  in_ = &in;
  writing_ = reading_ = true;
  read_ok_ = false;
  StartWrite(&out_);
  StartRead(in_);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  const bool answered = cv_.wait_until(lock, until, [this] { return (!writing_ && !reading_) || done_; });
  if (!answered) {
    // No answer in time: the server is gone or stuck. The call ends here.
    context_.TryCancel();
    cv_.wait(lock, [this] { return done_; });
    return false;
  }
  if (!reading_ && !writing_ && read_ok_) return true;
  cv_.wait(lock, [this] { return done_; });  // the stream ended: wait for its status
  return false;
}

grpc::Status Stream::status() {
  std::lock_guard lock(mu_);
  return status_;
}

void Stream::OnWriteDone(bool) {
  std::lock_guard lock(mu_);
  writing_ = false;
  cv_.notify_all();
}

void Stream::OnReadDone(bool ok) {
  std::lock_guard lock(mu_);
  reading_ = false;
  read_ok_ = ok;
  cv_.notify_all();
}

void Stream::OnDone(const grpc::Status& status) {
  std::lock_guard lock(mu_);
  status_ = status;
  done_ = true;
  cv_.notify_all();
}

namespace {

std::string first_line(const std::filesystem::path& path, const char* flag) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", flag, e.what()));
  }
  const auto end = text.find_first_of("\r\n");
  std::string line = text.substr(0, end);
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
  if (line.empty()) throw InputError(fmt::format("{} {}: the first line is empty", flag, path.string()));
  return line;
}

}  // namespace

Connection::Connection(const Config& config, const HeadsetsOptions& options)
    : system_(config.system),
      options_(options),
      token_(first_line(options.token_file, "--token-file")),
      config_hash_(config_hash(config)),
      jitter_(std::random_device{}()) {  // spreads reconnects; not simulation randomness
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  if (!options.tls_ca.empty()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = read_file(options.tls_ca);
    if (!options.tls_cert.empty()) {
      ssl.pem_cert_chain = read_file(options.tls_cert);
      ssl.pem_private_key = read_file(options.tls_key);
    }
    credentials = grpc::SslCredentials(ssl);
  } else if (is_loopback(options.connect)) {
    credentials = grpc::experimental::LocalCredentials(LOCAL_TCP);
  } else {
    throw InputError(fmt::format(
        "--connect {}: not a loopback address, so TLS is required (--tls-ca)", options.connect));
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(1 << 20);
  if (!options.tls_server_name.empty()) args.SetSslTargetNameOverride(options.tls_server_name);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 10000);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 5000);
  // gRPC's own reconnect backoff (1 s growing to 120 s by default) would
  // fail every call fast in between: the backoff above is the one in charge.
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 50);
  args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, 50);
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 2000);
  channel_ = grpc::CreateCustomChannel(options.connect, credentials, args);
  stub_ = v1::EdgeController::NewStub(channel_);
}

void Connection::give_up_if_final(const grpc::Status& status, const v1::SlotReport* sent) const {
  // On an open stream RESOURCE_EXHAUSTED is gRPC's refusal of a message over
  // the server's limit (the session limit refuses only a Hello): the same
  // report sent again would be refused again.
  if (sent && status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
    throw InputError(fmt::format(
        "{}: RESOURCE_EXHAUSTED: {} (the report of slot {} takes {} bytes: serve with a larger "
        "--max-message-bytes, docs/serve.md)",
        options_.connect, status.error_message(), sent->slot(), sent->ByteSizeLong()));
  }
  switch (status.error_code()) {
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::NOT_FOUND:
      throw InputError(fmt::format("{}: {}: {}", options_.connect,
                                   status_name(status.error_code()), status.error_message()));
    default:
      return;
  }
}

void Connection::connect(std::int64_t slot) {
  const auto give_up_at = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(options_.retry_for_s);
  double backoff_s = 0.05;
  for (int attempt = 0;; ++attempt) {
    if (attempt > 0) {
      if (std::chrono::steady_clock::now() > give_up_at) {
        throw RunFailure(fmt::format("{}: no server for {} s (--retry-for)", options_.connect,
                                     options_.retry_for_s));
      }
      std::uniform_real_distribution<double> jitter(0.5, 1.5);
      std::this_thread::sleep_for(std::chrono::duration<double>(backoff_s * jitter(jitter_)));
      backoff_s = std::min(2 * backoff_s, 2.0);
    }
    stream_ = std::make_unique<Stream>(*stub_, token_);
    v1::Hello* hello = out_.mutable_hello();
    hello->set_protocol_version(kProtocolVersion);
    hello->set_config_hash(config_hash_);
    hello->set_users(static_cast<std::uint32_t>(system_.users));
    hello->set_session_id(session_id_);
    if (!stream_->exchange(out_, in_, options_.decision_timeout_s) || !in_.has_welcome()) {
      const grpc::Status status = stream_->status();
      // A server killed before the session's first checkpoint lost it; this
      // client still holds every report since slot 0, so a new session
      // given them again is the same session.
      if (status.error_code() == grpc::StatusCode::NOT_FOUND && !session_id_.empty() &&
          (log_.empty() || log_.front().slot() == 0)) {
        spdlog::info("event=session_lost session={} (opening it again from slot 0)", session_id_);
        session_id_.clear();
        retire();
        continue;
      }
      give_up_if_final(status);
      spdlog::info("event=reconnect attempt={} status={} message=\"{}\"", attempt + 1,
                   status_name(status.error_code()), status.error_message());
      retire();
      continue;
    }
    const v1::Welcome& w = in_.welcome();
    session_id_ = w.session_id();
    explores_ = w.explores();
    const std::int64_t next = w.next_slot();
    if (next == slot + 1 && w.has_last_decision()) {  // the server had decided it already
      pending_ = w.last_decision();
      return;
    }
    if (next == slot) return;  // nothing lost
    if (next > slot + 1 || log_.empty() || next < log_.front().slot()) {
      throw RunFailure(fmt::format("session {}: the server continues from slot {}, this client "
                                   "is at slot {} and keeps its reports from slot {}",
                                   session_id_, next, slot,
                                   log_.empty() ? slot : log_.front().slot()));
    }
    // The server restarted from a checkpoint: send again what it lost. The
    // same reports give the same decisions, already executed here.
    bool replayed = true;
    for (const v1::SlotReport& r : log_) {
      if (r.slot() < next || r.slot() >= slot) continue;
      *out_.mutable_report() = r;
      if (!stream_->exchange(out_, in_, options_.decision_timeout_s) || !in_.has_decision()) {
        replayed = false;
        break;
      }
    }
    if (replayed) return;
    give_up_if_final(stream_->status(), &out_.report());
    retire();
  }
}

void Connection::retire() {
  // gRPC 1.51 can still finish an operation's bookkeeping on its own thread
  // after OnDone returned (AddressSanitizer caught it reading the call's
  // ClientContext): an ended stream is kept a while before it is freed.
  const auto now = std::chrono::steady_clock::now();
  while (!retired_.empty() && now - retired_.front().first > std::chrono::seconds(10)) {
    retired_.pop_front();
  }
  if (stream_) retired_.emplace_back(now, std::move(stream_));
}

Connection::~Connection() {
  // retire()'s rule at the end too: freed at once, a stream that has just
  // ended is freed under gRPC's own thread, which may still be finishing
  // it (a run that gave up after a server's restart failed in free() here,
  // inside the call's arena).
  retire();
  if (retired_.empty()) return;  // every one ended over 10 s ago
  for (auto& r : retired_) r.second->end();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

void Connection::open() {
  if (!stream_) connect(0);
}

void Connection::decide(const v1::SlotReport& report, model::Allocation& out,
                        model::Allocation& greedy, bool* has_greedy, policy::RoundStats& stats) {
  const std::int64_t slot = report.slot();
  log_.push_back(report);
  v1::Decision decision;
  for (;;) {
    if (!stream_) connect(slot);
    if (pending_) {
      decision = std::move(*pending_);
      pending_.reset();
      break;
    }
    *out_.mutable_report() = report;
    if (stream_->exchange(out_, in_, options_.decision_timeout_s) && in_.has_decision()) {
      decision = in_.decision();
      break;
    }
    give_up_if_final(stream_->status(), &report);
    spdlog::info("event=server_lost slot={} status={}", slot,
                 status_name(stream_->status().error_code()));
    retire();
  }
  if (auto e = decode_decision(decision, system_, slot, out, greedy, has_greedy, stats)) {
    throw RunFailure(fmt::format("{}: the server's decision: {}", options_.connect, e->text()));
  }
  while (!log_.empty() && log_.front().slot() < decision.durable_slot()) log_.pop_front();
}

}  // namespace dtec::serve
