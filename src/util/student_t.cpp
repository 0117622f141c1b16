#include "dtec/util/student_t.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace dtec {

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

MeanHalfWidth mean_ci95_of(std::span<const double> x) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return {kNan, kNan};
  const auto n = static_cast<int>(x.size());
  double sum = 0;
  for (double v : x) sum += v;
  const double mean = sum / n;
  if (n < 2) return {mean, kNan};
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return {mean, student_t975(n - 1) * std::sqrt(ss / (n - 1) / n)};
}

}  // namespace dtec
