#include "dtec/model/fading_distribution.hpp"

#include <cmath>
#include <stdexcept>

namespace dtec::model {

double RayleighFading::survival(int, double gain) const { return std::exp(-gain); }

double RayleighFading::quantile(int, double miss_risk) const {
  if (!(miss_risk >= 0 && miss_risk < 1)) {
    throw std::invalid_argument("FadingDistribution::quantile: miss_risk must be in [0, 1)");
  }
  return -std::log1p(-miss_risk);
}

const FadingDistribution& rayleigh_fading() {
  static const RayleighFading instance;
  return instance;
}

}  // namespace dtec::model
