// `dtec serve` and `dtec headsets` (docs/serve.md).
#include "dtec/serve/commands.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <pthread.h>
#include <thread>

#include "dtec/cli/cli.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/headsets.hpp"
#include "dtec/serve/server.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::serve {
namespace {

struct ServeArgs {
  std::string config, algorithm, profile, seed, listen, state, tokens, tls_cert, tls_key,
      client_ca, metrics_listen, port_file;
  std::vector<std::string> sets;
  int max_sessions = 256;
  int max_message_bytes = 64 * 1024;
  double deadline_s = 0.1;
  double checkpoint_interval_s = 10;
  std::string learning = "async";
};

/// Serves until SIGTERM or SIGINT (drain, final checkpoints, exit 0);
/// SIGHUP reloads the tokens. The signals are taken by one thread with
/// sigwait, so no handler runs inside gRPC's threads.
void run_serve(const ServeArgs& a) {
  const Config config = apply_overrides(load_config(a.config), a.sets);
  ServerOptions o;
  o.listen = a.listen;
  o.state_dir = a.state;
  o.tokens = a.tokens;
  o.tls_cert = a.tls_cert;
  o.tls_key = a.tls_key;
  o.client_ca = a.client_ca;
  o.metrics_listen = a.metrics_listen;
  o.max_sessions = a.max_sessions;
  o.max_message_bytes = a.max_message_bytes;
  o.session.algorithm = a.algorithm;
  o.session.profile = a.profile.empty() ? config.agent.default_profile : a.profile;
  o.session.seed = a.seed.empty() ? 1 : cli::parse_seed(a.seed, "--seed");
  o.session.decision_deadline_s = a.deadline_s;
  o.session.checkpoint_interval_s = a.checkpoint_interval_s;
  o.session.asynchronous_learning = a.learning == "async";
  registry::builtin().at(a.algorithm);  // an unknown name before anything starts

  sigset_t signals;
  sigemptyset(&signals);
  for (const int s : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&signals, s);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // inherited by every thread started below

  Server server(config, registry::builtin(), o);
  if (!a.port_file.empty()) {
    write_file_atomic(a.port_file, fmt::format("{}\n{}\n", server.port(), server.metrics_port()));
  }
  std::thread signal_thread([&] {
    for (;;) {
      int sig = 0;
      sigwait(&signals, &sig);
      if (sig == SIGHUP) {
        server.reload_tokens();
        continue;
      }
      spdlog::info("event=draining signal={}", sig == SIGTERM ? "SIGTERM" : "SIGINT");
      server.shutdown();
      return;
    }
  });
  server.wait();
  signal_thread.join();
}

struct HeadsetsArgs {
  std::string config, seed, connect, token_file, out, tls_ca, tls_cert, tls_key, server_name;
  std::string attention = "counts";
  std::vector<std::string> sets;
  int rounds = 0;
  bool realtime = false, force = false;
  double decision_timeout_s = 5, retry_for_s = 60;
};

void run_headsets_command(const HeadsetsArgs& a) {
  if (a.rounds < 1) throw InputError("--rounds: expected an integer >= 1");
  const Config config = apply_overrides(load_config(a.config), a.sets);
  HeadsetsOptions o;
  o.connect = a.connect;
  o.token_file = a.token_file;
  o.tls_ca = a.tls_ca;
  o.tls_cert = a.tls_cert;
  o.tls_key = a.tls_key;
  o.tls_server_name = a.server_name;
  o.rounds = a.rounds;
  o.seed = a.seed.empty() ? 1 : cli::parse_seed(a.seed, "--seed");
  o.out = a.out;
  o.force = a.force;
  o.realtime = a.realtime;
  o.decision_timeout_s = a.decision_timeout_s;
  o.retry_for_s = a.retry_for_s;
  o.attention = a.attention == "gaze" ? AttentionForm::kGaze : AttentionForm::kCounts;
  const auto result = run_headsets(config, o);
  std::printf("%s: %zu rounds against %s\n", a.out.c_str(), result.rounds.size(),
              a.connect.c_str());
}

}  // namespace

