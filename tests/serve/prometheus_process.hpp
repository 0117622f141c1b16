#pragma once
// promtool and a real Prometheus server, run by the serve tests against a
// StatusServer. Missing tools are failures, not skips: they are test
// dependencies that scripts/install-deps.sh installs.
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/run_command.hpp"
#include "../support/temp_dir.hpp"

extern char** environ;

namespace dtec::serve::test {

inline constexpr const char* kInstallHint =
    "not found on PATH: run scripts/install-deps.sh (Debian package prometheus)";

/// `name`'s path on PATH, or nothing.
inline std::optional<std::string> find_tool(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const auto end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

/// `promtool check metrics` with `text` on its standard input.
inline dtec::test::CommandResult promtool_check(const std::string& promtool, const std::string& text) {
  dtec::test::TempDir dir("dtec-promtool");
  const auto file = dir / "metrics.txt";
  std::ofstream(file, std::ios::binary) << text;
  return dtec::test::run_command(dtec::test::quoted(promtool) + " check metrics < " +
                                 dtec::test::quoted(file.string()));
}

/// A TCP port on 127.0.0.1 that was free a moment ago (the kernel's pick).
inline std::uint16_t free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  std::uint16_t port = 0;
  if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  if (fd >= 0) ::close(fd);
  return port;
}

/// A Prometheus server in a scratch directory, scraping `target` (job
/// "dtec") every second; killed and its directory removed on destruction.
class PrometheusProcess {
public:
  using Deadline = std::chrono::steady_clock::time_point;

  PrometheusProcess(const std::string& binary, const std::string& target, Deadline deadline)
      : deadline_(deadline) {
    std::ofstream(dir_ / "prometheus.yml")
        << "global:\n  scrape_interval: 1s\n  scrape_timeout: 1s\n"
        << "scrape_configs:\n  - job_name: dtec\n    static_configs:\n"
        << "      - targets: ['" << target << "']\n";
    // The free port may be taken before Prometheus binds it: a few tries.
    for (int attempt = 0; attempt < 3 && !ready_; ++attempt) {
      port_ = free_port();
      if (!spawn(binary)) return;
      ready_ = wait_ready();
      if (!ready_) stop();
    }
  }
  ~PrometheusProcess() { stop(); }
  PrometheusProcess(const PrometheusProcess&) = delete;
  PrometheusProcess& operator=(const PrometheusProcess&) = delete;

  bool started() const { return ready_; }

  /// Polls until every (PromQL query, value) pair holds; "" then, else the
  /// first that did not by the deadline, with what Prometheus said.
  std::string wait_for(const std::vector<std::pair<std::string, std::string>>& expected) {
    std::string last = "nothing queried";
    while (std::chrono::steady_clock::now() < deadline_) {
      if (exited()) return "prometheus exited: " + error_;
      bool all = true;
      for (const auto& [query, value] : expected) {
        const std::string got = query_value(query);
        if (got != value) {
          last = query + " = " + got + ", expected " + value;
          all = false;
          break;
        }
      }
      if (all) return "";
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return "timed out: " + last + "; targets: " + targets();
  }

  /// What went wrong and the tail of Prometheus' log.
  std::string failure() const {
    const std::string log = dtec::test::slurp(dir_ / "prometheus.log");
    return error_ + "\n--- prometheus log (tail) ---\n" +
           (log.size() > 4000 ? log.substr(log.size() - 4000) : log);
  }

private:
  bool spawn(const std::string& binary) {
    const std::string log = (dir_ / "prometheus.log").string();
    std::vector<std::string> args = {
        binary,
        "--config.file=" + (dir_ / "prometheus.yml").string(),
        "--storage.tsdb.path=" + (dir_ / "data").string(),
        "--web.listen-address=127.0.0.1:" + std::to_string(port_),
    };
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    ::posix_spawn_file_actions_init(&actions);
    ::posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const int rc = ::posix_spawn(&pid_, binary.c_str(), &actions, nullptr, argv.data(), environ);
    ::posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      pid_ = -1;
      error_ = "cannot start " + binary + ": " + std::strerror(rc);
      return false;
    }
    return true;
  }

  /// Until /-/ready answers 200, the process exits, or the deadline.
  bool wait_ready() {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(1);
    while (std::chrono::steady_clock::now() < deadline_) {
      if (exited()) return false;
      if (const auto r = c.Get("/-/ready"); r && r->status == 200) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    error_ = "prometheus not ready on port " + std::to_string(port_) + " by the deadline";
    return false;
  }

  bool exited() {
    if (pid_ < 0) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    error_ = "prometheus exited early, status " + std::to_string(status);
    pid_ = -1;
    return true;
  }

  void stop() {
    if (pid_ < 0) return;
    ::kill(pid_, SIGTERM);
    // Prometheus shuts down in well under a second; SIGKILL if not in 10 s.
    for (int i = 0; i < 200; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  /// The first series' value of an instant query, or what came instead.
  std::string query_value(const std::string& query) {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(2);
    const auto r = c.Get("/api/v1/query", httplib::Params{{"query", query}}, httplib::Headers{});
    if (!r) return "(no answer: " + httplib::to_string(r.error()) + ")";
    const auto j = nlohmann::json::parse(r->body, nullptr, false);
    if (j.is_discarded() || j.value("status", "") != "success") return "(error: " + r->body + ")";
    const auto& result = j["data"]["result"];
    if (!result.is_array() || result.empty()) return "(no series)";
    return result[0]["value"][1].get<std::string>();
  }

  /// The scrape targets' health and last error, for a failure message.
  std::string targets() {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(2);
    const auto r = c.Get("/api/v1/targets");
    if (!r) return "(no answer)";
    const auto j = nlohmann::json::parse(r->body, nullptr, false);
    if (j.is_discarded()) return r->body;
    std::string out;
    for (const auto& t : j["data"]["activeTargets"])
      out += t.value("scrapeUrl", "?") + " " + t.value("health", "?") + " '" +
             t.value("lastError", "") + "'; ";
    return out.empty() ? "(none)" : out;
  }

  dtec::test::TempDir dir_{"dtec-prometheus"};
  Deadline deadline_;
  pid_t pid_ = -1;
  std::uint16_t port_ = 0;
  bool ready_ = false;
  std::string error_;
};

}  // namespace dtec::serve::test
