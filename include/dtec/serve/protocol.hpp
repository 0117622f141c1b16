#pragma once
/// The wire messages of proto/dtec/v1/edge.proto translated, once, into the
/// project's own types, and checked on the way in: every field a peer sends
/// is validated against the session's shape (K, ΔT, N) and a bad one is a
/// ProtocolError naming the field, which the server turns into
/// INVALID_ARGUMENT and the client into a refused decision. Decoding
/// allocates nothing once the targets are sized (the server's hot path).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/gaze/tiling_params.hpp"
#include "dtec/model/system.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::v1 {
class Decision;
class Hello;
class SlotReport;
class Welcome;
}  // namespace dtec::v1

namespace dtec::serve {

/// The protocol version this build speaks (Hello.protocol_version).
inline constexpr std::uint32_t kProtocolVersion = 1;

/// The configuration's fingerprint both sides compare in the handshake:
/// FNV-1a 64 of the resolved configuration (to_toml), 16 hex digits.
std::string config_hash(const Config& config);

/// What a session's messages must fit.
struct SessionShape {
  int users = 0;            ///< K
  int slots_per_round = 0;  ///< ΔT
  int tiles = 0;            ///< N
  gaze::TilingParams tiling;  ///< how gaze-form attention is tiled (F frames a GoP)
  explicit SessionShape(const Config& config)
      : users(config.system.users),
        slots_per_round(config.system.slots_per_round),
        tiles(config.system.tiles()),
        tiling(gaze::tiling_params(config)) {}
};

/// A field that is wrong: `field` as the .proto spells it, with indices
/// ("feedback[2].channel_gain"), and what is wrong with it.
struct ProtocolError {
  std::string field;
  std::string message;
  std::string text() const { return field + ": " + message; }
};

/// What one user's headset measured of a slot, besides the world::Feedback
/// (gain and shortfalls) the twin learns from.
struct Measurement {
  bool delivered = false;
  double latency_s = 0;
  double rate_bps = 0;
};

/// A SlotReport in the project's types.
struct SlotReport {
  std::int64_t slot = 0;
  /// slots_per_round × K counts at a round's first slot, else empty; a
  /// gaze-form entry is decoded into the counts of its tiling.
  std::vector<gaze::TileCounts> round_attention;
  /// The client's side: empty, or one GoP of samples per round_attention
  /// entry, which encode_report then sends in the gaze form instead.
  std::vector<std::span<const gaze::GazeSample>> round_gaze;
  bool has_feedback = false;  ///< false only at slot 0
  std::vector<gaze::TileCounts> shown;  ///< K: the tiles of the previous slot
  std::vector<Measurement> measured;    ///< K
  world::Feedback feedback;             ///< K each
  /// Decoding's scratch for gaze-form entries, sized here so that decoding
  /// allocates nothing: one GoP of samples and the tiling's counter.
  std::vector<gaze::GazeSample> gop;
  gaze::TileCounter counter;
  explicit SlotReport(const SessionShape& shape);
};

/// Checks a Hello against this server's protocol, configuration and K:
/// the FAILED_PRECONDITION message naming both sides' values, or nothing.
std::optional<std::string> handshake_problem(const v1::Hello& hello, const std::string& hash,
                                             int users);

/// Decodes `in` into `out` (sized by its constructor for `shape`),
/// expecting slot `expected_slot`. Refuses: another slot (stale, duplicate
/// or ahead), round_attention of the wrong length, or given off a round's
/// start, feedback of the wrong length (or any at slot 0), tile counts that
/// do not sum to N, NaN, and values out of range (a gain ≤ 0, a shortfall
/// outside [0, 1], a negative latency or rate). A gaze-form attention entry
/// must have F samples in each of its four arrays, each finite in [0, 1],
/// and no counts; it is tiled with gaze::gop_tile_counts, as `dtec run`
/// tiles its gaze data.
std::optional<ProtocolError> decode_report(const v1::SlotReport& in, const SessionShape& shape,
                                           std::int64_t expected_slot, SlotReport& out);

/// The client's side: `report` as a message.
void encode_report(const SlotReport& report, v1::SlotReport& out);

/// What a decision carries besides the executed allocation.
struct DecisionExtras {
  const model::Allocation* greedy = nullptr;  ///< where the controller explored
  const policy::RoundStats* round_stats = nullptr;  ///< at a round's first slot
};

/// The server's side: the decision of `slot`.
void encode_decision(std::int64_t slot, const model::Allocation& allocation, bool fallback,
                     std::int64_t durable_slot, const DecisionExtras& extras, v1::Decision& out);

/// The client's side: checks a decision (its slot, K users, finite
/// resolutions > 0, shares ≥ 0 within the budgets) and decodes it; the
/// greedy allocation likewise into `greedy` (*has_greedy says whether
/// there is one) and the round's statistics into `stats`.
std::optional<ProtocolError> decode_decision(const v1::Decision& in, const SystemConfig& system,
                                             std::int64_t expected_slot, model::Allocation& out,
                                             model::Allocation& greedy, bool* has_greedy,
                                             policy::RoundStats& stats);

}  // namespace dtec::serve