void add_serve_commands(CLI::App& app) {
  auto s = std::make_shared<ServeArgs>();
  auto* serve = app.add_subcommand(
      "serve", "Serve the DTEC to headsets over gRPC (docs/serve.md): one session per cell");
  serve->add_option("--config", s->config, "configuration (TOML)")->required()->check(cli::non_empty());
  serve->add_option("--algorithm", s->algorithm, "the controller: a deployable algorithm")
      ->required()
      ->check(cli::non_empty("NAME"));
  serve->add_option("--listen", s->listen, "host:port of the gRPC service (port 0: any free port)")
      ->required()
      ->check(cli::non_empty("ADDR"));
  serve->add_option("--state", s->state, "directory of the sessions' checkpoints")
      ->required()
      ->check(cli::non_empty());
  serve->add_option("--tokens", s->tokens, "file of `tenant token` lines (reloaded on SIGHUP)")
      ->required()
      ->check(cli::non_empty());
  serve->add_option("--tls-cert", s->tls_cert, "server certificate (PEM); TLS off loopback")
      ->check(cli::non_empty());
  serve->add_option("--tls-key", s->tls_key, "its private key (PEM)")->check(cli::non_empty());
  serve->add_option("--client-ca", s->client_ca, "CA of client certificates: mutual TLS")
      ->check(cli::non_empty());
  serve->add_option("--metrics-listen", s->metrics_listen,
                    "host:port of /metrics, /healthz and /readyz (default: none)")
      ->check(cli::non_empty("ADDR"));
  serve->add_option("--port-file", s->port_file,
                    "write the gRPC port and the metrics port there, one per line, once serving")
      ->check(cli::non_empty());
  serve->add_option("--profile", s->profile, "agent profile (default: agent.default_profile)");
  serve->add_option("--seed", s->seed, "the controllers' seed (default 1)")->check(cli::non_empty("UINT64"));
  serve->add_option("--max-sessions", s->max_sessions, "sessions held at most (default 256)")
      ->check(CLI::Range(1, 100000));
  serve->add_option("--max-message-bytes", s->max_message_bytes,
                    "largest message received (default 65536)")
      ->check(CLI::Range(1024, 16 << 20));
  serve->add_option("--decision-deadline", s->deadline_s,
                    "seconds a decision may take; later ones are the 2K fallback (default 0.1)")
      ->check(CLI::Range(1e-6, 3600.0));
  serve->add_option("--checkpoint-interval", s->checkpoint_interval_s,
                    "seconds between a session's checkpoints besides every round (default 10)")
      ->check(CLI::Range(0.0, 86400.0));
  serve->add_option("--learning", s->learning,
                    "a learner trains on its own thread (async, the default) or in each "
                    "slot's step, as dtec run does (sync: a served run equals dtec run)")
      ->check(CLI::IsMember({"async", "sync"}));
  cli::add_set_option(serve, s->sets);
  serve->callback([s] { run_serve(*s); });

  auto h = std::make_shared<HeadsetsArgs>();
  auto* headsets = app.add_subcommand(
      "headsets", "Emulate K headsets against `dtec serve` and write the run's metrics");
  headsets->add_option("--connect", h->connect, "host:port of the server")
      ->required()
      ->check(cli::non_empty("ADDR"));
  headsets->add_option("--token-file", h->token_file, "the bearer token, on its first line")
      ->required()
      ->check(cli::non_empty());
  headsets->add_option("--config", h->config, "configuration (TOML): the server's")
      ->required()
      ->check(cli::non_empty());
  headsets->add_option("--rounds", h->rounds, "rounds to run")->required();
  headsets->add_option("--seed", h->seed, "the world's seed (default 1)")->check(cli::non_empty("UINT64"));
  headsets->add_option("--out", h->out, "output directory (metrics.csv, users.csv, summary.json)")
      ->required()
      ->check(cli::non_empty());
  headsets->add_flag("--force", h->force, "overwrite the results of a run in --out");
  headsets->add_option("--tls-ca", h->tls_ca, "CA of the server's certificate: TLS")->check(cli::non_empty());
  headsets->add_option("--tls-cert", h->tls_cert, "client certificate (mutual TLS)")->check(cli::non_empty());
  headsets->add_option("--tls-key", h->tls_key, "its private key")->check(cli::non_empty());
  headsets->add_option("--tls-server-name", h->server_name,
                       "the name to check in the server's certificate (default: --connect's host)")
      ->check(cli::non_empty("NAME"));
  headsets->add_flag("--realtime", h->realtime,
                     "one slot per F / frame_rate_hz seconds (default: as fast as possible)");
  headsets->add_option("--decision-timeout", h->decision_timeout_s,
                       "seconds to wait for a decision before reconnecting (default 5)")
      ->check(CLI::Range(0.001, 3600.0));
  headsets->add_option("--retry-for", h->retry_for_s,
                       "seconds to keep reconnecting before the run fails (default 60)")
      ->check(CLI::Range(0.0, 86400.0));
  headsets->add_option("--attention", h->attention,
                       "a round's attention as `counts` (N_k,a) or as the `gaze` samples they "
                       "were tiled from, which the server tiles (default counts)")
      ->check(CLI::IsMember({"counts", "gaze"}));
  cli::add_set_option(headsets, h->sets);
  headsets->callback([h] { run_headsets_command(*h); });
}

}  // namespace dtec::serve
