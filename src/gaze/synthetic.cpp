// Synthetic gaze traces in the Xu et al. format: a slowly moving head with
// occasional turns, and the gaze relative to it as fixations, saccades and
// smooth pursuit (model and parameter ranges: docs/gaze.md).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/synthetic.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::gaze {
namespace {

constexpr double kPi = 3.141592653589793;

/// Spread of the head's latitude centre and of a video's salient region
/// (the behaviour ranges themselves are configuration: GazeConfig).
struct VideoShape {
  double head_lat_std_deg[2] = {4, 12};        ///< std of head latitude around its centre
  double head_lat_centre_std_deg = 4;          ///< head latitude centre ~ N(0, this)
  double content_bias_std_deg = 3;             ///< salient region off the head centre ~ N(0, this)
};

/// Ranges of a viewer's personal bias, applied to every video they watch.
struct ViewerRanges {
  double offset_lon_std_deg = 3;    ///< habitual gaze-in-head offset ~ N(0, this)
  double offset_lat_mean_deg = -2;  ///< people look a little below the head axis
  double offset_lat_std_deg = 3;
  double spread_scale[2] = {0.8, 1.25};
  double fixation_scale[2] = {0.8, 1.25};
  double head_scale[2] = {0.7, 1.4};
  double pursuit_scale[2] = {0.6, 1.4};
};

/// Constants of the event model (physiology, not behaviour).
struct EventModel {
  double fixation_log_std = 0.35;  ///< fixation duration = mean · lognormal
  double fixation_min_s = 0.15;
  double fixation_max_s = 0.60;
  double corrective_saccade_std_deg = 2.5;
  double saccade_base_s = 0.020;  ///< main sequence: 20 ms + 2.5 ms/deg
  double saccade_s_per_deg = 0.0025;
  double lat_spread_ratio = 0.7;   ///< gaze spreads less in latitude
  double max_offset_lon_deg = 45;  ///< eye-in-head range; beyond it the eye re-centres
  double max_offset_lat_deg = 35;
  double pursuit_speed_dps[2] = {5, 30};
  double pursuit_duration_s[2] = {0.3, 1.5};
  double jitter_deg = 0.3;        ///< tracker noise and micro-movements
  double head_drift_tau_s = 1.5;  ///< correlation time of the head's drift velocity
  double head_lat_tau_s = 3.0;
  double head_turn_deg[2] = {30, 120};
  double head_turn_peak_dps[2] = {80, 200};
  double head_lat_limit_deg = 85;
  double start_lon_deg = 180;  ///< Xu et al.: every video starts at (180°, 0°)
};

struct VideoBehaviour {
  double fixation_mean_s, explore_prob, pursuit_prob, spread_deg, head_speed_dps, head_turn_rate_hz,
      head_lat_centre_deg, head_lat_std_deg, bias_lon_deg, bias_lat_deg;
};

struct ViewerBias {
  double offset_lon_deg, offset_lat_deg, spread_scale, fixation_scale, head_scale, pursuit_scale;
};

double draw(Rng& rng, const double (&range)[2]) { return rng.uniform(range[0], range[1]); }

/// Stream id of one component of the synthetic data set, derived from the
/// kGazeSynthesis stream id and hashed, so that it is unrelated to the
/// streams of other components and of other (kind, viewer, video).
std::uint64_t stream_of(std::uint64_t kind, std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = static_cast<std::uint64_t>(RngStream::kGazeSynthesis);
  for (const std::uint64_t v : {kind, a, b}) {
    x ^= v + 0x9E3779B97F4A7C15ULL + (x << 6) + (x >> 2);
    x = (x ^ (x >> 31)) * 0xBF58476D1CE4E5B9ULL;
  }
  return x;
}

double draw(Rng& rng, const std::array<double, 2>& range) {
  return rng.uniform(range[0], range[1]);
}

VideoBehaviour video_behaviour(const GazeConfig& c, std::uint64_t seed, int video) {
  const VideoShape r;
  Rng rng(seed, stream_of(1, static_cast<std::uint64_t>(video), 0));
  VideoBehaviour b{};
  b.fixation_mean_s = draw(rng, c.synthetic_fixation_mean_s);
  b.explore_prob = draw(rng, c.synthetic_explore_prob);
  b.pursuit_prob = draw(rng, c.synthetic_pursuit_prob);
  b.spread_deg = draw(rng, c.synthetic_gaze_spread_deg);
  b.head_speed_dps = draw(rng, c.synthetic_head_speed_dps);
  b.head_turn_rate_hz = draw(rng, c.synthetic_head_turn_rate_hz);
  b.head_lat_centre_deg = r.head_lat_centre_std_deg * rng.normal();
  b.head_lat_std_deg = draw(rng, r.head_lat_std_deg);
  b.bias_lon_deg = r.content_bias_std_deg * rng.normal();
  b.bias_lat_deg = r.content_bias_std_deg * rng.normal();
  return b;
}

ViewerBias viewer_bias(std::uint64_t seed, int viewer) {
  const ViewerRanges r;
  Rng rng(seed, stream_of(2, static_cast<std::uint64_t>(viewer), 0));
  ViewerBias b{};
  b.offset_lon_deg = r.offset_lon_std_deg * rng.normal();
  b.offset_lat_deg = r.offset_lat_mean_deg + r.offset_lat_std_deg * rng.normal();
  b.spread_scale = draw(rng, r.spread_scale);
  b.fixation_scale = draw(rng, r.fixation_scale);
  b.head_scale = draw(rng, r.head_scale);
  b.pursuit_scale = draw(rng, r.pursuit_scale);
  return b;
}

/// Two independent standard normals from one Box–Muller step (Rng::normal
/// discards the second; four per frame make this worth it).
void normal_pair(Rng& rng, double& a, double& b) {
  const double rad = std::sqrt(-2.0 * std::log(1.0 - rng.uniform01()));
  const double phi = 2.0 * kPi * rng.uniform01();
  a = rad * std::cos(phi);
  b = rad * std::sin(phi);
}

double lon_to_x(double lon_deg) {
  double x = lon_deg / 360.0;
  x -= std::floor(x);
  return x >= 1.0 ? 0.0 : x;  // -1e-17 / 360 rounds to 1.0 after the floor
}

double lat_to_y(double lat_deg) { return std::clamp((lat_deg + 90.0) / 180.0, 0.0, 1.0); }

enum class Event { kFixation, kSaccade, kPursuit };

/// The per-frame simulation of one (viewer, video).
class Viewing {
public:
  Viewing(const VideoBehaviour& v, const ViewerBias& w, Rng rng, double dt)
      : m_(), rng_(rng), dt_(dt) {
    spread_lon_ = v.spread_deg * w.spread_scale;
    spread_lat_ = spread_lon_ * m_.lat_spread_ratio;
    centre_lon_ = v.bias_lon_deg + w.offset_lon_deg;
    centre_lat_ = v.bias_lat_deg + w.offset_lat_deg;
    fixation_mean_s_ = v.fixation_mean_s * w.fixation_scale;
    explore_prob_ = v.explore_prob;
    pursuit_prob_ = std::min(1.0, v.pursuit_prob * w.pursuit_scale);
    head_sigma_ = v.head_speed_dps * w.head_scale;
    turn_prob_ = v.head_turn_rate_hz * dt;
    lat_centre_ = v.head_lat_centre_deg;
    lat_std_ = v.head_lat_std_deg;
    drift_a_ = std::exp(-dt / m_.head_drift_tau_s);
    lat_b_ = std::exp(-dt / m_.head_lat_tau_s);
    head_lon_ = m_.start_lon_deg;
    off_lon_ = clamp_lon(centre_lon_);
    off_lat_ = clamp_lat(centre_lat_);
    start_fixation();
  }

