#include "dtec/serve/status_http.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>

#include <httplib.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "dtec/util/error.hpp"

namespace dtec::serve {
namespace {

[[noreturn]] void bad_address(std::string_view address, std::string_view why) {
  throw InputError("status address '" + std::string(address) + "': " + std::string(why) +
                   "; expected HOST:PORT, e.g. 127.0.0.1:9464 or [::1]:9464 (port 0: any free one)");
}

/// Replaces httplib's default, which sets SO_REUSEPORT: with it a second
/// server binds a port that one already listens on and the two share the
/// connections, where "port in use" is what the user must hear.
/// SO_REUSEADDR still lets a restart bind over connections in TIME_WAIT.
/// Close-on-exec keeps the listening socket out of child processes, which
/// would otherwise hold the port after this server stops.
void status_socket_options(socket_t sock) {
  int yes = 1;
  ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  ::fcntl(sock, F_SETFD, FD_CLOEXEC);
}

/// Why `host` does not resolve, or "" if it does (getaddrinfo's own words:
/// httplib's bind reports only a bool).
std::string resolve_error(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* result = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), "0", &hints, &result);
  if (result) ::freeaddrinfo(result);
  return rc == 0 ? std::string() : std::string(::gai_strerror(rc));
}

}  // namespace

ListenAddress parse_listen_address(std::string_view address) {
  ListenAddress out;
  std::string_view port;
  if (!address.empty() && address.front() == '[') {  // [v6]:port
    const auto close = address.find(']');
    if (close == std::string_view::npos) bad_address(address, "no ']' after the IPv6 host");
    out.host = std::string(address.substr(1, close - 1));
    if (close + 1 >= address.size() || address[close + 1] != ':')
      bad_address(address, "no ':PORT' after ']'");
    port = address.substr(close + 2);
  } else {
    const auto colon = address.rfind(':');
    if (colon == std::string_view::npos) bad_address(address, "no ':PORT'");
    out.host = std::string(address.substr(0, colon));
    if (out.host.find(':') != std::string::npos)
      bad_address(address, "an IPv6 host needs brackets");
    port = address.substr(colon + 1);
  }
  if (out.host.empty()) bad_address(address, "no host (0.0.0.0 listens on every interface)");
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string_view::npos)
    bad_address(address, "the port must be a number from 0 to 65535");
  const unsigned long value = std::stoul(std::string(port));
  if (value > 65535) bad_address(address, "the port must be a number from 0 to 65535");
  out.port = static_cast<std::uint16_t>(value);
  return out;
}

std::string format_listen_address(const ListenAddress& address) {
  const bool v6 = address.host.find(':') != std::string::npos;
  return (v6 ? "[" + address.host + "]" : address.host) + ":" + std::to_string(address.port);
}

struct StatusServer::Impl {
  const Metrics& metrics;
  ListenAddress bound;
  httplib::Server server;
  std::thread thread;
  std::atomic<bool> ready{false};
  std::atomic<bool> draining{false};
  std::atomic<bool> listen_returned{false};

  explicit Impl(const Metrics& m) : metrics(m) {}
};

StatusServer::StatusServer(const Metrics& metrics, std::string_view address)
    : impl_(std::make_unique<Impl>(metrics)) {
  ListenAddress wanted = parse_listen_address(address);
  const std::string shown = format_listen_address(wanted);
  if (const auto why = resolve_error(wanted.host); !why.empty())
    throw InputError("status address '" + shown + "': cannot resolve host '" + wanted.host +
                     "': " + why);

  Impl& s = *impl_;
  // A few workers: scrapes and probes are rare and each answers in
  // microseconds; httplib's default is a thread per core.
  s.server.new_task_queue = [] { return new httplib::ThreadPool(4); };
  s.server.set_socket_options(status_socket_options);
  // stop() waits for idle keep-alive connections (a scraper keeps one) to
  // time out: 1 s bounds it.
  s.server.set_keep_alive_timeout(1);

  s.server.Get("/metrics", [&s](const httplib::Request&, httplib::Response& res) {
    res.set_content(s.metrics.render(), std::string(Metrics::kContentType));
  });
  s.server.Get("/healthz", [](const httplib::Request&, httplib::Response& res) {
    res.set_content("ok\n", "text/plain; charset=utf-8");
  });
  s.server.Get("/readyz", [&s](const httplib::Request&, httplib::Response& res) {
    if (s.draining.load()) {
      res.status = 503;
      res.set_content("draining\n", "text/plain; charset=utf-8");
    } else if (!s.ready.load()) {
      res.status = 503;
      res.set_content("not ready\n", "text/plain; charset=utf-8");
    } else {
      res.set_content("ready\n", "text/plain; charset=utf-8");
    }
  });

  errno = 0;
  int port = wanted.port;
  bool bound = false;
  if (wanted.port == 0) {
    port = s.server.bind_to_any_port(wanted.host);
    bound = port > 0;
  } else {
    bound = s.server.bind_to_port(wanted.host, wanted.port);
  }
  if (!bound) {
    const int err = errno;
    std::string why = err == EADDRINUSE ? "the port is in use"
                      : err == EADDRNOTAVAIL ? "the host is not an address of this machine"
                      : err == EACCES ? "permission denied (ports below 1024 need privileges)"
                      : err != 0 ? std::string(std::strerror(err))
                                 : "the address cannot be bound";
    throw InputError("cannot serve the status endpoints on " + shown + ": " + why);
  }
  s.bound = {wanted.host, static_cast<std::uint16_t>(port)};

  s.thread = std::thread([&s] {
    s.server.listen_after_bind();
    s.listen_returned.store(true);
  });
  // httplib's stop() does nothing before its loop has started, so a stop()
  // right after construction would leave the thread listening and the join
  // hanging: wait until it runs (microseconds).
  while (!s.server.is_running() && !s.listen_returned.load())
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  if (!s.server.is_running()) {
    s.thread.join();
    throw std::runtime_error("the status server on " + format_listen_address(s.bound) +
                             " stopped as it started");
  }
}

StatusServer::~StatusServer() { stop(); }

void StatusServer::stop() noexcept {
  if (!impl_ || !impl_->thread.joinable()) return;
  impl_->server.stop();
  impl_->thread.join();
}

std::uint16_t StatusServer::port() const noexcept { return impl_->bound.port; }
std::string StatusServer::address() const { return format_listen_address(impl_->bound); }
void StatusServer::set_ready(bool ready) noexcept { impl_->ready.store(ready); }
void StatusServer::set_draining(bool draining) noexcept { impl_->draining.store(draining); }
bool StatusServer::ready() const noexcept {
  return impl_->ready.load() && !impl_->draining.load();
}

}  // namespace dtec::serve
