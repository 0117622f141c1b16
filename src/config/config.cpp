#include "dtec/config/config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Allowed interval of a numeric key.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? v <= lo : v < lo) return false;
    if (hi_open ? v >= hi : v > hi) return false;
    return true;
  }
  std::string text() const {
    auto num = [](double x) {
      if (x == kInf) return std::string("inf");
      if (x == -kInf) return std::string("-inf");
      return fmt::format("{}", x);
    };
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi), hi_open ? ")" : "]");
  }
};
const Range kPositive{0, kInf, true, false};
const Range kNonNegative{0, kInf, false, false};
const Range kUnit{0, 1, false, false};
const Range kAny{};

using Choices = std::vector<std::string_view>;

/// Reads one section strictly: each field() consumes its key; finish()
/// rejects what was not consumed.
class Reader {
public:
  /// `with_lines`: messages name file:line (a file); else only `file` (a
  /// `--set` override, whose one-line document has no lines worth naming).
  Reader(const toml::table* table, std::string section, std::string file, bool with_lines)
      : table_(table), section_(std::move(section)), file_(std::move(file)),
        with_lines_(with_lines) {}

  template <class Int>
    requires(std::is_integral_v<Int> && !std::is_same_v<Int, bool>)
  void field(std::string_view key, Int& value, std::string_view /*help*/, Range range) {
    const toml::node* node = take(key);
    if (!node) return;
    auto v = node->value_exact<std::int64_t>();
    if (!v || !range.contains(static_cast<double>(*v))) {
      fail(node, key, "an integer in " + range.text(), describe(*node));
    }
    value = static_cast<Int>(*v);
  }

  void field(std::string_view key, double& value, std::string_view /*help*/, Range range) {
    const toml::node* node = take(key);
    if (!node) return;
    value = number(node, key, range, "a number in " + range.text());
  }

  void field(std::string_view key, std::string& value, std::string_view /*help*/,
             const Choices& choices) {
    const toml::node* node = take(key);
    if (!node) return;
    auto v = node->value_exact<std::string>();
    std::string expected = choices.empty() ? "a string" : "one of " + join(choices);
    if (!v) fail(node, key, expected, describe(*node));
    if (!choices.empty()) {
      bool ok = false;
      for (auto c : choices) ok = ok || (*v == c);
      if (!ok) fail(node, key, expected, "\"" + *v + "\"");
    }
    value = *v;
  }

  void field(std::string_view key, bool& value, std::string_view /*help*/, const Choices&) {
    const toml::node* node = take(key);
    if (!node) return;
    auto v = node->value_exact<bool>();
    if (!v) fail(node, key, "true or false", describe(*node));
    value = *v;
  }

  /// Child tables of this section are described as sections of their own.
  void skip(std::string_view key) { used_.insert(std::string(key)); }

  template <std::size_t N>
  void field(std::string_view key, std::array<double, N>& value, std::string_view /*help*/,
             Range range) {
    const toml::node* node = take(key);
    if (!node) return;
    const std::string expected = fmt::format("an array of {} numbers in {}", N, range.text());
    const toml::array* arr = node->as_array();
    if (!arr || arr->size() != N) fail(node, key, expected, describe(*node));
    for (std::size_t i = 0; i < N; ++i) value[i] = number(arr->get(i), key, range, expected);
  }

  void field(std::string_view key, std::vector<std::array<double, 2>>& value,
             std::string_view /*help*/, Range range) {
    const toml::node* node = take(key);
    if (!node) return;
    const std::string expected = "a non-empty array of [x, y] pairs of numbers";
    const toml::array* arr = node->as_array();
    if (!arr || arr->empty()) fail(node, key, expected, describe(*node));
    std::vector<std::array<double, 2>> out;
    for (const toml::node& item : *arr) {
      const toml::array* pair = item.as_array();
      if (!pair || pair->size() != 2) fail(&item, key, expected, describe(item));
      out.push_back({number(pair->get(0), key, range, expected),
                     number(pair->get(1), key, range, expected)});
    }
    value = std::move(out);
  }

  template <class Enum>
    requires std::is_enum_v<Enum>
  void field(std::string_view key, Enum& value, std::string_view help, const Choices& choices) {
    std::string text(choices.at(static_cast<std::size_t>(value)));
    field(key, text, help, choices);
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (choices[i] == text) value = static_cast<Enum>(i);
    }
  }

  void finish() const {
    if (!table_) return;
    for (const auto& [k, node] : *table_) {
      if (!used_.contains(std::string(k.str()))) {
        throw InputError(fmt::format("{}: unknown key '{}.{}'", where(&node), section_, k.str()));
      }
    }
  }