  GazeSample frame(std::int64_t i) {
    if (i > 0) {
      move_head();
      move_gaze();
    }
    double jx = 0, jy = 0;
    normal_pair(rng_, jx, jy);
    GazeSample s;
    s.frame = i;
    s.head_x = lon_to_x(head_lon_);
    s.head_y = lat_to_y(head_lat_);
    s.gaze_x = lon_to_x(head_lon_ + off_lon_ + m_.jitter_deg * jx);
    s.gaze_y = lat_to_y(head_lat_ + off_lat_ + m_.jitter_deg * jy);
    return s;
  }

private:
  double clamp_lon(double d) const {
    return std::clamp(d, -m_.max_offset_lon_deg, m_.max_offset_lon_deg);
  }
  double clamp_lat(double d) const {
    return std::clamp(d, -m_.max_offset_lat_deg, m_.max_offset_lat_deg);
  }

  void move_head() {
    double n1 = 0, n2 = 0;
    normal_pair(rng_, n1, n2);
    // Exact Ornstein–Uhlenbeck steps: smooth drift of the longitude
    // velocity, latitude pulled back towards its centre near the equator.
    drift_ = drift_ * drift_a_ + head_sigma_ * std::sqrt(1.0 - drift_a_ * drift_a_) * n1;
    double turn_v = 0;
    if (turn_left_s_ > 0) {
      const double t = turn_dur_s_ - turn_left_s_;
      turn_v = turn_deg_ / turn_dur_s_ * (1.0 - std::cos(2.0 * kPi * t / turn_dur_s_));
      turn_left_s_ -= dt_;
    } else if (rng_.bernoulli(turn_prob_)) {
      turn_deg_ = draw(rng_, m_.head_turn_deg) * (rng_.bernoulli(0.5) ? 1.0 : -1.0);
      turn_dur_s_ = 2.0 * std::abs(turn_deg_) / draw(rng_, m_.head_turn_peak_dps);
      turn_left_s_ = turn_dur_s_;
    }
    const double dlon = (drift_ + turn_v) * dt_;
    head_lon_ = std::fmod(head_lon_ + dlon + 360.0, 360.0);
    head_lat_ = lat_centre_ + (head_lat_ - lat_centre_) * lat_b_ +
                lat_std_ * std::sqrt(1.0 - lat_b_ * lat_b_) * n2;
    head_lat_ = std::clamp(head_lat_, -m_.head_lat_limit_deg, m_.head_lat_limit_deg);
    // Fixation and pursuit are anchored in the world (the vestibulo-ocular
    // reflex): the head moving shifts the gaze within the FoV.
    if (event_ != Event::kSaccade) {
      off_lon_ -= dlon;
      off_lat_ -= head_lat_ - prev_head_lat_;
    }
    prev_head_lat_ = head_lat_;
  }

