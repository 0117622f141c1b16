// The trace world's channel: a recorded ns-3 channel replayed slot by slot
// (docs/channel-traces.md).
#include "dtec/world/trace_channel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "dtec/model/equations.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/util/error.hpp"
#include "dtec/world/channel_trace.hpp"

namespace dtec::world {

double equal_bits_gain(double snr, std::span<const double> gains) {
  if (!(snr > 0) || gains.empty()) throw std::invalid_argument("equal_bits_gain: snr, gains");
  // log1p/expm1 keep the low-SNR end exact; at the paper's ~150 dB the
  // result is the geometric mean of the gains up to 1/snr.
  double bits = 0;
  for (const double g : gains) bits += std::log1p(snr * g);
  return std::expm1(bits / static_cast<double>(gains.size())) / snr;
}

double nominal_snr(const model::SystemParams& params, int user) {
  const SystemConfig& c = params.config;
  const double share_hz = c.bandwidth_budget_hz() / c.users;
  // Eq. (5) at h = 1 over 1 Hz: log2(1 + SNR) bit/s.
  const double bits_per_hz =
      model::rate_bps(1.0, c.tx_power_w, 1.0, params.distance_m[static_cast<std::size_t>(user)],
                      c.path_loss_exponent, c.interference_w, params.noise_w_for(share_hz));
  return std::exp2(bits_per_hz) - 1.0;
}

std::string trace_path_for_seed(const std::string& pattern, std::uint64_t seed) {
  std::string out = pattern;
  const std::string key = "{seed}", value = std::to_string(seed);
  for (std::size_t at = out.find(key); at != std::string::npos; at = out.find(key, at)) {
    out.replace(at, key.size(), value);
    at += value.size();
  }
  return out;
}

// --- EmpiricalTraceFading

EmpiricalTraceFading::EmpiricalTraceFading(std::vector<std::vector<double>> sorted)
    : sorted_(std::move(sorted)), large_(sorted_.size(), 1.0) {
  for (const auto& s : sorted_) {
    if (s.empty()) throw std::invalid_argument("EmpiricalTraceFading: a user without gains");
    mean_.push_back(std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size()));
  }
}

std::size_t EmpiricalTraceFading::checked_user(int user) const {
  // A layer holds this distribution before its trace is read (the file is
  // read on first need); asking it anything before then is a bug.
  if (user < 0 || static_cast<std::size_t>(user) >= sorted_.size()) {
    throw std::logic_error("EmpiricalTraceFading: no trace read, or no such user");
  }
  return static_cast<std::size_t>(user);
}

double EmpiricalTraceFading::mean(int user) const {
  const auto k = checked_user(user);
  return large_[k] * mean_[k];
}

double EmpiricalTraceFading::survival(int user, double gain) const {
  const auto k = checked_user(user);
  const std::vector<double>& s = sorted_[k];
  const auto below = std::lower_bound(s.begin(), s.end(), gain / large_[k]) - s.begin();
  return static_cast<double>(static_cast<std::ptrdiff_t>(s.size()) - below) /
         static_cast<double>(s.size());
}

double EmpiricalTraceFading::quantile(int user, double miss_risk) const {
  if (!(miss_risk >= 0 && miss_risk < 1)) {
    throw std::invalid_argument("EmpiricalTraceFading::quantile: miss_risk outside [0, 1)");
  }
  const auto k = checked_user(user);
  const std::vector<double>& s = sorted_[k];
  // P(s ≥ s[j]) ≥ (N − j)/N ≥ 1 − miss_risk for j = ⌊miss_risk·N⌋.
  const auto j = std::min(static_cast<std::size_t>(miss_risk * static_cast<double>(s.size())),
                          s.size() - 1);
  return large_[k] * s[j];
}

void EmpiricalTraceFading::set_large_scale(std::span<const double> large_scale) {
  std::copy(large_scale.begin(), large_scale.end(), large_.begin());
}

// --- TraceChannel

TraceChannel::TraceChannel(const model::SystemParams& params, std::string path_pattern)
    : params_(params), pattern_(std::move(path_pattern)) {}

