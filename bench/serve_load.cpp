// dtec-serve-load: the load generator of `dtec serve` (serve_load.hpp;
// docs/performance.md, "Serving"). Without --connect it starts a server in
// this process (loopback, a fresh token and state directory): what `make
// bench` runs. Prints a table, and with --json FILE the same as JSON.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "dtec/cli/cli.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/server.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "serve_load.hpp"

namespace {

using namespace dtec;
using serve_load::Mode;

/// The q-quantile (nearest rank) of sorted `v`, in milliseconds.
double quantile_ms(const std::vector<double>& v, double q) {
  if (v.empty()) return std::nan("");
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return 1e3 * v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

nlohmann::json summary_ms(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (const double x : v) sum += x;
  return {{"p50", quantile_ms(v, 0.5)},   {"p90", quantile_ms(v, 0.9)},
          {"p99", quantile_ms(v, 0.99)},  {"p99_9", quantile_ms(v, 0.999)},
          {"max", quantile_ms(v, 1.0)},   {"mean", v.empty() ? 0 : 1e3 * sum / v.size()},
          {"count", v.size()}};
}

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::open_loop: return "open";
    case Mode::closed_loop: return "closed";
    case Mode::in_process: return "in-process";
    case Mode::attempts: return "attempts";
    case Mode::wakeups: return "wakeups";
  }
  return "?";
}

