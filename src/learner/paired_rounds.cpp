#include "dtec/learner/paired_rounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "dtec/util/binary_io.hpp"
#include "dtec/util/student_t.hpp"

namespace dtec::learner {

PairedRounds::PairedRounds(std::size_t window) : window_(window), window_d_(window, 0.0) {
  if (window_ < 2) throw std::logic_error("PairedRounds: a window under 2 rounds");
}

bool PairedRounds::end_round(bool taken) {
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
    return taken;
  }
  const MeanHalfWidth m = mean_ci95_of(std::span<const double>(window_d_.data(), filled_));
  mean_ = m.mean;
  ci95_ = m.ci95;
  if (filled_ * 2 < window_) return taken;  // too few rounds yet to decide on
  return taken ? mean_ > 0 : mean_ - ci95_ > 0;
}

void PairedRounds::reset() {
  sum_[0] = sum_[1] = 0;
  count_[0] = count_[1] = 0;
  std::fill(window_d_.begin(), window_d_.end(), 0.0);
  next_ = filled_ = 0;
  mean_ = ci95_ = 0;
}

void PairedRounds::save(std::ostream& out) const {
  bin::write_vector(out, std::vector<double>{sum_[0], sum_[1], mean_, ci95_});
  bin::write_vector(out, std::vector<long long>{count_[0], count_[1],
                                                static_cast<long long>(next_),
                                                static_cast<long long>(filled_)});
  bin::write_vector(out, window_d_);
}

void PairedRounds::load(std::istream& in, const char* what) {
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
