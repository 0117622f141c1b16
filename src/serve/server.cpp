#include "dtec/serve/server.hpp"

#include <absl/synchronization/mutex.h>
#include <fmt/format.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/auth_metadata_processor.h>
#include <grpcpp/security/server_credentials.h>
#include <spdlog/spdlog.h>

#include <condition_variable>
#include <optional>
#include <random>
#include <string_view>

#include "dtec/serve/metrics.hpp"
#include "dtec/serve/status_http.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/dir_lock.hpp"
#include "dtec/util/error.hpp"
#include "dtec/v1/edge.grpc.pb.h"

namespace dtec::serve {
namespace {

constexpr std::string_view kBearer = "Bearer ";

/// The token of an `authorization: Bearer TOKEN` value, or nothing.
std::optional<std::string_view> bearer_token(std::string_view authorization) {
  if (!authorization.starts_with(kBearer)) return std::nullopt;
  return authorization.substr(kBearer.size());
}

/// Checks `authorization: Bearer TOKEN` before any handler runs: a call
/// without a known token is UNAUTHENTICATED and never reaches the service,
/// so no session state exists for it. It names no tenant: the AuthContext it
/// is given is the connection's, shared by every call on that connection
/// (grpc/grpc#28809), so a property added here would stay for the next
/// calls, those of other tenants included. The reactor looks the tenant up
/// from its own call's token (Server::Reactor::call_tenant).
class TokenAuth final : public grpc::AuthMetadataProcessor {
public:
  TokenAuth(const TokenTable& tokens, Metrics& metrics) : tokens_(tokens), metrics_(metrics) {}
  bool IsBlocking() const override { return false; }  // an in-memory lookup
  grpc::Status Process(const InputMetadata& metadata, grpc::AuthContext* /*context*/,
                       OutputMetadata* /*consumed*/, OutputMetadata* /*response*/) override {
    const auto it = metadata.find("authorization");
    if (it == metadata.end()) return refuse("no bearer token (metadata 'authorization')");
    const auto token = bearer_token(std::string_view(it->second.data(), it->second.size()));
    if (!token) return refuse("the authorization is not 'Bearer TOKEN'");
    if (!tokens_.tenant_of(*token)) return refuse("unknown token");
    return grpc::Status::OK;
  }

private:
  grpc::Status refuse(const char* why) {
    metrics_.auth_failure();
    return {grpc::StatusCode::UNAUTHENTICATED, why};
  }
  const TokenTable& tokens_;
  Metrics& metrics_;
};

std::string new_session_id() {
  std::random_device rd;  // identifiers, not simulation randomness
  return fmt::format("{:08x}{:08x}{:08x}{:08x}", rd(), rd(), rd(), rd());
}

std::string read_pem(const std::filesystem::path& path, const char* flag) {
  try {
    return read_file(path);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", flag, e.what()));
  }
}

}  // namespace

bool is_loopback(const std::string& listen) {
  const auto colon = listen.rfind(':');
  const std::string host = colon == std::string::npos ? listen : listen.substr(0, colon);
  return host == "localhost" || host == "[::1]" || host == "::1" || host.starts_with("127.");
}

/// What the reactors share: the configuration, the sessions and the health.
struct Server::Core {
  Config config;
  const registry::Registry& table;
  ServerOptions options;
  std::string config_hash;
  Metrics& metrics;
  TokenTable tokens;
  std::unique_ptr<DirLock> lock;
  std::mutex mu;
  CheckpointWriter checkpoint_writer;  ///< before the sessions: destroyed after them
  std::map<std::string, std::unique_ptr<Session>> sessions;
  std::atomic<bool> draining{false};
  std::mutex wait_mu;
  std::condition_variable wait_cv;
  bool stopped = false;

  Core(const Config& c, const registry::Registry& t, ServerOptions o, Metrics& m)
      : config(c),
        table(t),
        options(std::move(o)),
        config_hash(serve::config_hash(c)),
        metrics(m),
        tokens(options.tokens) {}