private:
  const toml::node* take(std::string_view key) {
    used_.insert(std::string(key));
    return table_ ? table_->get(key) : nullptr;
  }
  double number(const toml::node* node, std::string_view key, Range range,
                const std::string& expected) {
    std::optional<double> v;
    if (node) {
      if (auto i = node->value_exact<std::int64_t>()) v = static_cast<double>(*i);
      if (auto d = node->value_exact<double>()) v = *d;
    }
    if (!v || !range.contains(*v)) fail(node, key, expected, node ? describe(*node) : "nothing");
    return *v;
  }
  [[noreturn]] void fail(const toml::node* node, std::string_view key, const std::string& expected,
                         const std::string& got) const {
    throw InputError(
        fmt::format("{}: {}.{}: expected {}, got {}", where(node), section_, key, expected, got));
  }
  std::string where(const toml::node* node) const {
    if (!with_lines_) return file_;
    return fmt::format("{}:{}", file_, node ? node->source().begin.line : 0);
  }
  static std::string describe(const toml::node& node) {
    std::ostringstream ss;
    if (node.is_table()) return "a table";
    if (node.is_array()) return "an array";
    node.visit([&](auto&& n) {
      if constexpr (toml::is_string<decltype(n)>) {
        ss << '"' << n.get() << '"';
      } else if constexpr (toml::is_value<decltype(n)>) {
        ss << n.get();
      }
    });
    return ss.str();
  }
  static std::string join(const Choices& c) {
    std::string s;
    for (std::size_t i = 0; i < c.size(); ++i) s += (i ? ", \"" : "\"") + std::string(c[i]) + "\"";
    return s;
  }

  const toml::table* table_;
  std::string section_;
  std::string file_;
  bool with_lines_;
  std::set<std::string> used_;
};

/// Writes one section as TOML, each key with its help text.
class Writer {
public:
  explicit Writer(std::string& out) : out_(out) {}
  void begin(std::string_view section) { out_ += fmt::format("\n[{}]\n", section); }

  template <class Int>
    requires(std::is_integral_v<Int> && !std::is_same_v<Int, bool>)
  void field(std::string_view key, const Int& v, std::string_view help, Range) {
    line(key, fmt::format("{}", v), help);
  }
  void field(std::string_view key, const double& v, std::string_view help, Range) {
    line(key, num(v), help);
  }
  void field(std::string_view key, const std::string& v, std::string_view help, const Choices&) {
    line(key, quoted(v), help);
  }
  void field(std::string_view key, const bool& v, std::string_view help, const Choices&) {
    line(key, v ? "true" : "false", help);
  }
  template <std::size_t N>
  void field(std::string_view key, const std::array<double, N>& v, std::string_view help, Range) {
    std::string s = "[";
    for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + num(v[i]);
    line(key, s + "]", help);
  }
  void field(std::string_view key, const std::vector<std::array<double, 2>>& v,
             std::string_view help, Range) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      s += (i ? ", [" : "[") + num(v[i][0]) + ", " + num(v[i][1]) + "]";
    }
    line(key, s + "]", help);
  }
  template <class Enum>
    requires std::is_enum_v<Enum>
  void field(std::string_view key, const Enum& v, std::string_view help, const Choices& choices) {
    line(key, quoted(std::string(choices.at(static_cast<std::size_t>(v)))), help);
  }
  void finish() const {}

private:
  static std::string num(double v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }
  /// A TOML basic string: quote and backslash escaped, and the control
  /// characters TOML forbids unescaped (all but tab, U+007F included) as
  /// \uXXXX, so that a path read from an escaped string writes back as one.
  static std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        q += '\\';
        q += c;
      } else if ((u < 0x20 && c != '\t') || u == 0x7F) {
        q += fmt::format("\\u{:04X}", u);
      } else {
        q += c;
      }
    }
    return q + "\"";
  }
  void line(std::string_view key, const std::string& value, std::string_view help) {
    out_ += fmt::format("{} = {}", key, value);
    if (!help.empty()) out_ += fmt::format("  # {}", help);
    out_ += "\n";
  }
  std::string& out_;
};

const Choices kHorizonChoices{"run", "window", "round"};
const Choices kNoiseChoices{"total", "psd"};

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
  v.field("user_positions_m", c.user_positions_m, "user positions (m), one per user", kAny);
  v.field("hfqoe_horizon", c.hfqoe_horizon, "run | window | round (eqs. 9-11)", kHorizonChoices);
  v.field("hfqoe_window_slots", c.hfqoe_window_slots, "slots of the window horizon",
          Range{1, 1e9});
}