  void move_gaze() {
    event_left_s_ -= dt_;
    switch (event_) {
      case Event::kFixation:
        if (event_left_s_ <= 0 || out_of_range()) next_after_fixation();
        break;
      case Event::kPursuit:
        off_lon_ += pursuit_v_lon_ * dt_;
        off_lat_ += pursuit_v_lat_ * dt_;
        if (event_left_s_ <= 0 || out_of_range()) start_saccade(true);
        break;
      case Event::kSaccade: {
        const double frac = std::min(1.0, 1.0 - event_left_s_ / saccade_dur_s_);
        off_lon_ = sacc_from_lon_ + (sacc_to_lon_ - sacc_from_lon_) * frac;
        off_lat_ = sacc_from_lat_ + (sacc_to_lat_ - sacc_from_lat_) * frac;
        if (event_left_s_ <= 0) start_fixation();
        break;
      }
    }
  }

  bool out_of_range() const {
    return std::abs(off_lon_) > m_.max_offset_lon_deg || std::abs(off_lat_) > m_.max_offset_lat_deg;
  }

  void next_after_fixation() {
    if (out_of_range()) {
      start_saccade(true);  // re-centre
    } else if (rng_.bernoulli(pursuit_prob_)) {
      start_pursuit();
    } else {
      start_saccade(rng_.bernoulli(explore_prob_));
    }
  }

  void start_fixation() {
    event_ = Event::kFixation;
    const double ln =
        m_.fixation_log_std * rng_.normal() - 0.5 * m_.fixation_log_std * m_.fixation_log_std;
    event_left_s_ =
        std::clamp(fixation_mean_s_ * std::exp(ln), m_.fixation_min_s, m_.fixation_max_s);
  }

  void start_saccade(bool explore) {
    event_ = Event::kSaccade;
    sacc_from_lon_ = off_lon_;
    sacc_from_lat_ = off_lat_;
    double n1 = 0, n2 = 0;
    normal_pair(rng_, n1, n2);
    if (explore) {
      sacc_to_lon_ = clamp_lon(centre_lon_ + spread_lon_ * n1);
      sacc_to_lat_ = clamp_lat(centre_lat_ + spread_lat_ * n2);
    } else {
      sacc_to_lon_ = clamp_lon(off_lon_ + m_.corrective_saccade_std_deg * n1);
      sacc_to_lat_ = clamp_lat(off_lat_ + m_.corrective_saccade_std_deg * n2);
    }
    const double amp = std::hypot(sacc_to_lon_ - sacc_from_lon_, sacc_to_lat_ - sacc_from_lat_);
    saccade_dur_s_ = m_.saccade_base_s + m_.saccade_s_per_deg * amp;
    event_left_s_ = saccade_dur_s_;
  }

  void start_pursuit() {
    event_ = Event::kPursuit;
    const double speed = draw(rng_, m_.pursuit_speed_dps);
    // Objects in 360° videos mostly move horizontally.
    const double dir = 0.5 * rng_.normal() + (rng_.bernoulli(0.5) ? 0.0 : kPi);
    pursuit_v_lon_ = speed * std::cos(dir);
    pursuit_v_lat_ = speed * std::sin(dir);
    event_left_s_ = draw(rng_, m_.pursuit_duration_s);
  }