  std::filesystem::path checkpoint_path(const std::string& id) const {
    return options.state_dir / "sessions" / (id + ".ckpt");
  }
  auto decision_hook() {
    return [this](double latency_s, bool fallback) { metrics.record_decision(latency_s, fallback); };
  }
  auto checkpoint_hook() {
    return [this] { metrics.checkpoint_written(std::chrono::system_clock::now()); };
  }
};

/// One stream: the handshake, then reports in and decisions out, strictly
/// alternating (a report is read only after the previous decision went out).
class Server::Reactor final
    : public grpc::ServerBidiReactor<v1::ClientMessage, v1::ServerMessage>,
      public DecisionSink {
public:
  Reactor(Core& core, grpc::CallbackServerContext* context) : core_(core), context_(context) {
    StartRead(&in_);
  }

  void send(const v1::Decision& decision) override {
    std::lock_guard lock(mu_);
    if (finished_) return;
    *out_.mutable_decision() = decision;
    StartWrite(&out_);
  }

  /// Another stream resumed this session (called with the session's lock
  /// held: this reactor cannot reach OnDone meanwhile).
  void replaced() override {
    finish({grpc::StatusCode::ABORTED, "the session was resumed on another stream"});
  }

  void OnReadDone(bool ok) override {
    if (!ok) {  // the client closed its side, or the stream broke
      finish(grpc::Status::OK);
      return;
    }
    if (in_.has_hello()) {
      if (session_) return invalid("hello: only the first message of a stream is a Hello");
      return hello(in_.hello());
    }
    if (!in_.has_report()) return invalid("body: neither a Hello nor a SlotReport");
    if (!session_) return invalid("report: the first message of a stream must be a Hello");
    if (auto e = session_->deliver(in_.report(), this)) return invalid(e->text());
    // The decision comes from the session's thread through send().
  }

  void OnWriteDone(bool ok) override {
    if (!ok) {
      finish({grpc::StatusCode::CANCELLED, "the client went away"});
      return;
    }
    std::lock_guard lock(mu_);
    if (!finished_) StartRead(&in_);
  }

  void OnCancel() override { finish({grpc::StatusCode::CANCELLED, "cancelled"}); }

  void OnDone() override {
    if (session_) {
      session_->detach(this);
      spdlog::info("event=stream_closed session={}", session_->id());
    }
    delete this;
  }

private:
  void hello(const v1::Hello& h) {
    const auto found = call_tenant();
    if (!found) {  // the token was removed by a reload since TokenAuth checked it
      core_.metrics.auth_failure();
      return finish({grpc::StatusCode::UNAUTHENTICATED, "unknown token"});
    }
    const std::string& tenant = *found;
    if (core_.draining) {
      return finish({grpc::StatusCode::UNAVAILABLE, "the server is shutting down"});
    }
    if (auto problem = handshake_problem(h, core_.config_hash, core_.config.system.users)) {
      core_.metrics.refused(RefusalReason::failed_precondition);
      return finish({grpc::StatusCode::FAILED_PRECONDITION, *problem});
    }
    Session* session = nullptr;
    {
      std::lock_guard lock(core_.mu);
      if (h.session_id().empty()) {
        if (static_cast<int>(core_.sessions.size()) >= core_.options.max_sessions) {
          core_.metrics.refused(RefusalReason::resource_exhausted);
          return finish({grpc::StatusCode::RESOURCE_EXHAUSTED,
                         fmt::format("the server holds its maximum of {} sessions (--max-sessions)",
                                     core_.options.max_sessions)});
        }
        const std::string id = new_session_id();
        auto s = std::make_unique<Session>(core_.config, core_.table, core_.options.session, id,
                                           tenant, core_.checkpoint_path(id),
                                           core_.checkpoint_writer, core_.decision_hook(),
                                           core_.checkpoint_hook());
        session = s.get();
        core_.sessions.emplace(id, std::move(s));
        core_.metrics.session_opened();
        spdlog::info("event=session_opened session={} tenant={}", id, tenant);
      } else {
        const auto it = core_.sessions.find(h.session_id());
        if (it == core_.sessions.end()) {
          return finish({grpc::StatusCode::NOT_FOUND,
                         fmt::format("session_id: no session '{}'", h.session_id())});
        }
        if (it->second->tenant() != tenant) {
          core_.metrics.refused(RefusalReason::permission_denied);
          spdlog::warn("event=permission_denied session={} tenant={}", h.session_id(), tenant);
          return finish({grpc::StatusCode::PERMISSION_DENIED,
                         fmt::format("session_id: session '{}' is not tenant '{}''s",
                                     h.session_id(), tenant)});
        }
        session = it->second.get();
      }
    }
    v1::ServerMessage welcome;
    try {
      session->attach(this, *welcome.mutable_welcome());
    } catch (const SessionStopped&) {
      return finish({grpc::StatusCode::UNAVAILABLE, "the session has stopped"});
    }
    session_ = session;
    spdlog::info("event=stream_attached session={} next_slot={}", session->id(),
                 welcome.welcome().next_slot());
    std::lock_guard lock(mu_);
    if (finished_) return;
    out_ = std::move(welcome);
    StartWrite(&out_);
  }

  /// The tenant of this call's bearer token (TokenAuth let only known
  /// tokens through).
  std::optional<std::string> call_tenant() const {
    const auto& metadata = context_->client_metadata();
    const auto it = metadata.find("authorization");
    if (it == metadata.end()) return std::nullopt;
    const auto token = bearer_token(std::string_view(it->second.data(), it->second.size()));
    if (!token) return std::nullopt;
    return core_.tokens.tenant_of(*token);
  }

  void invalid(const std::string& message) {
    core_.metrics.invalid_message();
    spdlog::warn("event=invalid_message session={} message=\"{}\"",
                 session_ ? session_->id() : std::string("-"), message);
    finish({grpc::StatusCode::INVALID_ARGUMENT, message});
  }

  void finish(const grpc::Status& status) {
    std::lock_guard lock(mu_);
    if (finished_) return;
    finished_ = true;
    Finish(status);
  }

  Core& core_;
  grpc::CallbackServerContext* context_;
  Session* session_ = nullptr;  // owned by the core; lives until the server stops
  v1::ClientMessage in_;
  v1::ServerMessage out_;
  std::mutex mu_;
  bool finished_ = false;
};

namespace {

class EdgeService final : public v1::EdgeController::CallbackService {
public:
  explicit EdgeService(Server::Core& core) : core_(core) {}
  grpc::ServerBidiReactor<v1::ClientMessage, v1::ServerMessage>* Session(
      grpc::CallbackServerContext* context) override {
    return new Server::Reactor(core_, context);
  }

private:
  Server::Core& core_;
};

}  // namespace

Server::Server(const Config& config, const registry::Registry& table, ServerOptions options)
    : metrics_(std::make_unique<Metrics>()) {
  core_ = std::make_unique<Core>(config, table, std::move(options), *metrics_);
  Core& c = *core_;
  Session::check_algorithm(c.table, c.options.session.algorithm);  // before anything starts
  metrics_->set_learner_lag_source([&c] {
    std::lock_guard lock(c.mu);
    double lag = 0;
    for (const auto& [id, s] : c.sessions) lag = std::max(lag, s->learner_lag_rounds());
    return lag;
  });
  const auto sessions_dir = c.options.state_dir / "sessions";
  std::error_code ec;
  std::filesystem::create_directories(sessions_dir, ec);
  require_writable_dir(c.options.state_dir, "--state");
  c.lock = std::make_unique<DirLock>(c.options.state_dir, "--state directory");
  if (!c.options.metrics_listen.empty()) {
    status_ = std::make_unique<StatusServer>(*metrics_, c.options.metrics_listen);
  }
  // The state first: the health service says SERVING only once it is loaded.
  // A checkpoint is renamed into place only once whole (experiment/checkpoint.hpp),
  // so a temporary left by a write the server was killed in is never read: removed.
  int stale = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sessions_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && name.find(".tmp.") != std::string::npos) {
      std::filesystem::remove(entry.path(), ec);
      ++stale;
    }
  }
  if (stale > 0) spdlog::info("event=stale_temporaries_removed count={}", stale);
  for (const auto& entry : std::filesystem::directory_iterator(sessions_dir)) {
    if (entry.path().extension() != ".ckpt") continue;
    auto s = Session::restore(c.config, c.table, c.options.session, entry.path(),
                              c.checkpoint_writer, c.decision_hook(), c.checkpoint_hook());
    spdlog::info("event=session_restored session={} tenant={}", s->id(), s->tenant());
    c.sessions.emplace(s->id(), std::move(s));
    metrics_->session_opened();
  }

  std::shared_ptr<grpc::ServerCredentials> credentials;
  const bool tls = !c.options.tls_cert.empty() || !c.options.tls_key.empty();
  if (tls) {
    if (c.options.tls_cert.empty() || c.options.tls_key.empty()) {
      throw InputError("--tls-cert and --tls-key: give both");
    }
    grpc::SslServerCredentialsOptions ssl(
        c.options.client_ca.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                    : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
    ssl.pem_key_cert_pairs.push_back(
        {read_pem(c.options.tls_key, "--tls-key"), read_pem(c.options.tls_cert, "--tls-cert")});
    if (!c.options.client_ca.empty()) {
      ssl.pem_root_certs = read_pem(c.options.client_ca, "--client-ca");
    }
    credentials = grpc::SslServerCredentials(ssl);
  } else if (!c.options.client_ca.empty()) {
    throw InputError("--client-ca: mutual TLS needs --tls-cert and --tls-key");
  } else if (is_loopback(c.options.listen)) {
    credentials = grpc::experimental::LocalServerCredentials(LOCAL_TCP);
  } else {
    throw InputError(fmt::format("--listen {}: not a loopback address, so TLS is required "
                                 "(--tls-cert, --tls-key)",
                                 c.options.listen));
  }
  credentials->SetAuthMetadataProcessor(std::make_shared<TokenAuth>(c.tokens, *metrics_));

  // gRPC's mutexes are abseil's, and Debian's abseil tracks every lock's
  // order for deadlock reports (its debug default): about 2% of the
  // server's CPU under load, 2.5% under a flood of refused connections.
  absl::SetMutexDeadlockDetectionMode(absl::OnDeadlockCycle::kIgnore);
  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  builder.AddListeningPort(c.options.listen, credentials, &port_);
  builder.SetMaxReceiveMessageSize(c.options.max_message_bytes);
  builder.SetMaxSendMessageSize(c.options.max_message_bytes);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, c.options.keepalive_time_ms);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, c.options.keepalive_timeout_ms);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 1000);
  service_ = std::make_unique<EdgeService>(c);
  builder.RegisterService(service_.get());
  server_ = builder.BuildAndStart();
  if (!server_ || port_ == 0) {
    throw InputError(fmt::format("--listen {}: cannot listen there (in use, or not an address "
                                 "of this machine)",
                                 c.options.listen));
  }
  server_->GetHealthCheckService()->SetServingStatus(true);
  if (status_) status_->set_ready(true);
  spdlog::info("event=serving listen={} port={} algorithm={} config_hash={} sessions={}",
               c.options.listen, port_, c.options.session.algorithm, c.config_hash,
               c.sessions.size());
}