template <class V, class S>
void describe_gaze(V& v, S& c) {
  v.field("source", c.source, "synthetic | dataset | cache", Choices{"synthetic", "dataset", "cache"});
  v.field("dataset_dir", c.dataset_dir, "Xu et al. CVPR 2018 folder (for source = \"dataset\")",
          Choices{});
  v.field("cache_file", c.cache_file, "file of `dtec gaze build` (for source = \"cache\")",
          Choices{});
  v.field("fov_lon_deg", c.fov_lon_deg, "FoV width (deg)", Range{0, 360, true, false});
  v.field("fov_lat_deg", c.fov_lat_deg, "FoV height (deg)", Range{0, 180, true, false});
  v.field("neighbourhood", c.neighbourhood, "chebyshev | manhattan (level-2 tiles)",
          Choices{"chebyshev", "manhattan"});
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
          Choices{"perfect", "lag"});
  v.field("attention_lag_slots", c.attention_lag_slots, "lag of the \"lag\" predictor (slots)",
          Range{1, 1e6});
  v.field("bias_estimator", c.bias_estimator, "previous_round | none",
          Choices{"previous_round", "none"});
  v.field("channel_gain_estimate", c.channel_gain_estimate, "twin's h_k (E[h] = 1)", kPositive);
}

template <class V, class S>
void describe_baseline(V& v, S& c) {
  v.field("twok_resolution", c.twok_resolution, "2K baseline's r at every level (2560*1440/4K)",
          Range{0, 1, true, false});
  v.field("adaptive_margin", c.adaptive_margin,
          "avg baseline: twin latency <= (1 - margin) T_th", Range{0, 1, false, true});
}

template <class V, class S>
void describe_agent_profile(V& v, S& c) {
  v.field("gamma", c.gamma, "gamma, discount factor", Range{0, 1, false, true});
  v.field("tau", c.tau, "varsigma, Polyak coefficient of the target networks", Range{0, 1, true, false});
  v.field("actor_learning_rate", c.actor_learning_rate, "varrho_chi, actor Adam step", Range{0, 1, true, false});
  v.field("critic_learning_rate", c.critic_learning_rate, "varrho_Q, critic Adam step", Range{0, 1, true, false});
  v.field("hidden_layers", c.hidden_layers, "hidden layers of actor and critic", Range{1, 16});
  v.field("hidden_units", c.hidden_units, "units per hidden layer", Range{1, 8192});
  v.field("batch_size", c.batch_size, "B, mini-batch size", Range{1, 65536});
  v.field("buffer_size", c.buffer_size, "M, replay capacity (transitions)", Range{1, 1e8});
  v.field("learning_starts", c.learning_starts, "transitions stored before the first update",
          Range{1, 1e9});
  v.field("train_freq", c.train_freq, "gradient updates per slot", Range{0, 1000});
  v.field("alpha", c.alpha, "beta_1, degree of prioritisation (PER, FPER)", kUnit);
  v.field("beta", c.beta, "beta_2, importance-sampling correction (PER, FPER)", kUnit);
  v.field("epsilon", c.epsilon, "epsilon_2 of p = |delta| + epsilon_2 (PER)", Range{1e-12, 1e6});
  v.field("freshness_epsilon", c.freshness_epsilon, "epsilon_3 of p = mu^n |delta| + epsilon_3 (FPER)",
          Range{1e-12, 1e6});
  v.field("mu", c.mu, "mu, freshness discount (FPER)", Range{0, 1, true, false});
  v.field("stratified", c.stratified, "stratified proportional sampling", Choices{});
  v.field("noise_std_start", c.noise_std_start, "Gaussian action noise std at slot 0", kNonNegative);
  v.field("noise_std_end", c.noise_std_end, "Gaussian action noise std after the decay", kNonNegative);
  v.field("noise_decay_slots", c.noise_decay_slots, "slots of the linear noise decay", Range{0, 2e9});
  v.field("reward_scale", c.reward_scale, "critic learns (r - reward_offset) * reward_scale", kPositive);
  v.field("reward_offset", c.reward_offset, "see reward_scale", kAny);
  v.field("max_grad_norm", c.max_grad_norm, "gradient-norm clipping (0: off)", kNonNegative);
  v.field("offline_rounds", c.offline_rounds, "offline DDPG: rounds of twin data it trains on",
          Range{1, 1e7});
  v.field("reward_source", c.reward_source,
          "twin (Algorithm 1) | physical: the reward the critic learns from",
          Choices{"twin", "physical"});
}

template <class V, class S>
void describe_agent(V& v, S& c) {
  v.field("default_profile", c.default_profile, "profile a run uses without --profile",
          Choices{"paper", "tuned"});
}

