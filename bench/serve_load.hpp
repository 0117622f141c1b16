#pragma once
// dtec-serve-load (docs/performance.md, "Serving"): a load generator for
// `dtec serve`. N sessions of K users each send one report per slot, open
// loop (each session at --rate slots/s, the latency of slot i measured from
// the time it was scheduled to be sent, t0 + phase + i / rate, not from the
// time it was sent: a slow answer delays the next send but not its clock, so
// coordinated omission does not hide the queueing) or closed loop (the next
// report as soon as the decision is in: throughput). --in-process decides the
// same reports on an env::EdgeState in this process (no RPC): the baseline of
// the RPC's overhead. --attempts floods the server with calls that are
// refused (a bad token) and counts them. --wakeups measures how late a
// sleeping thread wakes on this machine (no server).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::serve_load {

enum class Mode { open_loop, closed_loop, in_process, attempts, wakeups };

struct Options {
  Mode mode = Mode::open_loop;
  std::string connect;                 ///< host:port; empty: a server started in this process
  std::string token;                   ///< the bearer token (--token-file's first line)
  std::filesystem::path tls_ca;        ///< TLS with these roots, else local credentials
  std::string tls_server_name;
  std::string algorithm = "dt-opt";    ///< the in-process baseline's and the own server's
  int sessions = 1;
  double rate_hz = 100;                ///< per session (open loop; in-process paced alike)
  double attempt_rate_hz = 1000;       ///< --attempts
  int max_in_flight = 256;             ///< --attempts: calls open at once at most
  bool reuse_connection = false;       ///< --attempts: all on one connection
  double duration_s = 10;
  double warmup_s = 1;                 ///< decisions before it are not counted
  double drain_s = 10;                 ///< after the duration: time to finish the backlog
  std::uint64_t seed = 1;
  bool spin = true;                    ///< open loop: spin the last 100 µs before a send
};

/// Latencies in seconds, and what came back.
struct Result {
  std::vector<double> latency_s;       ///< one per counted decision
  std::vector<int> session_of;         ///< its session
  std::vector<std::int64_t> slot_of;   ///< its slot
  std::vector<double> send_late_s;     ///< open loop: actual send − scheduled send
  std::int64_t decisions = 0;          ///< counted (after the warm-up)
  std::int64_t fallbacks = 0;          ///< counted decisions that were the 2K fallback
  std::int64_t learner_updates = 0;    ///< gradient updates the rounds' statistics reported (all)
  std::int64_t errors = 0;             ///< streams that failed, decisions refused
  std::int64_t unsent = 0;             ///< open loop: scheduled slots never sent (drain ran out)
  double measured_s = 0;               ///< the counted window's length
  // --attempts
  std::int64_t attempts = 0, refused = 0, other = 0;
  std::string first_error;
};

/// The reports of one session: valid and synthetic, from a seeded stream.
/// Attention like Table III (1–3 UHD tiles, 4–13 HD, the rest SD), each user's
/// shown tiles the ones it reported for that slot, feedback as a headset
/// measures it (delivered 95% of slots, latency within or past T_th, a
/// channel gain of the user's path loss times a Rayleigh draw, shortfalls in
/// [0, 0.2]).
class ReportSource {
public:
  ReportSource(const Config& config, std::uint64_t seed, int session);
  /// The report of `slot` (slots come in order, from 0).
  const serve::SlotReport& next(std::int64_t slot);

private:
  void draw_round();
  serve::SessionShape shape_;
  Rng rng_;
  std::vector<double> mean_gain_;
  std::vector<gaze::TileCounts> round_, previous_round_;
  serve::SlotReport report_;
};

/// The sessions over gRPC (open or closed loop).
Result run_rpc(const Config& config, const Options& options);
/// The same reports decided in this process on an env::EdgeState.
Result run_in_process(const Config& config, const Options& options);
/// Calls at attempt_rate_hz, each on a new connection (or all on one:
/// reuse_connection), with options.token.
Result run_attempts(const Config& config, const Options& options);
/// What this machine gives any thread: sleeps of 1 ms for the duration,
/// each one's lateness (latency_s) past its time (no spin).
Result run_wakeups(const Options& options);

}  // namespace dtec::serve_load
