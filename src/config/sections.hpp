#pragma once
// The configuration's sections, each described once: the single place that
// names a key, its help text (symbol and unit) and its range. The reader
// (toml_reader.hpp) and the writer (toml_writer.hpp) both walk these
// descriptions, so a key cannot be read one way and written another.
// Private to the config module.
#include "dtec/config/config.hpp"
#include "range.hpp"

namespace dtec::config_detail {

/// The words of each enum key, in the enum's order.
inline const Choices kHorizonChoices{"run", "window", "round"};
inline const Choices kNoiseChoices{"total", "psd"};
inline const Choices kGazeSourceChoices{"synthetic", "dataset", "cache"};
inline const Choices kRewardSourceChoices{"twin", "physical", "twin_expected", "twin_hindsight"};
inline const Choices kRewardBaselineChoices{"none", "dt_opt", "dt_opt_measured"};
inline const Choices kStateFeaturesChoices{"twin", "feedback"};
inline const Choices kActionSpaceChoices{"direct", "guided", "residual"};
inline const Choices kDeploymentChoices{"learner", "gated"};
inline const Choices kChannelBeliefChoices{"twin", "last", "ewma", "fitted", "scored"};
inline const Choices kNeighbourhoodChoices{"chebyshev", "manhattan"};
inline const Choices kAttentionPredictionChoices{"perfect", "lag"};
inline const Choices kBiasEstimatorChoices{"previous_round", "none", "ewma"};
inline const Choices kUserPlacementChoices{"listed", "extend_uniform"};
inline const Choices kChannelModelChoices{"rayleigh", "rician", "trace"};
inline const Choices kFadingCorrelationChoices{"none", "jakes"};
inline const Choices kBlockageChoices{"none", "markov"};
inline const Choices kRenderContentionChoices{"none", "knee"};
inline const Choices kChannelEstimatorChoices{"mean", "last", "ewma", "fitted", "scored"};
inline const Choices kResourceScalingChoices{"fixed", "per_user"};
inline const Choices kFairnessModeChoices{"none", "guarantee"};

// One description per section: the single place that names a key, its help
// text (symbol and unit) and its range. Reading and writing both use it.
template <class V, class S>
void describe_system(V& v, S& c) {
  v.field("users", c.users, "K, number of VR users", Range{1, 1024});
  v.field("frames_per_gop", c.frames_per_gop, "F, frames per slot (GoP)", Range{1, 10000});
  v.field("tile_rows", c.tile_rows, "I, tile rows of the FoV", Range{1, 64});
  v.field("tile_cols", c.tile_cols, "J, tile columns of the FoV (N = I*J)", Range{1, 64});
  v.field("slots_per_round", c.slots_per_round, "Delta T, slots per DT-update round",
          Range{1, 1e7});
  v.field("deadline_s", c.deadline_s, "T_th, latency threshold (s)", kPositive);
  v.field("tx_power_w", c.tx_power_w, "P_k, BS transmit power per user (W)", kPositive);
  v.field("bandwidth_max_hz", c.bandwidth_max_hz, "B_max, total bandwidth (Hz)", kPositive);
  v.field("cpu_max_hz", c.cpu_max_hz, "f_max, total edge CPU frequency (Hz)", kPositive);
  v.field("cycles_per_bit", c.cycles_per_bit, "c_1, c_2, c_3, CPU cycles per bit per level",
          kPositive);
  v.field("resolution_sd_range", c.resolution_sd_range, "r_{k,1} range (fraction of 4K)",
          Range{0, 1, true, false});
  v.field("resolution_hd_range", c.resolution_hd_range, "r_{k,2} range (fraction of 4K)",
          Range{0, 1, true, false});
  v.field("resolution_uhd", c.resolution_uhd, "r_{k,3} (fraction of 4K)", Range{0, 1, true, false});
  v.field("tile_bits_max", c.tile_bits_max, "b_max, 4K tile size (bit)", kPositive);
  v.field("tile_bits_th", c.tile_bits_th, "b_th, smallest tile size (bit)", kPositive);
  v.field("qoe_th", c.qoe_th, "QoE_{k,th}", kAny);
  v.field("hfqoe_th", c.hfqoe_th, "hfQoE_th", Range{-kInf, 1});
  v.field("psnr_epsilon", c.psnr_epsilon, "epsilon_1 of eq. 2", kPositive);
  v.field("compression_ratio", c.compression_ratio, "omega, compression ratio", kPositive);
  v.field("penalty_qoe", c.penalty_qoe, "varpi_1, QoE penalty weight", kNonNegative);
  v.field("penalty_hfqoe", c.penalty_hfqoe, "varpi_2, hfQoE penalty weight", kNonNegative);
  v.field("path_loss_exponent", c.path_loss_exponent, "alpha", kPositive);
  v.field("noise_dbm", c.noise_dbm, "sigma^2 (dBm; dBm/Hz when noise_mode = \"psd\")",
          Range{-400, 100});
  v.field("noise_mode", c.noise_mode, "total | psd (sigma^2 scaled by B_k)", kNoiseChoices);
  v.field("interference_w", c.interference_w, "I_k, inter-cell interference (W)", kNonNegative);
  v.field("render_workload_scale", c.render_workload_scale,
          "calibration of eq. 7's workload (docs/model.md)", kPositive);
  v.field("bs_position_m", c.bs_position_m, "BS / edge server position (m)", kAny);
  v.field("user_positions_m", c.user_positions_m,
          "listed user positions (m): users 1..P (one per user unless extend_uniform)", kAny);
  v.field("user_placement", c.user_placement,
          "listed | extend_uniform (users beyond the listed positions drawn)",
          kUserPlacementChoices);
  v.field("placement_seed", c.placement_seed,
          "seed of extend_uniform's positions (fixed: not the run seed)", Range{0, 9.007e15});
  v.field("hfqoe_horizon", c.hfqoe_horizon, "run | window | round (eqs. 9-11)", kHorizonChoices);
  v.field("frame_rate_hz", c.frame_rate_hz, "video frame rate (Hz): a slot lasts F / rate",
          kPositive);
  v.field("hfqoe_window_slots", c.hfqoe_window_slots, "slots of the window horizon",
          Range{1, 1e9});
  v.field("resource_scaling", c.resource_scaling,
          "fixed (B_max, f_max for the cell) | per_user (for resource_reference_users users, "
          "scaled to K)",
          kResourceScalingChoices);
  v.field("resource_reference_users", c.resource_reference_users,
          "per_user: the users B_max and f_max are given for", Range{1, 1024});
}

template <class V, class S>
void describe_gaze(V& v, S& c) {
  v.field("source", c.source, "synthetic | dataset | cache", kGazeSourceChoices);
  v.field("dataset_dir", c.dataset_dir, "Xu et al. CVPR 2018 folder (for source = \"dataset\")",
          Choices{});
  v.field("cache_file", c.cache_file, "file of `dtec gaze build` (for source = \"cache\")",
          Choices{});
  v.field("fov_lon_deg", c.fov_lon_deg, "FoV width (deg)", Range{0, 360, true, false});
  v.field("fov_lat_deg", c.fov_lat_deg, "FoV height (deg)", Range{0, 180, true, false});
  v.field("neighbourhood", c.neighbourhood, "chebyshev | manhattan (level-2 tiles)",
          kNeighbourhoodChoices);
  v.field("neighbourhood_radius", c.neighbourhood_radius, "level-2 radius (tiles)", Range{0, 64});
  v.field("synthetic_seed", c.synthetic_seed,
          "seed of the synthetic data set (the run seed only picks its files)", Range{0, 9.007e15});
  v.field("synthetic_viewers", c.synthetic_viewers, "viewers of the synthetic data set",
          Range{1, 100000});
  v.field("synthetic_videos", c.synthetic_videos, "videos of the synthetic data set",
          Range{1, 100000});
  v.field("synthetic_frame_rate_hz", c.synthetic_frame_rate_hz, "synthetic frame rate (Hz)",
          Range{1, 1000});
  v.field("synthetic_video_duration_s", c.synthetic_video_duration_s,
          "synthetic video length range (s)", Range{0.1, 1e6});
  v.field("synthetic_fixation_mean_s", c.synthetic_fixation_mean_s,
          "range of a video's mean fixation duration (s)", Range{0.01, 10});
  v.field("synthetic_explore_prob", c.synthetic_explore_prob,
          "range of a video's probability that a saccade explores a new region", kUnit);
  v.field("synthetic_pursuit_prob", c.synthetic_pursuit_prob,
          "range of a video's probability of smooth pursuit after a fixation", kUnit);
  v.field("synthetic_gaze_spread_deg", c.synthetic_gaze_spread_deg,
          "range of a video's std of the gaze-in-head offset (deg)", Range{0, 90});
  v.field("synthetic_head_speed_dps", c.synthetic_head_speed_dps,
          "range of a video's head drift speed std (deg/s)", Range{0, 360});
  v.field("synthetic_head_turn_rate_hz", c.synthetic_head_turn_rate_hz,
          "range of a video's rate of large head turns (1/s)", Range{0, 10});
}

template <class V, class S>
void describe_world(V& v, S& c) {
  v.field("channel", c.channel,
          "channel of h_k (world::ChannelProcess): rayleigh | rician | trace", kChannelModelChoices);
  v.field("rician_k_factor_db", c.rician_k_factor_db,
          "rician: K-factor (dB), one value or one per user", Range{-50, 50});
  v.field("fading_correlation", c.fading_correlation,
          "small-scale fading across slots: none | jakes (Gauss-Markov, rho = J0(2 pi f_D T))",
          kFadingCorrelationChoices);
  v.field("user_speed_mps", c.user_speed_mps, "users' speed (m/s): Doppler and shadowing",
          kNonNegative);
  v.field("carrier_frequency_hz", c.carrier_frequency_hz, "f_c (Hz)", kPositive);
  v.field("shadowing_std_db", c.shadowing_std_db,
          "log-normal shadowing std (dB), one value or one per user; 0 = off", Range{0, 30});
  v.field("shadowing_decorrelation_m", c.shadowing_decorrelation_m,
          "shadowing decorrelation distance (m)", kPositive);
  v.field("blockage", c.blockage, "line-of-sight blockage: none | markov (two states)",
          kBlockageChoices);
  v.field("blockage_clear_mean_s", c.blockage_clear_mean_s, "markov: mean unblocked time (s)",
          kPositive);
  v.field("blockage_blocked_mean_s", c.blockage_blocked_mean_s, "markov: mean blocked time (s)",
          kPositive);
  v.field("blockage_attenuation_db", c.blockage_attenuation_db, "markov: loss while blocked (dB)",
          Range{0, 100});
  v.field("channel_trace", c.channel_trace,
          "trace: file of `dtec channel generate` ({seed} = the run's seed)", Choices{});
  v.field("render_contention", c.render_contention,
          "real render time vs total load: none (eq. 7) | knee", kRenderContentionChoices);
  v.field("render_contention_knee", c.render_contention_knee,
          "knee: render utilisation where the slowdown starts", Range{0, 1, false, true});
  v.field("render_contention_slope", c.render_contention_slope,
          "knee: extra render time per unit of utilisation beyond the knee", kNonNegative);
  v.field("rate_bias_mean", c.rate_bias_mean, "initial mean of rho_R (real rate = (1-rho_R) R_k)",
          kUnit);
  v.field("rate_bias_noise_std", c.rate_bias_noise_std, "stationary std of rho_R's slow noise",
          kNonNegative);
  v.field("rate_bias_reversion", c.rate_bias_reversion, "mean reversion of rho_R per slot",
          Range{0, 1, true, false});
  v.field("rate_regime_rate_per_slot", c.rate_regime_rate_per_slot,
          "probability per slot and user of a rate-bias regime change", kUnit);
  v.field("rate_regime_range", c.rate_regime_range, "new rho_R regime mean ~ U[lo, hi]", kUnit);
  v.field("cpu_bias_mean", c.cpu_bias_mean, "initial mean of rho_f (real CPU = (1-rho_f) f_k)",
          kUnit);
  v.field("cpu_bias_noise_std", c.cpu_bias_noise_std, "stationary std of rho_f's slow noise",
          kNonNegative);
  v.field("cpu_bias_reversion", c.cpu_bias_reversion, "mean reversion of rho_f per slot",
          Range{0, 1, true, false});
  v.field("cpu_regime_rate_per_slot", c.cpu_regime_rate_per_slot,
          "probability per slot of a background-load change (server-wide)", kUnit);
  v.field("cpu_regime_range", c.cpu_regime_range, "new rho_f regime mean ~ U[lo, hi]", kUnit);
  v.field("bias_max", c.bias_max, "cap on rho_R and rho_f", Range{0, 1, false, true});
}

template <class V, class S>
void describe_twin(V& v, S& c) {
  v.field("attention_prediction", c.attention_prediction, "perfect | lag",
          kAttentionPredictionChoices);
  v.field("attention_lag_slots", c.attention_lag_slots, "lag of the \"lag\" predictor (slots)",
          Range{1, 1e6});
  v.field("bias_estimator", c.bias_estimator,
          "previous_round (round-mean feedback) | none | ewma (every slot's feedback)",
          kBiasEstimatorChoices);
  v.field("bias_ewma_weight", c.bias_ewma_weight, "ewma: weight of each slot's feedback",
          Range{0, 1, true, false});
  v.field("channel_gain_estimate", c.channel_gain_estimate, "twin's h_k (E[h] = 1)", kPositive);
  v.field("channel_estimator", c.channel_estimator,
          "twin's channel: mean (the paper's Exp(1)) | last | ewma | fitted (measured gains) | "
          "scored (fitted or Exp(1) by log score)",
          kChannelEstimatorChoices);
  v.field("channel_ewma_weight", c.channel_ewma_weight,
          "ewma: weight of each slot's measured log-gain", Range{0, 1, false, true});
  v.field("channel_window_slots", c.channel_window_slots,
          "last | ewma | fitted | scored: residuals kept per user (slots)", Range{10, 1e6});
}

template <class V, class S>
void describe_baseline(V& v, S& c) {
  v.field("twok_resolution", c.twok_resolution, "2K baseline's r at every level (2560*1440/4K)",
          Range{0, 1, true, false});
  v.field("adaptive_margin", c.adaptive_margin,
          "avg baseline: twin latency <= (1 - margin) T_th", Range{0, 1, false, true});
  v.field("dt_opt_miss_risk", c.dt_opt_miss_risk,
          "dt-opt: planned miss probability per user and slot", Range{0, 1, true, true});
}

template <class V, class S>
void describe_fairness(V& v, S& c) {
  v.field("mode", c.mode,
          "none (reward only) | guarantee (starvation bound and delivery floor, by admission)",
          kFairnessModeChoices);
  v.field("starvation_slots", c.starvation_slots,
          "metrics: consecutive slots without a delivery that make a user starved", Range{1, 1e6});
  v.field("max_starvation_slots", c.max_starvation_slots,
          "guarantee: consecutive undelivered slots after which a user is required", Range{1, 1e6});
  v.field("delivery_floor", c.delivery_floor,
          "guarantee: each user's delivered fraction >= this times the cell's mean", kUnit);
  v.field("overdue_miss_risk", c.overdue_miss_risk,
          "guarantee: largest planned miss probability of an overdue user", Range{0, 1, true, true});
}

// A profile's keys, mapped to the parts that own them (agent_config.hpp):
// PER's and SB3's names on the left, the code's on the right.
template <class V, class S>
void describe_agent_profile(V& v, S& c) {
  auto& d = c.ddpg;
  auto& r = c.replay;
  auto& l = c.learner;
  v.field("gamma", d.gamma, "gamma, discount factor", Range{0, 1, false, true});
  v.field("tau", d.tau, "varsigma, Polyak coefficient of the target networks", Range{0, 1, true, false});
  v.field("actor_learning_rate", d.actor_learning_rate, "varrho_chi, actor Adam step", Range{0, 1, true, false});
  v.field("critic_learning_rate", d.critic_learning_rate, "varrho_Q, critic Adam step", Range{0, 1, true, false});
  v.field("hidden_layers", d.hidden_layers, "hidden layers of actor and critic", Range{1, 16});
  v.field("hidden_units", d.hidden_units, "units per hidden layer", Range{1, 8192});
  v.field("batch_size", d.batch_size, "B, mini-batch size", Range{1, 65536});
  v.field("buffer_size", r.capacity, "M, replay capacity (transitions)", Range{1, 1e8});
  v.field("learning_starts", d.learning_starts, "transitions stored before the first update",
          Range{1, 1e9});
  v.field("gradient_steps", l.gradient_steps, "gradient updates per slot", Range{0, 1000});
  v.renamed("train_freq", "gradient_steps", "gradient updates per slot, Stable-Baselines3's name");
  v.field("alpha", r.priority_exponent, "beta_1, degree of prioritisation (PER, FPER)", kUnit);
  v.field("beta", r.importance_exponent, "beta_2, importance-sampling correction (PER, FPER)", kUnit);
  v.field("epsilon", r.priority_epsilon, "epsilon_2 of p = |delta| + epsilon_2 (PER)", Range{1e-12, 1e6});
  v.field("freshness_epsilon", r.freshness_epsilon, "epsilon_3 of p = mu^n |delta| + epsilon_3 (FPER)",
          Range{1e-12, 1e6});
  v.field("mu", r.mu, "mu, freshness discount (FPER)", Range{0, 1, true, false});
  v.field("stratified", r.stratified, "stratified proportional sampling", Choices{});
  v.field("noise_std_start", d.noise_std_start, "Gaussian action noise std at slot 0", kNonNegative);
  v.field("noise_std_end", d.noise_std_end, "Gaussian action noise std after the decay", kNonNegative);
  v.field("noise_decay_slots", d.noise_decay_slots, "slots of the linear noise decay", Range{0, 2e9});
  v.field("reward_scale", d.reward_scale, "critic learns (r - reward_offset) * reward_scale", kPositive);
  v.field("reward_offset", d.reward_offset, "see reward_scale", kAny);
  v.field("max_grad_norm", d.max_grad_norm, "gradient-norm clipping (0: off)", kNonNegative);
  v.field("td3", d.td3, "TD3: two critics (min of targets), delayed actor, smoothed target action",
          Choices{});
  v.field("policy_delay", d.policy_delay, "TD3: critic updates per actor update", Range{1, 1000});
  v.field("target_policy_noise", d.target_policy_noise, "TD3: std of the target action's noise",
          kNonNegative);
  v.field("target_noise_clip", d.target_noise_clip, "TD3: the target noise clipped to +-this",
          kNonNegative);
  v.field("offline_rounds", l.offline_rounds, "offline DDPG: rounds of twin data it trains on",
          Range{1, 1e7});
  v.field("reward_source", l.reward_source,
          "twin (Algorithm 1) | physical | twin_expected | twin_hindsight: the reward the critic learns from",
          kRewardSourceChoices);
  v.field("reward_baseline", l.reward_baseline,
          "none | dt_opt | dt_opt_measured: subtract dt-opt's plan's expected reward on the twin "
          "view, or its reward at the measured gains (needs gamma = 0)",
          kRewardBaselineChoices);
  v.field("state_features", l.state_features,
          "twin (eq. 12) | feedback (eq. 12 and the measured gains, rate bias and delivery age)",
          kStateFeaturesChoices);
  v.field("action_space", l.action_space,
          "direct (the paper's 4K values) | guided (per-user miss risks) | residual (dt-opt + correction)",
          kActionSpaceChoices);
  v.field("guided_miss_risk_range", l.guided_miss_risk_range,
          "guided: miss risks the actor's [-1, 1] spans (log scale)", Range{0, 1, true, true});
  v.field("deployment", l.deployment,
          "learner (always its own action) | gated (dt-opt's plan until its own measures better; "
          "needs reward_baseline = dt_opt_measured)",
          kDeploymentChoices);
  v.field("gate_probe_share", l.gate_probe_share,
          "gated: share of slots executing the plan the gate did not pick", Range{0, 0.5, true, true});
  v.field("gate_window_rounds", l.gate_window_rounds,
          "gated: rounds of paired outcomes the gate tests", Range{2, 100000});
  v.field("gate_hfqoe_margin", l.gate_hfqoe_margin,
          "gated: if above 0, dt-opt's own decision executes while the measured hfQoE is "
          "under system.hfqoe_th plus this (0: no guard)",
          Range{0, 1});
  v.field("channel_belief", l.channel_belief,
          "twin (the DTEC twin's) | last | ewma | fitted | scored: the learner's own estimate "
          "of the channel, from the measured gains",
          kChannelBeliefChoices);
}

template <class V, class S>
void describe_agent(V& v, S& c) {
  v.field("default_profile", c.default_profile, "profile a run uses without --profile",
          Choices(kAgentProfileNames.begin(), kAgentProfileNames.end()));
}

template <class Fn>
void for_each_section(Fn&& fn) {
  fn("system", [](auto& v, auto& c) { describe_system(v, c.system); });
  fn("gaze", [](auto& v, auto& c) { describe_gaze(v, c.gaze); });
  fn("world", [](auto& v, auto& c) { describe_world(v, c.world); });
  fn("twin", [](auto& v, auto& c) { describe_twin(v, c.twin); });
  fn("baseline", [](auto& v, auto& c) { describe_baseline(v, c.baseline); });
  fn("fairness", [](auto& v, auto& c) { describe_fairness(v, c.fairness); });
  fn("agent", [](auto& v, auto& c) { describe_agent(v, c.agent); });
  fn("agent.paper", [](auto& v, auto& c) { describe_agent_profile(v, c.agent.paper); });
  fn("agent.tuned", [](auto& v, auto& c) { describe_agent_profile(v, c.agent.tuned); });
  fn("agent.feedback", [](auto& v, auto& c) { describe_agent_profile(v, c.agent.feedback); });
  fn("agent.gated", [](auto& v, auto& c) { describe_agent_profile(v, c.agent.gated); });
}

}  // namespace dtec::config_detail
