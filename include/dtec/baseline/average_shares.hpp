#pragma once
/// The even split of the edge's resources that both baselines of Section
/// IV-C use (docs/model.md, "Baselines").
#include "dtec/model/system.hpp"

namespace dtec::baseline {

/// Average allocation B_max/K, f_max/K (shared by both baselines).
void average_shares(const model::SystemParams& p, model::Allocation& out);

}  // namespace dtec::baseline