template <class Fn>
void for_each_section(Fn&& fn) {
  fn("system", [](auto& v, auto& c) { describe_system(v, c.system); });
  fn("gaze", [](auto& v, auto& c) { describe_gaze(v, c.gaze); });
  fn("world", [](auto& v, auto& c) { describe_world(v, c.world); });
  fn("twin", [](auto& v, auto& c) { describe_twin(v, c.twin); });
  fn("baseline", [](auto& v, auto& c) { describe_baseline(v, c.baseline); });
  fn("agent", [](auto& v, auto& c) { describe_agent(v, c.agent); });
  fn("agent.paper", [](auto& v, auto& c) { describe_agent_profile(v, c.agent.paper); });
  fn("agent.tuned", [](auto& v, auto& c) { describe_agent_profile(v, c.agent.tuned); });
}

void check(bool ok, const Config& c, const std::string& what) {
  if (!ok) throw InputError(c.source_name + ": " + what);
}

}  // namespace

std::string_view to_string(FairnessHorizon h) { return kHorizonChoices.at(static_cast<int>(h)); }
std::string_view to_string(NoiseMode m) { return kNoiseChoices.at(static_cast<int>(m)); }

Config default_config() {
  Config c;
  // The profile that learns on the DTEC environment (docs/learning.md).
  c.agent.tuned.actor_learning_rate = 1e-4;
  c.agent.tuned.critic_learning_rate = 1e-3;
  c.agent.tuned.gamma = 0.0;
  c.agent.tuned.reward_offset = 50.0;
  c.agent.tuned.reward_scale = 0.1;
  c.agent.tuned.noise_std_start = 0.1;
  c.agent.tuned.noise_std_end = 0.02;
  c.agent.tuned.noise_decay_slots = 20000;
  c.agent.tuned.reward_source = "physical";
  return c;
}

const AgentConfig& AgentProfiles::profile(std::string_view name) const {
  if (name == "paper") return paper;
  if (name == "tuned") return tuned;
  throw InputError("unknown agent profile '" + std::string(name) + "' (expected paper or tuned)");
}

Config parse_config(std::string_view text, std::string_view name) {
  return parse_config_over(default_config(), text, name, {});
}

namespace {

/// Sets the keys that `text` names in `config`, checking each as its
/// section describes it; no cross-field validation (that runs once, after
/// every layer). `with_lines`: see Reader.
void overlay(Config& config, std::string_view text, std::string_view name,
             std::string_view foreign_section, bool with_lines) {
  toml::table root;
  try {
    root = toml::parse(text, std::string(name));
  } catch (const toml::parse_error& e) {
    throw InputError(with_lines ? fmt::format("{}:{}: invalid TOML: {}", name,
                                              e.source().begin.line, e.description())
                                : fmt::format("{}: invalid TOML value: {}", name, e.description()));
  }
  // An empty file is far more often a failed copy or a wrong path than a
  // wish for every default; configs/paper.toml states the defaults.
  if (root.empty()) {
    throw InputError(fmt::format("{}: empty configuration (no section or key); expected TOML "
                                 "such as configs/paper.toml",
                                 name));
  }
  std::set<std::string> known;
  std::vector<std::string> sections;
  for_each_section([&](std::string_view section, auto) { sections.emplace_back(section); });
  auto where = [&](const toml::node& node) {
    return with_lines ? fmt::format("{}:{}", name, node.source().begin.line) : std::string(name);
  };
  for_each_section([&](std::string_view section, auto describe) {
    known.insert(std::string(section.substr(0, section.find('.'))));
    const toml::node* node = root.at_path(section).node();
    if (node && !node->is_table()) {
      throw InputError(fmt::format("{}: [{}] must be a table", where(*node), section));
    }
    Reader reader(node ? node->as_table() : nullptr, std::string(section), std::string(name),
                  with_lines);
    for (const std::string& child : sections) {
      if (child.size() > section.size() && child.starts_with(section) &&
          child[section.size()] == '.') {
        reader.skip(std::string_view(child).substr(section.size() + 1));
      }
    }
    describe(reader, config);
    reader.finish();
  });
  for (const auto& [k, node] : root) {
    if (!foreign_section.empty() && k.str() == foreign_section) continue;
    if (!known.contains(std::string(k.str()))) {
      throw InputError(fmt::format("{}: unknown section or key '{}'", where(node), k.str()));
    }
  }
}

/// A `--set` value as a TOML value: itself where it is one (numbers,
/// booleans, arrays, quoted strings, nan, inf), else a bare word taken as a
/// string (`--set gaze.source=dataset`).
std::string toml_value(std::string_view value) {
  try {
    const toml::table t = toml::parse("v = " + std::string(value));
    if (t.size() == 1 && t.contains("v")) return std::string(value);
  } catch (const toml::parse_error&) {
  }
  std::ostringstream q;
  q << toml::value<std::string>(std::string(value));
  return q.str();
}

}  // namespace

