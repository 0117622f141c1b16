#pragma once
/// The exact expected reward (eq. 13) of an allocation over the slot's
/// fading, for a controller that knows everything about the slot but the
/// draw of h_k, which it knows as the conditions' model::FadingDistribution
/// (docs/oracle.md, "Expected reward"). User k is delivered with probability
/// p_k = S_k(h*_k) (model::delivery_probability; exp(−h*_k) for Rayleigh),
/// independently of the others, and then has its delivered QoE Q_k, else 0:
///
///     E[r] = Σ_k p_k·Q_k − ϖ1·Σ_k E[q_k^QoE] − ϖ2·P(hfQoE < hfQoE_th)
///
/// The first two terms are closed forms. The hfQoE term depends on which
/// users are missed together; it is summed over the delivery outcomes,
/// depth first, dropping branches less likely than `prune_probability` and
/// counting them as paying the penalty (so the value is a lower bound within
/// pruned_probability()·ϖ2 of the exact one). Past 16 users, a subtree
/// of more than 16 undecided users is first bounded (the spread and range
/// of eq. 9 over every outcome below it, run and round horizons) and, where
/// the bounds decide the penalty for all of it, counted whole instead of
/// walked (`kBoundedSubtreeUsers`): exact, and O(K) instead of the K^m
/// leaves of K = 64 (docs/oracle.md). Nothing allocates after construction.
#include <vector>

#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::oracle {

class ExpectedReward {
public:
  /// Subtrees of more undecided users than this are bounded before they
  /// are walked (none at K ≤ 16: every result there is the full walk's).
  static constexpr int kBoundedSubtreeUsers = 16;

  explicit ExpectedReward(const model::SystemParams& params, double prune_probability = 1e-9);

  /// E[eq. 13] of `a` under `known` (tiles and biases; its gains are not
  /// read), with hfQoE from `fairness` plus this slot (nullptr: no hfQoE term).
  double evaluate(const model::SlotConditions& known, const model::Allocation& a,
                  const model::HorizonFairness* fairness);

  /// Of the last evaluate(): p_k per user.
  const std::vector<double>& delivery_probabilities() const { return p_; }
  /// Of the last evaluate(): P(hfQoE penalty), pruned branches included.
  double hfqoe_penalty_probability() const { return hfqoe_penalty_probability_; }
  /// Of the last evaluate(): the probability of the branches not enumerated.
  double pruned_probability() const { return pruned_; }

private:
  /// Depth first over users k.. of the delivery outcomes; qoe_max and
  /// qoe_min are of users 0..k-1's QoE on this branch.
  void enumerate(int k, double probability, double qoe_max, double qoe_min);
  /// Whether eq. 15's penalty is the same on every outcome of users k.. on
  /// this branch, by bounds on eq. 10's σ and on H − L (run and round
  /// horizons); if so, adds `probability` to the penalty's where it is paid.
  bool subtree_decided(int k, double probability, double qoe_max, double qoe_min);
  /// hfQoE after this slot at a leaf, from mean_ (run and round horizons).
  double hfqoe_at_leaf(double qoe_max, double qoe_min) const;

  model::SystemParams params_;
  double prune_;
  SlotEvaluator evaluator_;
  const model::HorizonFairness* fairness_ = nullptr;
  std::vector<double> p_, delivered_qoe_, qoe_;
  /// avgQoE_k after this slot if user k is delivered or missed, and on the
  /// branch being walked (run and round horizons: incremental_).
  std::vector<double> mean_if_delivered_, mean_if_missed_, mean_;
  bool incremental_ = false;
  double hfqoe_penalty_probability_ = 0, pruned_ = 0;
};

}  // namespace dtec::oracle
