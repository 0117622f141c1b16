#include "dtec/learner/paired_rounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "dtec/util/binary_io.hpp"
#include "dtec/util/student_t.hpp"

namespace dtec::learner {

PairedRounds::PairedRounds(std::size_t window, double probe_share, std::uint64_t seed,
                           std::uint64_t stream)
    : window_(window), probe_share_(probe_share), rng_(seed, stream), window_d_(window, 0.0) {
  if (!(probe_share_ > 0 && probe_share_ < 0.5) || window_ < 2) {
    throw std::logic_error("PairedRounds: a probe share outside (0, 0.5) or a window under 2");
  }
}

void PairedRounds::end_round() {
  // A round with either arm unmeasured (rare: a probe share of 0.1 misses a
  // round of 100 slots with probability 3e-5) adds no value.
  if (count_[0] > 0 && count_[1] > 0) {
    window_d_[next_] = sum_[0] / static_cast<double>(count_[0]) -
                       sum_[1] / static_cast<double>(count_[1]);
    next_ = (next_ + 1) % window_;
    if (filled_ < window_) ++filled_;
  }
  sum_[0] = sum_[1] = 0;
  count_[0] = count_[1] = 0;
  if (filled_ < 2) {
    mean_ = 0;
    ci95_ = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const MeanHalfWidth m = mean_ci95_of(std::span<const double>(window_d_.data(), filled_));
  mean_ = m.mean;
  ci95_ = m.ci95;
  if (filled_ * 2 < window_) return;  // too few rounds yet to decide on
  taken_ = taken_ ? mean_ > 0 : mean_ - ci95_ > 0;
}

void PairedRounds::reset() {
  taken_ = false;
  sum_[0] = sum_[1] = 0;
  count_[0] = count_[1] = 0;
  std::fill(window_d_.begin(), window_d_.end(), 0.0);
  next_ = filled_ = 0;
  mean_ = ci95_ = 0;
}

void PairedRounds::save(std::ostream& out) const {
  bin::write<std::uint8_t>(out, taken_ ? 1 : 0);
  const Rng::State& s = rng_.state();
  bin::write_vector(out, std::vector<std::uint64_t>(s.begin(), s.end()));
  bin::write_vector(out, std::vector<double>{sum_[0], sum_[1], mean_, ci95_});
  bin::write_vector(out, std::vector<long long>{count_[0], count_[1],
                                                static_cast<long long>(next_),
                                                static_cast<long long>(filled_)});
  bin::write_vector(out, window_d_);
}

void PairedRounds::load(std::istream& in, const char* what) {
  const auto taken = bin::read<std::uint8_t>(in, what);
  if (taken > 1) throw std::runtime_error(std::string(what) + ": a flag that is neither 0 nor 1");
  const auto state = bin::read_vector<std::uint64_t>(in, what, 4);
  const auto sums = bin::read_vector<double>(in, what, 4);
  const auto counts = bin::read_vector<long long>(in, what, 4);
  std::vector<double> d = bin::read_vector<double>(in, what, static_cast<long long>(window_));
  for (const double x : d) {
    if (!std::isfinite(x)) throw std::runtime_error(std::string(what) + ": a non-finite value");
  }
  if (!std::isfinite(sums[0]) || !std::isfinite(sums[1]) || counts[0] < 0 || counts[1] < 0 ||
      counts[2] < 0 || counts[2] >= static_cast<long long>(window_) || counts[3] < 0 ||
      counts[3] > static_cast<long long>(window_)) {
    throw std::runtime_error(std::string(what) + ": counts or sums out of range");
  }
  taken_ = taken == 1;
  rng_.set_state({state[0], state[1], state[2], state[3]});
  sum_[0] = sums[0];
  sum_[1] = sums[1];
  mean_ = sums[2];
  ci95_ = sums[3];
  count_[0] = counts[0];
  count_[1] = counts[1];
  next_ = static_cast<std::size_t>(counts[2]);
  filled_ = static_cast<std::size_t>(counts[3]);
  window_d_ = std::move(d);
}

}  // namespace dtec::learner