Server::~Server() { shutdown(); }

int Server::metrics_port() const { return status_ ? status_->port() : 0; }

void Server::wait() {
  std::unique_lock lock(core_->wait_mu);
  core_->wait_cv.wait(lock, [this] { return core_->stopped; });
}

void Server::shutdown() {
  std::lock_guard guard(shutdown_mu_);
  if (shut_down_) return;
  shut_down_ = true;
  Core& c = *core_;
  c.draining = true;
  if (status_) status_->set_draining(true);
  if (server_) {
    server_->GetHealthCheckService()->SetServingStatus(false);
    // Streams in flight get a moment to finish their slot, then are cancelled.
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  }
  if (server_) server_->Wait();  // every stream has ended: no reactor refers to a session
  {
    std::lock_guard lock(c.mu);
    for (std::size_t i = 0; i < c.sessions.size(); ++i) metrics_->session_closed();
    c.sessions.clear();  // each writes its final checkpoint if it waits for a report
  }
  spdlog::info("event=stopped");
  {
    std::lock_guard lock(c.wait_mu);
    c.stopped = true;
  }
  c.wait_cv.notify_all();
}

void Server::reload_tokens() {
  try {
    core_->tokens.reload();
    spdlog::info("event=tokens_reloaded file={}", core_->tokens.path().string());
  } catch (const std::exception& e) {
    spdlog::error("event=tokens_reload_failed error=\"{}\" (the old tokens stay)", e.what());
  }
}

}  // namespace dtec::serve