Config parse_config_over(Config config, std::string_view text, std::string_view name,
                         std::string_view foreign_section) {
  config.source_name = std::string(name);
  overlay(config, text, name, foreign_section, true);
  validate(config);
  return config;
}

Config apply_overrides(Config config, const std::vector<std::string>& overrides) {
  for (const std::string& item : overrides) {
    const std::string name = "--set " + item;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::size_t dot = key.rfind('.');
    const bool bare = key.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_.") == std::string::npos;
    if (eq == std::string::npos || !bare || dot == std::string::npos || dot == 0 ||
        dot + 1 == key.size() || key.starts_with('.') || key.find("..") != std::string::npos) {
      throw InputError(fmt::format("{}: expected section.key=value (e.g. system.users=8)", name));
    }
    const std::string value = item.substr(eq + 1);
    if (value.empty()) throw InputError(fmt::format("{}: {}: expected a value after '='", name, key));
    overlay(config,
            fmt::format("[{}]\n{} = {}\n", key.substr(0, dot), key.substr(dot + 1),
                        toml_value(value)),
            name, {}, false);
  }
  if (!overrides.empty()) {
    config.source_name += " with --set";
    validate(config);
  }
  return config;
}

Config load_config(const std::string& path) { return parse_config(read_file(path), path); }

void validate(const Config& c) {
  const SystemConfig& s = c.system;
  check(static_cast<int>(s.user_positions_m.size()) >= s.users, c,
        fmt::format("system.user_positions_m has {} entries but system.users = {}: give one "
                    "position per user",
                    s.user_positions_m.size(), s.users));
  for (std::size_t k = 0; k < static_cast<std::size_t>(s.users); ++k) {
    const double dx = s.user_positions_m[k][0] - s.bs_position_m[0];
    const double dy = s.user_positions_m[k][1] - s.bs_position_m[1];
    check(std::hypot(dx, dy) > 0, c,
          fmt::format("system.user_positions_m[{}] is at the BS position: distance must be > 0", k));
  }
  check(s.resolution_sd_range[0] <= s.resolution_sd_range[1], c,
        "system.resolution_sd_range: expected lo <= hi");
  check(s.resolution_hd_range[0] <= s.resolution_hd_range[1], c,
        "system.resolution_hd_range: expected lo <= hi");
  check(s.tile_bits_th <= s.tile_bits_max, c, "system.tile_bits_th: expected <= tile_bits_max");
  check(c.world.rate_regime_range[0] <= c.world.rate_regime_range[1], c,
        "world.rate_regime_range: expected lo <= hi");
  check(c.world.cpu_regime_range[0] <= c.world.cpu_regime_range[1], c,
        "world.cpu_regime_range: expected lo <= hi");
  check(c.gaze.synthetic_video_duration_s[0] <= c.gaze.synthetic_video_duration_s[1], c,
        "gaze.synthetic_video_duration_s: expected lo <= hi");
  for (const auto& [name, r] : {std::pair{"synthetic_fixation_mean_s", c.gaze.synthetic_fixation_mean_s},
                                 std::pair{"synthetic_explore_prob", c.gaze.synthetic_explore_prob},
                                 std::pair{"synthetic_pursuit_prob", c.gaze.synthetic_pursuit_prob},
                                 std::pair{"synthetic_gaze_spread_deg", c.gaze.synthetic_gaze_spread_deg},
                                 std::pair{"synthetic_head_speed_dps", c.gaze.synthetic_head_speed_dps},
                                 std::pair{"synthetic_head_turn_rate_hz", c.gaze.synthetic_head_turn_rate_hz}}) {
    check(r[0] <= r[1], c, fmt::format("gaze.{}: expected lo <= hi", name));
  }
  check(c.gaze.source != "dataset" || !c.gaze.dataset_dir.empty(), c,
        "gaze.dataset_dir: required when gaze.source = \"dataset\"");
  check(c.gaze.source != "cache" || !c.gaze.cache_file.empty(), c,
        "gaze.cache_file: required when gaze.source = \"cache\"");
}

std::string to_toml(const Config& config) {
  std::string out = "# dtec configuration, fully resolved\n";
  for_each_section([&](std::string_view section, auto describe) {
    Writer writer(out);
    writer.begin(section);
    describe(writer, config);
  });
  return out;
}

}  // namespace dtec