  const EventModel m_;
  Rng rng_;
  double dt_;
  double spread_lon_ = 0, spread_lat_ = 0, centre_lon_ = 0, centre_lat_ = 0;
  double fixation_mean_s_ = 0, explore_prob_ = 0, pursuit_prob_ = 0;
  double head_sigma_ = 0, turn_prob_ = 0, lat_centre_ = 0, lat_std_ = 0, drift_a_ = 0, lat_b_ = 0;
  double head_lon_ = 0, head_lat_ = 0, prev_head_lat_ = 0, drift_ = 0;
  double turn_deg_ = 0, turn_dur_s_ = 1, turn_left_s_ = 0;
  Event event_ = Event::kFixation;
  double event_left_s_ = 0, saccade_dur_s_ = 1;
  double off_lon_ = 0, off_lat_ = 0;
  double sacc_from_lon_ = 0, sacc_from_lat_ = 0, sacc_to_lon_ = 0, sacc_to_lat_ = 0;
  double pursuit_v_lon_ = 0, pursuit_v_lat_ = 0;
};

void check_synthetic_config(const GazeConfig& c) {
  if (!(c.synthetic_frame_rate_hz > 0) || !std::isfinite(c.synthetic_frame_rate_hz)) {
    throw InputError("gaze.synthetic_frame_rate_hz: expected a positive number, got " +
                     std::to_string(c.synthetic_frame_rate_hz));
  }
  const auto& d = c.synthetic_video_duration_s;
  if (!(d[0] > 0) || !(d[0] <= d[1]) || !std::isfinite(d[1])) {
    throw InputError("gaze.synthetic_video_duration_s: expected 0 < lo <= hi, got [" +
                     std::to_string(d[0]) + ", " + std::to_string(d[1]) + "]");
  }
}

/// `prefix` + `index` zero-padded to max(3, digits of `count`) ("p001",
/// "v208"): the width grows with the count so that list_dataset's name
/// order stays index order, which build_synthetic_trace relies on.
std::string synthetic_name(char prefix, int index, int count) {
  const int width = std::max(3, static_cast<int>(std::to_string(count).size()));
  return fmt::format("{}{:0{}}", prefix, index, width);
}

}  // namespace

std::vector<GazeSample> synthesize_video(const GazeConfig& config, std::uint64_t seed, int viewer,
                                         int video) {
  check_synthetic_config(config);
  if (viewer < 1 || video < 1) {
    throw InputError("synthesize_video: viewer and video are 1-based, got viewer " +
                     std::to_string(viewer) + ", video " + std::to_string(video));
  }
  const double fr = config.synthetic_frame_rate_hz;
  Rng rng(seed,
          stream_of(3, static_cast<std::uint64_t>(viewer), static_cast<std::uint64_t>(video)));
  const double duration =
      rng.uniform(config.synthetic_video_duration_s[0], config.synthetic_video_duration_s[1]);
  const auto frames = std::max<std::int64_t>(1, std::llround(duration * fr));
  Viewing viewing(video_behaviour(config, seed, video), viewer_bias(seed, viewer), rng, 1.0 / fr);
  std::vector<GazeSample> out(static_cast<std::size_t>(frames));
  for (std::int64_t i = 0; i < frames; ++i) out[static_cast<std::size_t>(i)] = viewing.frame(i);
  return out;
}

void write_synthetic_dataset(const std::filesystem::path& dir, const GazeConfig& config,
                             int viewers, int videos, std::uint64_t seed) {
  if (viewers < 1 || videos < 1) {
    throw InputError("synthetic data set: viewers and videos must be >= 1, got " +
                     std::to_string(viewers) + " x " + std::to_string(videos));
  }
  check_synthetic_config(config);
  const std::filesystem::path root = dir / "Gaze_txt_files";
  for (int p = 1; p <= viewers; ++p) {
    const std::filesystem::path vdir = root / synthetic_name('p', p, viewers);
    std::error_code ec;
    std::filesystem::create_directories(vdir, ec);
    if (ec) throw InputError(vdir.string() + ": cannot create directory (" + ec.message() + ")");
    for (int v = 1; v <= videos; ++v) {
      write_gaze_file(vdir / (synthetic_name('v', v, videos) + ".txt"),
                      synthesize_video(config, seed, p, v), config.synthetic_frame_rate_hz);
    }
  }
}

}  // namespace dtec::gaze
