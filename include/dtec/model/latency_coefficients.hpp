#pragma once
/// The linear structure of eqs. (6)–(7) in the resolutions: for user k,
/// G_k = Σ_a bits_per_r[a]·r_{k,a} and the rendering workload is
/// Σ_a cycles_per_r[a]·r_{k,a}, so for given shares T_k is linear in r:
///   T_k = Σ_a r_{k,a}·(bits_per_r[a]/(ω·R) + cycles_per_r[a]/f)
/// with the effective rate R and CPU f. The baselines' resolution choice
/// (model::latency_per_resolution) and the oracle's per-user problems
/// (oracle::UserProblem) are built from these.
#include <array>

#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/equations.hpp"

namespace dtec::model {

struct SystemParams;

/// Per attention level a: what one unit of r_{k,a} costs.
struct LatencyCoefficients {
  std::array<double, kLevels> bits_per_r{};    ///< N_{k,a}·b_max·F (bit, before ω)
  std::array<double, kLevels> cycles_per_r{};  ///< bits_per_r·c_a·κ (cycles, eq. 7 calibrated)
};

/// The coefficients of user tiles `tiles` (eqs. 6–7; κ = render_workload_scale).
LatencyCoefficients latency_coefficients(const SystemParams& p, const gaze::TileCounts& tiles);

}  // namespace dtec::model
