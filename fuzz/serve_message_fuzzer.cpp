// The server's message decoding (serve/protocol.hpp), as `dtec serve` and
// its client run it: the bytes as a dtec.v1.ClientMessage (a Hello goes to
// handshake_problem, a SlotReport to decode_report against a session of
// configs/paper.toml, K = 4, its attention as counts or as gaze), and the same bytes as a dtec.v1.Decision to
// decode_decision. Every report and decision accepted must hold what the
// session and the headsets rely on (fuzz::require).
//
// The first byte picks the slot the session expects, so that the fuzzer
// reaches the checks behind the slot's: bits 0-1 = 0, 1, 2: the message's own
// slot, one before it, one after it; 3: slot 0. The rest is the message.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/model/system.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/v1/edge.pb.h"
#include "fuzz_support.hpp"
#include "google/protobuf/stubs/logging.h"

namespace {

using namespace dtec;

const Config& fuzz_config() {
  static const Config c = load_config(DTEC_SOURCE_DIR "/configs/paper.toml");
  return c;
}

/// The slot the session expects, from the message's and the mode's bits;
/// wraps instead of overflowing.
std::int64_t expected_slot(std::int64_t own, unsigned char mode) {
  const auto u = static_cast<std::uint64_t>(own);
  switch (mode & 3) {
    case 0: return own;
    case 1: return static_cast<std::int64_t>(u - 1);
    case 2: return static_cast<std::int64_t>(u + 1);
    default: return 0;
  }
}

bool sums_to(const gaze::TileCounts& t, int tiles) {
  return static_cast<int>(t[0]) + static_cast<int>(t[1]) + static_cast<int>(t[2]) == tiles;
}

void check_report(const v1::SlotReport& in, const serve::SessionShape& shape,
                  std::int64_t expected) {
  serve::SlotReport out(shape);
  if (serve::decode_report(in, shape, expected, out)) return;  // refused: the expected outcome
  fuzz::require(out.slot == expected, "an accepted report of another slot");
  const bool round_starts = out.slot % shape.slots_per_round == 0;
  fuzz::require(static_cast<int>(out.round_attention.size()) ==
                    (round_starts ? shape.slots_per_round * shape.users : 0),
                "round_attention of the wrong length");
  for (const gaze::TileCounts& t : out.round_attention) {
    fuzz::require(sums_to(t, shape.tiles), "round_attention counts do not sum to N");
  }
  // An accepted gaze-form entry: F direction fractions per array, and the
  // counts of the gaze module's tiling of exactly those samples.
  const int frames = shape.tiling.frames_per_gop;
  for (int i = 0; i < in.round_attention_size(); ++i) {
    const v1::UserAttention& a = in.round_attention(i);
    if (!a.has_gaze()) continue;
    const v1::GazeSamples& g = a.gaze();
    fuzz::require(a.sd() == 0 && a.hd() == 0 && a.uhd() == 0, "gaze accepted beside counts");
    fuzz::require(g.head_x_size() == frames && g.head_y_size() == frames &&
                      g.gaze_x_size() == frames && g.gaze_y_size() == frames,
                  "gaze accepted with another number of samples than F");
    std::vector<gaze::GazeSample> gop(static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) {
      gop[f] = {f, g.head_x(f), g.head_y(f), g.gaze_x(f), g.gaze_y(f)};
      for (const double x : {gop[f].head_x, gop[f].head_y, gop[f].gaze_x, gop[f].gaze_y}) {
        fuzz::require(x >= 0 && x <= 1, "a gaze sample accepted outside [0, 1] or NaN");
      }
    }
    fuzz::require(out.round_attention[static_cast<std::size_t>(i)] ==
                      gaze::gop_tile_counts(gop, shape.tiling),
                  "gaze decoded into other counts than the gaze module's tiling");
  }
  fuzz::require(out.has_feedback == (out.slot != 0), "feedback at slot 0, or none after it");
  if (!out.has_feedback) return;
  const world::Feedback& f = out.feedback;
  for (int k = 0; k < shape.users; ++k) {
    fuzz::require(sums_to(out.shown[k], shape.tiles), "shown counts do not sum to N");
    fuzz::require(std::isfinite(f.channel_gain[k]) && f.channel_gain[k] > 0,
                  "a channel gain that is not finite and > 0");
    fuzz::require(f.rate_bias_fraction[k] >= 0 && f.rate_bias_fraction[k] <= 1,
                  "a rate shortfall outside [0, 1]");
    fuzz::require(f.cpu_bias_fraction[k] >= 0 && f.cpu_bias_fraction[k] <= 1,
                  "a CPU shortfall outside [0, 1]");
    const serve::Measurement& m = out.measured[k];
    fuzz::require(!std::isnan(m.latency_s) && m.latency_s >= 0, "a latency that is NaN or < 0");
    fuzz::require(std::isfinite(m.rate_bps) && m.rate_bps >= 0, "a rate that is not finite, >= 0");
  }
}

void check_decision(const v1::Decision& in, const SystemConfig& system, std::int64_t expected) {
  model::Allocation out(system.users), greedy(system.users);
  bool has_greedy = false;
  policy::RoundStats stats;
  if (serve::decode_decision(in, system, expected, out, greedy, &has_greedy, stats)) return;
  fuzz::require(std::isfinite(stats.critic_loss) && std::isfinite(stats.mean_abs_td) &&
                    std::isfinite(stats.actor_q),
                "round statistics that are not finite");
  double b = 0, f = 0;
  for (int k = 0; k < system.users; ++k) {
    for (int a = 0; a < model::kLevels; ++a) {
      fuzz::require(std::isfinite(out.resolution[k][a]) && out.resolution[k][a] > 0,
                    "a resolution that is not finite and > 0");
    }
    fuzz::require(std::isfinite(out.bandwidth_hz[k]) && out.bandwidth_hz[k] >= 0,
                  "a bandwidth share that is not finite and >= 0");
    fuzz::require(std::isfinite(out.cpu_hz[k]) && out.cpu_hz[k] >= 0,
                  "a CPU share that is not finite and >= 0");
    b += out.bandwidth_hz[k];
    f += out.cpu_hz[k];
  }
  fuzz::require(b <= system.bandwidth_budget_hz() * (1 + 1e-9), "bandwidth shares over B_max");
  fuzz::require(f <= system.cpu_budget_hz() * (1 + 1e-9), "CPU shares over f_max");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  if (size == 0) return 0;
  // libprotobuf logs every string field of invalid UTF-8 it refuses: a
  // line per such input, which would flood the log.
  static const bool quiet = [] {
    google::protobuf::SetLogHandler(nullptr);
    return true;
  }();
  (void)quiet;
  static const Config& config = fuzz_config();
  static const serve::SessionShape shape(config);
  static const std::string hash = serve::config_hash(config);
  const unsigned char mode = data[0];
  const unsigned char* message = data + 1;
  const int length = static_cast<int>(size - 1);
  fuzz::expect_only_input_errors([&] {
    v1::ClientMessage client;
    if (client.ParseFromArray(message, length)) {
      if (client.has_hello()) {
        const auto problem = serve::handshake_problem(client.hello(), hash, config.system.users);
        fuzz::require(problem || (client.hello().config_hash() == hash &&
                                  client.hello().users() == 4u &&
                                  client.hello().protocol_version() == serve::kProtocolVersion),
                      "a Hello accepted with another version, hash or K");
      } else if (client.has_report()) {
        check_report(client.report(), shape, expected_slot(client.report().slot(), mode));
      }
    }
    v1::Decision decision;
    if (decision.ParseFromArray(message, length)) {
      check_decision(decision, config.system, expected_slot(decision.slot(), mode));
    }
  });
  return 0;
}
