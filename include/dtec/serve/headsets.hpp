#pragma once
/// `dtec headsets` (docs/serve.md): K emulated headsets against a `dtec
/// serve`. The emulator is `dtec run` with one difference: its controller
/// is the server. It plays the project's own physical world (gaze, channel,
/// drift, any scenario) in the project's own run loop, whose policy sends
/// each slot's report and executes the server's decision; so it writes the
/// same metrics.csv, users.csv and summary.json as `dtec run`.
///
/// When the server goes away it reconnects with jittered exponential
/// backoff and resumes its session, sending again the reports the server's
/// last checkpoint does not hold. A refusal it cannot get past
/// (UNAUTHENTICATED, PERMISSION_DENIED, FAILED_PRECONDITION,
/// INVALID_ARGUMENT) is an InputError with the status name and the
/// server's message (exit 2).
#include <cstdint>
#include <filesystem>
#include <string>

#include "dtec/config/config.hpp"
#include "dtec/experiment/simulation.hpp"

namespace dtec::serve {

/// What the headsets send as a round's attention (round_attention): the
/// tile counts N_{k,a} of the run's attention trace, or the gaze samples
/// that trace was tiled from (a synthetic or dataset gaze source), which
/// the server tiles itself.
enum class AttentionForm { kCounts, kGaze };

struct HeadsetsOptions {
  std::string connect;                  ///< host:port of the server
  std::filesystem::path token_file;     ///< the bearer token, alone on its first line
  std::filesystem::path tls_ca;         ///< PEM roots: TLS (else local credentials, loopback)
  std::filesystem::path tls_cert, tls_key;  ///< client certificate (mutual TLS)
  std::string tls_server_name;          ///< overrides the name checked in the server's certificate
  int rounds = 0;
  std::uint64_t seed = 1;
  std::filesystem::path out;
  bool force = false;
  bool realtime = false;  ///< one slot per F / frame_rate_hz seconds, else as fast as possible
  double decision_timeout_s = 5;  ///< a decision later than this counts as a lost server
  double retry_for_s = 60;        ///< reconnecting longer than this fails the run
  AttentionForm attention = AttentionForm::kCounts;
};

/// Runs the emulation; the run's result, as start_run returns it. Gaze
/// attention from a configuration whose attention has no gaze samples (a
/// trace cache) is an InputError before anything connects.
experiment::RunResult run_headsets(const Config& config, const HeadsetsOptions& options);

/// The registry name of the emulator's controller (run.json's algorithm).
inline constexpr char kServedAlgorithm[] = "served";

}  // namespace dtec::serve