void TraceChannel::load(const std::string& file) const {
  const std::string bytes = read_file(file);
  const ChannelTrace t = parse_channel_trace(bytes, file);
  const SystemConfig& c = params_.config;
  if (t.users != c.users) {
    throw InputError(fmt::format("{}: the channel trace is for {} users, the configuration "
                                 "has {} (system.users)", file, t.users, c.users));
  }
  if (std::abs(t.slot_s - c.slot_duration_s()) > 1e-9 * c.slot_duration_s() ||
      std::abs(t.window_s - c.deadline_s) > 1e-9 * c.deadline_s) {
    throw InputError(fmt::format(
        "{}: the channel trace has {} s slots and a {} s window, the configuration {} s slots "
        "(frames_per_gop / frame_rate_hz) and a {} s window (system.deadline_s); regenerate it "
        "with `dtec channel generate --config`", file, t.slot_s, t.window_s,
        c.slot_duration_s(), c.deadline_s));
  }
  users_ = t.users;
  slots_ = t.slots;
  const auto entries = static_cast<std::size_t>(users_) * static_cast<std::size_t>(slots_);
  effective_.resize(entries);
  large_.resize(entries);
  std::vector<std::vector<double>> small(static_cast<std::size_t>(users_));
  std::vector<double> total(static_cast<std::size_t>(t.sub_slots * t.sub_bands));
  for (int k = 0; k < users_; ++k) {
    const double snr = nominal_snr(params_, k);
    auto& s = small[static_cast<std::size_t>(k)];
    s.resize(static_cast<std::size_t>(slots_));
    for (int n = 0; n < slots_; ++n) {
      const double large = t.large_scale(n, k);
      const auto g = t.sub_gains(n, k);
      for (std::size_t i = 0; i < g.size(); ++i) total[i] = large * g[i];
      const double h = equal_bits_gain(snr, total);
      const std::size_t at = static_cast<std::size_t>(n) * users_ + k;
      effective_[at] = h;
      large_[at] = large;
      s[static_cast<std::size_t>(n)] = h / large;
    }
    std::sort(s.begin(), s.end());
  }
  fading_ = EmpiricalTraceFading(std::move(small));
  file_ = file;
  file_bytes_ = bytes.size();
  file_hash_ = bin::fnv1a64(bytes);
}

void TraceChannel::ensure_loaded() const {
  if (wanted_.empty()) throw std::logic_error("TraceChannel: used before reset(seed)");
  if (file_ != wanted_) {
    load(wanted_);
    show_large_scale(slot_);
  }
}

void TraceChannel::show_large_scale(std::int64_t slot) const {
  // The current slot's (the one drawn last); before the first draw, the first.
  const std::size_t at = static_cast<std::size_t>(slot == 0 ? 0 : slot - 1) * users_;
  fading_.set_large_scale(std::span<const double>(large_.data() + at, static_cast<std::size_t>(users_)));
}

void TraceChannel::reset(std::uint64_t seed) {
  seed_ = seed;
  wanted_ = trace_path_for_seed(pattern_, seed);
  slot_ = 0;
  if (file_ == wanted_) show_large_scale(0);
}

const model::FadingDistribution& TraceChannel::distribution() const {
  // Before reset (a layer taking the reference as it is built) there is no
  // file to read yet; the object stays the same when it is read.
  if (!wanted_.empty()) ensure_loaded();
  return fading_;
}

const std::string& TraceChannel::file() const {
  ensure_loaded();
  return file_;
}

int TraceChannel::slots() const {
  ensure_loaded();
  return slots_;
}

void TraceChannel::require_slots(int slots) const {
  ensure_loaded();
  if (slots > slots_) {
    throw InputError(fmt::format("{}: the channel trace holds {} slots, the run needs {}; "
                                 "generate a longer one (`dtec channel generate --slots`)",
                                 file_, slots_, slots));
  }
}

void TraceChannel::draw(std::span<double> gains) {
  ensure_loaded();
  if (slot_ >= slots_) require_slots(static_cast<int>(slot_) + 1);
  const std::size_t at = static_cast<std::size_t>(slot_) * static_cast<std::size_t>(users_);
  std::copy_n(effective_.begin() + static_cast<std::ptrdiff_t>(at), users_, gains.begin());
  ++slot_;
  show_large_scale(slot_);
}

double TraceChannel::effective_gain(int slot, int user) const {
  ensure_loaded();
  return effective_[static_cast<std::size_t>(slot) * users_ + static_cast<std::size_t>(user)];
}

double TraceChannel::large_scale_gain(int slot, int user) const {
  ensure_loaded();
  return large_[static_cast<std::size_t>(slot) * users_ + static_cast<std::size_t>(user)];
}

void TraceChannel::save_state(bin::ArchiveWriter& archive) const {
  ensure_loaded();
  archive.field("channel trace seed", seed_);
  archive.field("channel trace bytes", file_bytes_);
  archive.field("channel trace hash", file_hash_);
  archive.field("channel trace slot", slot_);
}

void TraceChannel::load_state(bin::ArchiveReader& archive) {
  std::uint64_t seed = 0, bytes = 0, hash = 0;
  std::int64_t slot = 0;
  archive.field("channel trace seed", seed);
  archive.field("channel trace bytes", bytes);
  archive.field("channel trace hash", hash);
  archive.field("channel trace slot", slot);
  reset(seed);
  ensure_loaded();
  if (bytes != file_bytes_ || hash != file_hash_) {
    archive.fail(fmt::format("channel trace: the checkpoint was written with another trace "
                             "file than {} ({} bytes, hash {:016x}; this one: {} bytes, hash "
                             "{:016x})", file_, bytes, hash, file_bytes_, file_hash_));
  }
  if (slot < 0 || slot > slots_) archive.fail(fmt::format("channel trace slot {}", slot));
  slot_ = slot;
  show_large_scale(slot_);
}

}  // namespace dtec::world
