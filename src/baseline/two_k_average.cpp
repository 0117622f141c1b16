#include "dtec/baseline/two_k_average.hpp"

#include "dtec/baseline/average_shares.hpp"

namespace dtec::baseline {

void TwoKAverage::decide(const policy::DecisionContext& context, model::Allocation& out) {
  average_shares(context.params(), out);
  for (auto& r : out.resolution) r = {resolution_, resolution_, resolution_};
}

}  // namespace dtec::baseline
