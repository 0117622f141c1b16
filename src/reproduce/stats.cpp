#include "dtec/reproduce/stats.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace dtec::reproduce {

MeanCi mean_ci95(std::span<const double> x) {
  MeanCi r;
  r.n = static_cast<int>(x.size());
  r.samples.assign(x.begin(), x.end());
  const MeanHalfWidth m = mean_ci95_of(x);  // NaN and NaN without values
  r.mean = m.mean;
  r.ci95 = m.ci95;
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