/// A `dtec serve` in this process, on a loopback port, with a token and
/// state directory of its own (removed at the end).
class OwnServer {
public:
  OwnServer(const Config& config, const std::string& algorithm) {
    char tmpl[] = "/tmp/dtec-serve-load-XXXXXX";
    if (!::mkdtemp(tmpl)) throw InputError("cannot create a temporary directory in /tmp");
    dir_ = tmpl;
    std::random_device rd;
    token_ = fmt::format("{:08x}{:08x}{:08x}{:08x}", rd(), rd(), rd(), rd());
    write_file_atomic(dir_ / "tokens", "bench " + token_ + "\n");
    serve::ServerOptions o;
    o.listen = "127.0.0.1:0";
    o.state_dir = dir_ / "state";
    o.tokens = dir_ / "tokens";
    o.max_sessions = 100000;
    o.session.algorithm = algorithm;
    o.session.profile = config.agent.default_profile;
    server_ = std::make_unique<serve::Server>(config, registry::builtin(), o);
  }
  ~OwnServer() {
    server_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string address() const { return fmt::format("127.0.0.1:{}", server_->port()); }
  const std::string& token() const { return token_; }

private:
  std::filesystem::path dir_;
  std::string token_;
  std::unique_ptr<serve::Server> server_;
};

std::string first_line(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  std::string line = text.substr(0, text.find_first_of("\r\n"));
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
  return line;
}

struct Args {
  std::string config = "configs/paper.toml", token_file, tls_ca, server_name, json, label,
      samples;
  std::vector<std::string> sets;
  serve_load::Options o;
  bool closed = false, in_process = false, no_spin = false, wakeups = false;
  double attempts_hz = 0;
};

int run(const Args& a) {
  serve_load::Options o = a.o;
  o.mode = a.wakeups              ? Mode::wakeups
           : a.in_process         ? Mode::in_process
           : a.attempts_hz > 0    ? Mode::attempts
           : a.closed             ? Mode::closed_loop
                                  : Mode::open_loop;
  if (a.attempts_hz > 0) o.attempt_rate_hz = a.attempts_hz;
  if (a.in_process && a.closed) o.rate_hz = 0;  // back to back
  o.spin = !a.no_spin;
  o.tls_ca = a.tls_ca;
  o.tls_server_name = a.server_name;
  const Config config = apply_overrides(load_config(a.config), a.sets);
  std::unique_ptr<OwnServer> own;
  if (o.mode != Mode::in_process && o.mode != Mode::wakeups) {
    if (a.o.connect.empty()) {
      own = std::make_unique<OwnServer>(config, o.algorithm);
      o.connect = own->address();
      o.token = own->token();
    } else {
      if (a.token_file.empty()) throw InputError("--connect needs --token-file");
      o.token = first_line(a.token_file);
    }
  }
  serve_load::Result r;
  switch (o.mode) {
    case Mode::in_process: r = serve_load::run_in_process(config, o); break;
    case Mode::attempts: r = serve_load::run_attempts(config, o); break;
    case Mode::wakeups: r = serve_load::run_wakeups(o); break;
    default: r = serve_load::run_rpc(config, o); break;
  }
  own.reset();

  nlohmann::json j = {{"mode", mode_name(o.mode)},
                      {"label", a.label},
                      {"server", o.mode == Mode::in_process || o.mode == Mode::wakeups ? "none"
                                 : a.o.connect.empty()      ? "in this process"
                                                            : a.o.connect},
                      {"tls", !a.tls_ca.empty()},
                      {"users", config.system.users},
                      {"sessions", o.sessions},
                      {"duration_s", o.duration_s},
                      {"seed", o.seed}};
  if (o.mode == Mode::wakeups) {
    j["lateness_ms"] = summary_ms(r.latency_s);
    const auto& l = j["lateness_ms"];
    std::printf("| mode | sleeps | p50 ms | p90 ms | p99 ms | p99.9 ms | max ms |\n"
                "|---|---|---|---|---|---|---|\n| wakeups (1 ms sleeps) | %lld | %.3f | %.3f | "
                "%.3f | %.3f | %.3f |\n",
                static_cast<long long>(r.decisions), l["p50"].get<double>(), l["p90"].get<double>(),
                l["p99"].get<double>(), l["p99_9"].get<double>(), l["max"].get<double>());
  } else if (o.mode == Mode::attempts) {
    j["attempt_rate_hz"] = o.attempt_rate_hz;
    j["reuse_connection"] = o.reuse_connection;
    j["attempts"] = r.attempts;
    j["attempts_per_s"] = static_cast<double>(r.attempts) / o.duration_s;
    j["unauthenticated"] = r.refused;
    j["other_outcomes"] = r.other;
    j["skipped_at_max_in_flight"] = r.unsent;
    std::printf("| mode | attempts/s asked | attempts/s done | UNAUTHENTICATED | other | skipped |\n"
                "|---|---|---|---|---|---|\n| attempts | %.0f | %.0f | %lld | %lld | %lld |\n",
                o.attempt_rate_hz, j["attempts_per_s"].get<double>(),
                static_cast<long long>(r.refused), static_cast<long long>(r.other),
                static_cast<long long>(r.unsent));
  } else {
    j["algorithm"] = a.o.connect.empty() ? o.algorithm : "the server's";
    j["rate_hz"] = o.mode == Mode::closed_loop ? 0.0 : o.rate_hz;
    j["warmup_s"] = o.warmup_s;
    j["decisions"] = r.decisions;
    j["decisions_per_s"] = static_cast<double>(r.decisions) / r.measured_s;
    j["fallbacks"] = r.fallbacks;
    j["learner_updates"] = r.learner_updates;
    j["errors"] = r.errors;
    j["unanswered"] = r.unsent;
    j["latency_ms"] = summary_ms(r.latency_s);
    if (o.mode == Mode::open_loop) j["send_late_ms"] = summary_ms(r.send_late_s);
    const auto& l = j["latency_ms"];
    std::printf("| mode | sessions | K | rate/session | decisions/s | fallbacks | errors | "
                "p50 ms | p90 ms | p99 ms | p99.9 ms | max ms |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
                "| %s | %d | %d | %s | %.0f | %lld | %lld | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                mode_name(o.mode), o.sessions, config.system.users,
                o.mode == Mode::closed_loop || o.rate_hz <= 0
                    ? "closed"
                    : fmt::format("{:g}/s", o.rate_hz).c_str(),
                j["decisions_per_s"].get<double>(), static_cast<long long>(r.fallbacks),
                static_cast<long long>(r.errors), l["p50"].get<double>(), l["p90"].get<double>(),
                l["p99"].get<double>(), l["p99_9"].get<double>(), l["max"].get<double>());
    if (r.learner_updates > 0) {
      std::printf("learner updates reported by the rounds' statistics: %lld\n",
                  static_cast<long long>(r.learner_updates));
    }
    if (o.mode == Mode::open_loop) {
      std::printf("send lateness (actual - scheduled): p99 %.3f ms, max %.3f ms; unanswered %lld\n",
                  j["send_late_ms"]["p99"].get<double>(), j["send_late_ms"]["max"].get<double>(),
                  static_cast<long long>(r.unsent));
    }
  }
  if (!r.first_error.empty()) std::printf("first error: %s\n", r.first_error.c_str());
  if (!a.json.empty()) write_file_atomic(a.json, j.dump(2) + "\n");
  if (!a.samples.empty()) {
    std::string csv = "session,slot,latency_ms\n";
    for (std::size_t i = 0; i < r.latency_s.size(); ++i) {
      csv += fmt::format("{},{},{:.4f}\n", r.session_of[i], r.slot_of[i], 1e3 * r.latency_s[i]);
    }
    write_file_atomic(a.samples, csv);
  }
  const bool decides = o.mode != Mode::attempts && o.mode != Mode::wakeups;
  return decides && (r.errors > 0 || r.decisions == 0) ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);
  Args a;
  CLI::App app{"dtec-serve-load: load generator of `dtec serve` (docs/performance.md, Serving)"};
  app.add_option("--connect", a.o.connect, "host:port of a dtec serve (default: start one here)");
  app.add_option("--token-file", a.token_file, "bearer token on its first line (with --connect)");
  app.add_option("--tls-ca", a.tls_ca, "CA of the server's certificate: TLS");
  app.add_option("--tls-server-name", a.server_name, "name to check in the server's certificate");
  app.add_option("--config", a.config, "configuration (the server's; default configs/paper.toml)");
  cli::add_set_option(&app, a.sets);
  app.add_option("--algorithm", a.o.algorithm,
                 "controller of --in-process and of the server started here (default dt-opt)");
  app.add_option("--sessions", a.o.sessions, "concurrent sessions (default 1)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--rate", a.o.rate_hz, "slots per second per session, open loop (default 100)")
      ->check(CLI::Range(0.001, 1e6));
  app.add_flag("--closed", a.closed, "closed loop: the next report once the decision is in");
  app.add_flag("--in-process", a.in_process,
               "decide the same reports in this process on an env::EdgeState (no RPC)");
  app.add_option("--attempts", a.attempts_hz,
                 "instead: this many calls per second, each on a new connection (a bad token: "
                 "all refused)")
      ->check(CLI::Range(0.001, 1e6));
  app.add_flag("--wakeups", a.wakeups,
               "instead: how late a thread sleeping 1 ms at a time wakes here (no server)");
  app.add_flag("--reuse-connection", a.o.reuse_connection,
               "--attempts: every call on one connection (new streams), not a new one each");
  app.add_option("--max-in-flight", a.o.max_in_flight, "--attempts: calls open at most (256)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--duration-s", a.o.duration_s, "seconds counted (default 10)")
      ->check(CLI::Range(0.01, 86400.0));
  app.add_option("--warmup-s", a.o.warmup_s, "seconds before, not counted (default 1)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--seed", a.o.seed, "the reports' seed (default 1)");
  app.add_flag("--no-spin", a.no_spin, "open loop: sleep to each send time, no final spin");
  app.add_option("--json", a.json, "write the results there as JSON");
  app.add_option("--label", a.label, "a name for this run in the JSON");
  app.add_option("--samples", a.samples, "write every counted latency there (CSV: session, slot)");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(a);
  } catch (const InputError& e) {
    std::fprintf(stderr, "dtec-serve-load: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dtec-serve-load: %s\n", e.what());
    return 1;
  }
}
