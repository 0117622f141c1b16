#pragma once
/// What a slot's outcome is before its fading is drawn. Everything else a
/// slot depends on (tiles, biases, the allocation) is fixed before the
/// channel power gain h_k. Eqs. (5)–(8) make the latency fall as h_k grows,
/// so user k is delivered iff h_k ≥ h*_k, the gain at which T_k = T_th, and
///
///     P(delivered_k) = P(h_k ≥ h*_k) = S_k(h*_k),
///
/// S_k the survival function of user k's gain as the controller knows it
/// (a FadingDistribution, carried by SlotConditions::fading). For the
/// paper's Rayleigh fading, h_k ~ Exp(1) and S_k(h) = exp(−h). This is
/// derived from the paper's model, not one of its equations; it makes the
/// expected reward of an allocation exact (oracle::ExpectedReward).
#include "dtec/model/fading_distribution.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"

namespace dtec::model {

/// h*_k: the smallest channel power gain at which user k of `a` meets the
/// deadline under `c`'s tiles and biases (c.channel_gain is not read). 0 if
/// the GoP has no bits; +∞ if no gain suffices (rendering alone misses the
/// deadline, no bandwidth, or a bias that takes the whole rate or CPU).
double delivery_gain_threshold(const SystemParams& p, const SlotConditions& c, int k,
                               const Allocation& a);

/// S_k(h*_k): the probability that user k is delivered, over c.fading's
/// distribution of h_k.
double delivery_probability(const SystemParams& p, const SlotConditions& c, int k,
                            const Allocation& a);

/// Eq. (3) of user k when delivered (PSNR of eq. 2 with MSE 0); a missed
/// user's QoE is 0 (PSNR 0 dB).
double delivered_qoe(const SystemParams& p, const gaze::TileCounts& tiles,
                     const std::array<double, kLevels>& resolution);

}  // namespace dtec::model
