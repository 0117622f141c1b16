#pragma once
/// The service's status endpoints over plain HTTP on a side port, for
/// Prometheus and for liveness and readiness probes (docs/serve.md
/// "Metrics and health"):
///   GET /metrics  Metrics::render(), text exposition format 0.0.4
///   GET /healthz  200 "ok" while the process and this server run
///   GET /readyz   200 "ready" once set_ready(true) and until draining,
///                 503 "not ready" / "draining" otherwise
/// cpp-httplib stays out of this header, so that the code which starts the
/// server does not compile httplib's header or see its OpenSSL settings.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "dtec/serve/metrics.hpp"

namespace dtec::serve {

/// A "HOST:PORT" address to listen on: an IPv4 address, a host name or a
/// bracketed IPv6 address ("[::1]:9464"); port 0 asks for a free one.
struct ListenAddress {
  std::string host;  ///< without brackets
  std::uint16_t port = 0;
};

/// Parses "HOST:PORT"; a malformed address is an InputError that quotes it
/// and shows the expected form.
ListenAddress parse_listen_address(std::string_view address);

/// `host:port`, brackets around an IPv6 host.
std::string format_listen_address(const ListenAddress& address);

class StatusServer {
public:
  /// Binds `address` and serves on a thread of its own; returns once it
  /// accepts connections. `metrics` must outlive the server. A malformed
  /// address, a host that does not resolve and an address that cannot be
  /// bound (the port is in use, the host is not local) are InputErrors
  /// naming the address.
  StatusServer(const Metrics& metrics, std::string_view address);
  ~StatusServer();  ///< stop()

  StatusServer(const StatusServer&) = delete;
  StatusServer& operator=(const StatusServer&) = delete;

  /// Stops accepting, lets the requests in flight finish, joins the
  /// thread. Idempotent.
  void stop() noexcept;

  /// The bound port: the one asked for, or the free one picked for 0.
  std::uint16_t port() const noexcept;
  /// The address bound, with that port ("127.0.0.1:41233").
  std::string address() const;

  /// Set by the service once its state is loaded.
  void set_ready(bool ready) noexcept;
  /// Set when the service starts draining: /readyz answers 503 from then
  /// on, so that a load balancer stops sending new sessions.
  void set_draining(bool draining) noexcept;
  /// What /readyz answers 200 to: ready and not draining.
  bool ready() const noexcept;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtec::serve
