#pragma once
/// Configuration: one struct per component, each holding the paper's
/// defaults (Table II, Section IV-A) and our decisions (docs/model.md) where the
/// paper is silent. Loaded strictly from TOML (unknown keys, wrong types and
/// out-of-range values are InputErrors naming file, line and key) and written
/// back, fully resolved, next to every run's outputs.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/config/agent_config.hpp"

namespace dtec {

/// How the hfQoE horizon (eqs. 9–11) is taken.
enum class FairnessHorizon { kRun, kWindow, kRound };
/// How σ² of eq. 5 is read: total noise power, or a PSD scaled by B_k.
enum class NoiseMode { kTotal, kPsd };
/// Where the gaze data comes from (docs/gaze.md).
enum class GazeSource { kSynthetic, kDataset, kCache };
/// Which tiles around a gaze tile get level 2 (docs/gaze.md).
enum class Neighbourhood { kChebyshev, kManhattan };
/// How the user's DT predicts the attention data N_{k,a} (docs/model.md).
enum class AttentionPrediction { kPerfect, kLag };
/// How the DTEC estimates the rate and CPU biases (docs/model.md).
/// How the DTEC estimates the biases: the previous round's mean feedback
/// (Algorithm 1's DT update), none (0), or an exponentially weighted mean
/// of every slot's feedback (docs/model.md, "Bias estimators").
enum class BiasEstimator { kPreviousRound, kNone, kEwma };
/// The physical channel's small-scale part, or a recorded trace
/// (world::make_channel_process, docs/model.md "The worlds").
enum class ChannelModel { kRayleigh, kRician, kTrace };
/// Correlation of the small-scale fading from slot to slot.
enum class FadingCorrelation { kNone, kJakes };
/// Line-of-sight blockage (a two-state Markov chain per user).
enum class BlockageModel { kNone, kMarkov };
/// How the real render time grows with the server's total load (eq. 7 has
/// none).
enum class RenderContention { kNone, kKnee };
/// How the DTEC's twin estimates each user's channel power gain h_k.
enum class ChannelEstimator { kMean, kLast, kEwma, kFitted, kScored };
/// Where users stand (docs/model.md, "Scenario"): listed = one position of
/// user_positions_m per user; extend_uniform = the listed ones, then users
/// beyond them drawn by placed_user_positions_m.
enum class UserPlacement { kListed, kExtendUniform };
/// Whether B_max and f_max are the cell's (fixed, the paper) or those of
/// resource_reference_users users, scaled to K (docs/model.md, "Resource budgets").
enum class ResourceScaling { kFixed, kPerUser };
/// The controller's per-user delivery guarantee (docs/fairness.md): none
/// (reward only, the paper) or guarantee (starvation bound and delivery
/// floor, enforced by explicit admission).
enum class FairnessMode { kNone, kGuarantee };

/// The physical system: Table II and Section IV-A.
struct SystemConfig {
  int users = 4;                        ///< K
  int frames_per_gop = 16;              ///< F, frames per slot (GoP)
  int tile_rows = 4;                    ///< I
  int tile_cols = 4;                    ///< J  (N = I·J)
  int slots_per_round = 100;            ///< ΔT, slots per DT-update round
  double deadline_s = 0.150;            ///< T_th
  double tx_power_w = 1.0;              ///< P_k
  double bandwidth_max_hz = 10e6;       ///< B_max
  double cpu_max_hz = 15e9;             ///< f_max
  std::array<double, 3> cycles_per_bit = {800, 900, 1000};  ///< c_1, c_2, c_3
  std::array<double, 2> resolution_sd_range = {0.125, 0.25};  ///< r_{k,1} ∈ [lo, hi]
  std::array<double, 2> resolution_hd_range = {0.25, 0.5};    ///< r_{k,2} ∈ [lo, hi]
  double resolution_uhd = 1.0;          ///< r_{k,3}
  double tile_bits_max = 12441600;      ///< b_max (4K tile, bits)
  double tile_bits_th = 460800;         ///< b_th (SD tile, bits)
  double qoe_th = 9.8645;               ///< QoE_{k,th}
  double hfqoe_th = 0.97;               ///< hfQoE_th
  double psnr_epsilon = 1.0;            ///< ε_1
  double compression_ratio = 300;       ///< ω
  double penalty_qoe = 2.0;             ///< ϖ_1
  double penalty_hfqoe = 2.0;           ///< ϖ_2
  double path_loss_exponent = 4.0;      ///< α
  double noise_dbm = -174;              ///< σ² (dBm, or dBm/Hz in psd mode)
  NoiseMode noise_mode = NoiseMode::kTotal;
  double interference_w = 0.0;          ///< I_k
  /// Calibration of eq. 7's workload (docs/model.md): cycles actually spent
  /// per cycle of Σ g_{k,a} c_a. Table II as printed gives ~330 s per GoP.
  double render_workload_scale = 2.65e-4;
  std::array<double, 2> bs_position_m = {0, 0};
  std::vector<std::array<double, 2>> user_positions_m = {{23, 1}, {20, 0}, {10, 5}, {15, 5}};
  /// listed: K ≤ P listed positions, the first K used; extend_uniform: users
  /// beyond the P listed ones drawn (placed_user_positions_m).
  UserPlacement user_placement = UserPlacement::kListed;
  /// Seed of extend_uniform's draws. Its own, not the run seed: seeds of one
  /// setting then differ in fading and drift only, not in geometry.
  std::uint64_t placement_seed = 1;
  FairnessHorizon hfqoe_horizon = FairnessHorizon::kRun;
  int hfqoe_window_slots = 1000;        ///< only for hfqoe_horizon = "window"
  /// Video frame rate (dtec): a slot, one GoP of F frames, lasts
  /// F / frame_rate_hz (0.533 s). The paper gives no rate; the gaze data's
  /// is 30 Hz. Time-correlated worlds (fading, shadowing, blockage, traces)
  /// need it.
  double frame_rate_hz = 30;
  /// fixed: bandwidth_max_hz and cpu_max_hz are the cell's budgets for any
  /// K; per_user: they are the budgets of resource_reference_users users,
  /// and the cell gets K / resource_reference_users times them.
  ResourceScaling resource_scaling = ResourceScaling::kFixed;
  int resource_reference_users = 4;

