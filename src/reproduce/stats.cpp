#include "dtec/reproduce/stats.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace dtec::reproduce {

double student_t975(int df) {
  if (df < 1) throw std::invalid_argument("student_t975: df must be >= 1");
  static constexpr std::array<double, 30> kTable = {
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df <= 30) return kTable[static_cast<std::size_t>(df - 1)];
  // Cornish-Fisher expansion around the normal quantile: within 0.002 above 30.
  const double z = 1.959964;
  return z + (z * z * z + z) / (4.0 * df);
}

MeanCi mean_ci95(std::span<const double> x) {
  MeanCi r;
  r.n = static_cast<int>(x.size());
  if (x.empty()) {
    r.mean = r.ci95 = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  r.samples.assign(x.begin(), x.end());
  double sum = 0;
  for (double v : x) sum += v;
  r.mean = sum / r.n;
  if (r.n < 2) {
    r.ci95 = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double ss = 0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  r.ci95 = student_t975(r.n - 1) * std::sqrt(ss / (r.n - 1) / r.n);
  return r;
}

namespace {

template <class Op>
MeanCi paired(const MeanCi& a, const MeanCi& b, Op op) {
  if (a.samples.size() != b.samples.size()) {
    throw std::invalid_argument("paired difference of " + std::to_string(a.samples.size()) +
                                " and " + std::to_string(b.samples.size()) + " samples");
  }
  std::vector<double> d(a.samples.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = op(a.samples[i], b.samples[i]);
  return mean_ci95(d);
}

}  // namespace

MeanCi paired_difference(const MeanCi& a, const MeanCi& b) {
  return paired(a, b, [](double x, double y) { return x - y; });
}

MeanCi paired_relative_difference(const MeanCi& a, const MeanCi& b) {
  return paired(a, b, [](double x, double y) { return x / y - 1.0; });
}

}  // namespace dtec::reproduce
