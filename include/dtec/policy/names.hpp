#pragma once
/// Names of the built-in algorithms that other code refers to in particular:
/// the registry's rows, the paper's statements that the report checks and
/// Table IV. A new policy needs no entry here unless code names it.
namespace dtec::policy {

inline constexpr char kFperCddpg[] = "fper-cddpg";  ///< the paper's proposal
inline constexpr char kPerCddpg[] = "per-cddpg";
inline constexpr char kCddpg[] = "cddpg";
inline constexpr char kOfflineDdpg[] = "ddpg";
inline constexpr char kAvg[] = "avg";
inline constexpr char kAvg2k[] = "avg2k";
inline constexpr char kOracle[] = "oracle";  ///< the full-knowledge per-slot bound (ours)
inline constexpr char kCausal[] = "causal";  ///< the expected-reward bound without the fading (ours)
inline constexpr char kDtOpt[] = "dt-opt";    ///< the deployable expected-reward controller on the twin (ours)

}  // namespace dtec::policy
