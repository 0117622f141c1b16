#pragma once
/// `dtec serve` (docs/serve.md): the gRPC service EdgeController of
/// proto/dtec/v1/edge.proto on the callback API, with its sessions
/// (serve/session.hpp), bearer-token authentication (serve/tokens.hpp),
/// TLS or local credentials, limits, grpc.health.v1 and the side port's
/// metrics and health (serve/metrics.hpp, serve/status_http.hpp).
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "dtec/config/config.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/session.hpp"
#include "dtec/serve/tokens.hpp"

namespace grpc {
class Server;
class Service;
}  // namespace grpc

namespace dtec::serve {

class Metrics;
class StatusServer;

struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  ///< host:port; port 0 picks a free one
  std::filesystem::path state_dir;         ///< sessions' checkpoints
  std::filesystem::path tokens;            ///< `tenant token` lines
  std::filesystem::path tls_cert, tls_key, client_ca;  ///< PEM files; client_ca: mTLS
  std::string metrics_listen;              ///< host:port of /metrics, /healthz, /readyz; "" none
  int max_sessions = 256;
  int max_message_bytes = 64 * 1024;
  int keepalive_time_ms = 10000;    ///< a ping after this long without traffic
  int keepalive_timeout_ms = 5000;  ///< a peer that does not answer it is dropped
  SessionOptions session;
};

/// Whether `host:port` names the loopback interface (127.0.0.0/8, ::1,
/// localhost): there local credentials replace TLS.
bool is_loopback(const std::string& listen);

class Server {
public:
  /// Loads every session checkpoint in state_dir/sessions, then listens.
  /// InputError for a bad option (a file that cannot be read, TLS missing
  /// off loopback, an address in use) or a checkpoint that is not this
  /// configuration's; the state is loaded before the health service says
  /// SERVING.
  Server(const Config& config, const registry::Registry& table, ServerOptions options);
  /// Drains (NOT_SERVING, no new sessions, final checkpoints) and stops.
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// The port the gRPC server listens on (the one picked for port 0).
  int port() const { return port_; }
  /// The side port's (0 without one).
  int metrics_port() const;
  /// Blocks until shutdown() is called (from another thread or a signal).
  void wait();
  /// Drain: NOT_SERVING, new sessions refused, every waiting session's
  /// final checkpoint, then the gRPC server stops. Idempotent.
  void shutdown();
  /// SIGHUP: reads the tokens file again (a bad file keeps the old tokens).
  void reload_tokens();

  Metrics& metrics() { return *metrics_; }

  // For the service's reactors.
  class Reactor;
  struct Core;

private:
  std::unique_ptr<Core> core_;
  std::unique_ptr<Metrics> metrics_;
  std::unique_ptr<StatusServer> status_;
  std::unique_ptr<grpc::Service> service_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  std::mutex shutdown_mu_;
  bool shut_down_ = false;
};

}  // namespace dtec::serve