  double slot_duration_s() const { return frames_per_gop / frame_rate_hz; }
  /// The share of resource_scaling: 1, or K / resource_reference_users.
  double resource_scale() const {
    return resource_scaling == ResourceScaling::kFixed
               ? 1.0
               : static_cast<double>(users) / resource_reference_users;
  }
  /// B_max of the cell (Hz): what every budget check and share uses.
  double bandwidth_budget_hz() const { return bandwidth_max_hz * resource_scale(); }
  /// f_max of the cell (Hz).
  double cpu_budget_hz() const { return cpu_max_hz * resource_scale(); }

  int tiles() const { return tile_rows * tile_cols; }  ///< N
};

/// Gaze data and tiling (docs/gaze.md).
struct GazeConfig {
  GazeSource source = GazeSource::kSynthetic;  ///< synthetic | dataset | cache
  /// For kDataset: Xu et al.'s layout (Gaze_txt_files/pNNN/*.txt).
  std::string dataset_dir;
  std::string cache_file;               ///< for kCache: file written by `dtec gaze build`
  double fov_lon_deg = 100;             ///< FoV width, centred on the head direction
  double fov_lat_deg = 100;             ///< FoV height
  Neighbourhood neighbourhood = Neighbourhood::kChebyshev;  ///< chebyshev | manhattan
  int neighbourhood_radius = 1;         ///< tiles at distance ≤ radius of a gaze tile get level 2
  std::uint64_t synthetic_seed = 2018;  ///< seed of the synthetic data set (fixed, like a real one)
  int synthetic_viewers = 45;           ///< pool size of the in-memory synthetic data set
  int synthetic_videos = 208;
  double synthetic_frame_rate_hz = 30;
  std::array<double, 2> synthetic_video_duration_s = {20, 70};
  // Ranges each synthetic video's viewing behaviour is drawn from (shared by
  // every viewer of the video; the spread between videos makes a
  // concatenated trace non-stationary). docs/gaze.md.
  std::array<double, 2> synthetic_fixation_mean_s = {0.25, 0.50};
  std::array<double, 2> synthetic_explore_prob = {0.30, 0.75};
  std::array<double, 2> synthetic_pursuit_prob = {0.05, 0.35};
  std::array<double, 2> synthetic_gaze_spread_deg = {8, 20};
  std::array<double, 2> synthetic_head_speed_dps = {3, 20};
  std::array<double, 2> synthetic_head_turn_rate_hz = {0.02, 0.15};
};

/// The physical world's drift (docs/model.md). Biases are
/// fractions: real rate = (1 − ρ_R)·R_k (eq. 5), real CPU = (1 − ρ_f)·f_k.
struct WorldConfig {
  ChannelModel channel = ChannelModel::kRayleigh;  ///< rayleigh: h_k ~ Exp(1) every slot (the paper)
  /// rician: each user's K-factor (dB); one value for every user, or one per user.
  std::vector<double> rician_k_factor_db = {7.0};
  FadingCorrelation fading_correlation = FadingCorrelation::kNone;  ///< none | jakes
  double user_speed_mps = 1.0;           ///< jakes, shadowing: the users' speed
  double carrier_frequency_hz = 3.5e9;   ///< jakes: f_D = v·f_c / c
  /// Log-normal shadowing std (dB), one value or one per user; 0 is off.
  std::vector<double> shadowing_std_db = {0.0};
  double shadowing_decorrelation_m = 10.0;  ///< distance over which shadowing decorrelates to 1/e
  BlockageModel blockage = BlockageModel::kNone;  ///< none | markov
  double blockage_clear_mean_s = 10.0;   ///< markov: mean time in line of sight
  double blockage_blocked_mean_s = 1.0;  ///< markov: mean time blocked
  double blockage_attenuation_db = 10.0; ///< markov: extra loss while blocked
  /// trace: a file of `dtec channel generate`; "{seed}" is replaced by the
  /// run's seed. Relative paths are taken from the working directory.
  std::string channel_trace;
  RenderContention render_contention = RenderContention::kNone;  ///< none | knee
  double render_contention_knee = 0.5;   ///< knee: utilisation where the slowdown begins
  double render_contention_slope = 1.0;  ///< knee: extra render time per unit of utilisation beyond it
  double rate_bias_mean = 0.05;          ///< initial regime mean of ρ_R
  double rate_bias_noise_std = 0.01;     ///< stationary std of the slow OU noise
  double rate_bias_reversion = 0.01;     ///< OU mean-reversion per slot
  double rate_regime_rate_per_slot = 2e-4;   ///< per-user regime changes per slot
  std::array<double, 2> rate_regime_range = {0.0, 0.10};  ///< new regime mean ~ U[lo, hi]
  double cpu_bias_mean = 0.05;           ///< initial regime mean of ρ_f
  double cpu_bias_noise_std = 0.01;
  double cpu_bias_reversion = 0.01;
  double cpu_regime_rate_per_slot = 2e-4;    ///< server-wide background-load changes per slot
  std::array<double, 2> cpu_regime_range = {0.0, 0.10};
  double bias_max = 0.9;                 ///< cap on either fraction
};

/// The digital twins (docs/model.md).
struct TwinConfig {
  AttentionPrediction attention_prediction = AttentionPrediction::kPerfect;  ///< perfect | lag
  int attention_lag_slots = 1;           ///< for "lag": the twin sees N_{k,a}(t − lag)
  BiasEstimator bias_estimator = BiasEstimator::kPreviousRound;  ///< previous_round | none | ewma
  /// kEwma: weight w of each slot's feedback, ρ̂ ← ρ̂ + w·(ρ − ρ̂); 1 keeps the last slot's.
  double bias_ewma_weight = 0.5;
  double channel_gain_estimate = 1.0;    ///< twin's h_k: E[h] = 1 for Rayleigh power gain
  /// mean (the paper's twin: Exp(1) around channel_gain_estimate) | last |
  /// ewma | fitted (per user, from the measured gains) | scored (per user,
  /// fitted or Exp(1), whichever predicts the measured gains better:
  /// docs/model.md).
  ChannelEstimator channel_estimator = ChannelEstimator::kMean;
  double channel_ewma_weight = 0.2;      ///< ewma: weight of each slot's measured log-gain
  int channel_window_slots = 1000;       ///< last/ewma/fitted: residuals kept per user
};

/// Per-user fairness: how it is measured and the controller's guarantee
/// (docs/fairness.md).
struct FairnessConfig {
  FairnessMode mode = FairnessMode::kNone;  ///< none | guarantee
  /// Metrics: a user is starved when it goes this many consecutive slots
  /// without a delivery (2 slots = 1.07 s of video at 30 Hz, F = 16).
  int starvation_slots = 2;
  /// guarantee: a user that has gone this many consecutive slots without a
  /// delivery is required in the next one (so no gap exceeds it where the
  /// cell can serve the required users).
  int max_starvation_slots = 2;
  /// guarantee: each user's long-run delivered fraction is held at least at
  /// this fraction of the cell's mean per-user delivered fraction (a
  /// virtual queue per user; one FoV of deficit makes the user required).
  double delivery_floor = 0.9;
  /// guarantee: the largest miss risk dt-opt (and a learner's solve) plans
  /// an overdue user for: its last chance within max_starvation_slots.
  double overdue_miss_risk = 1e-4;
};

/// Baseline policies (docs/model.md).
struct BaselineConfig {
  double twok_resolution = 4.0 / 9.0;    ///< 2560·1440 / (3840·2160)
  double adaptive_margin = 0.10;         ///< avg: twin latency ≤ (1 − margin)·T_th
  /// dt-opt: the miss probability it plans each user for (docs/oracle.md;
  /// chosen on seeds 4–6, 200 rounds, among 2e-4 … 1e-2).
  double dt_opt_miss_risk = 0.003;
};

/// The whole configuration of a run.
struct Config {
  SystemConfig system;
  GazeConfig gaze;
  WorldConfig world;
  TwinConfig twin;
  BaselineConfig baseline;
  FairnessConfig fairness;
  AgentProfiles agent;
  std::string source_name = "<defaults>";  ///< file it came from (for messages)
};

/// The paper's defaults.
Config default_config();

/// The K = c.users positions (m) that the model uses (docs/model.md,
/// "Scenario"). Users 1..min(K, P) stand at the P listed user_positions_m.
/// With extend_uniform, each user k > P stands at distance d ~ U[d_min,
/// d_max] (the listed users' distances from the BS) and angle θ ~ U over the
/// smallest arc around the BS that holds every listed user's angle, both
/// drawn (d, then θ, user by user) from one stream of placement_seed: K = 8's
/// positions are the first eight of K = 16's. std::logic_error for fewer
/// than K positions under listed (validate() rejects that first).
std::vector<std::array<double, 2>> placed_user_positions_m(const SystemConfig& c);

/// Loads and validates a TOML file; keys it omits keep the defaults.
/// Throws InputError naming file, line and key.
Config load_config(const std::string& path);

/// Same, from text; `name` is used in messages.
Config parse_config(std::string_view text, std::string_view name);

/// Applies the keys that `text` sets over `base` (keys it omits keep base's
/// values), with the same checks. A top-level table named `foreign_section`
/// is left to the caller (a reproduction profile keeps its own [reproduce]
/// table in a file that is otherwise a configuration).
Config parse_config_over(Config base, std::string_view text, std::string_view name,
                         std::string_view foreign_section);

/// Applies command-line overrides "section.key=value" (`--set`, in order;
/// a later one wins) over `base`, each checked exactly like the same key in
/// a file, then validates the whole. A value that is not a TOML value is
/// taken as a string. Throws InputError naming the override and the key.
Config apply_overrides(Config base, const std::vector<std::string>& overrides);

/// Cross-field checks (positions per user, ranges ordered, ...).
void validate(const Config& config);

/// The fully resolved configuration as TOML (re-loadable, round-trips).
std::string to_toml(const Config& config);

/// Each choice as the configuration spells it.
std::string_view to_string(FairnessHorizon h);
std::string_view to_string(FairnessMode m);
std::string_view to_string(ResourceScaling s);
std::string_view to_string(NoiseMode m);
std::string_view to_string(GazeSource s);
std::string_view to_string(Neighbourhood n);
std::string_view to_string(AttentionPrediction p);
std::string_view to_string(BiasEstimator e);
std::string_view to_string(ChannelModel m);
std::string_view to_string(FadingCorrelation m);
std::string_view to_string(BlockageModel m);
std::string_view to_string(RenderContention m);
std::string_view to_string(ChannelEstimator m);
/// A per-user list key (one value for all, or one per user): user k's value.
double per_user(const std::vector<double>& values, int user);
std::string_view to_string(UserPlacement p);

}  // namespace dtec
