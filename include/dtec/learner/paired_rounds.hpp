#pragma once
/// The paired test that the deployment gate and the plan selector decide by
/// (docs/learning.md, "Deployment gate"): each slot's outcome y goes to one
/// of two arms, the candidate (0) or the incumbent (1); per round,
/// d = mean y of arm 0 − mean y of arm 1 (a round with either arm
/// unmeasured adds none). Over the last `window` rounds' d, from half of
/// them on: off, the candidate is taken once the 95% confidence interval of
/// their mean lies above 0; on, it is dropped once their mean falls to 0 or
/// below. Round means, not slots, are the samples: slots within a round
/// share their shadowing and blockage, rounds much less.
#include <cstddef>
#include <iosfwd>
#include <vector>

namespace dtec::learner {

class PairedRounds {
public:
  explicit PairedRounds(std::size_t window);

  /// A slot's outcome for `arm` (0 or 1). Allocates nothing.
  void add(int arm, double y) {
    sum_[arm] += y;
    ++count_[arm];
  }
  /// The round's end: its d into the window, then the decision on whether
  /// the candidate is taken, given whether it was.
  bool end_round(bool taken);
  /// Everything forgotten (a new run).
  void reset();

  /// The window's mean of d and the half-width of its 95% CI (0 and NaN
  /// with fewer than two values).
  double mean() const { return mean_; }
  double ci95() const { return ci95_; }

  void save(std::ostream& out) const;
  /// `what` names the owner in a refusal's message.
  void load(std::istream& in, const char* what);

private:
  std::size_t window_;
  double sum_[2] = {0, 0};
  long long count_[2] = {0, 0};
  std::vector<double> window_d_;  ///< ring of the last window_ rounds' d
  std::size_t next_ = 0, filled_ = 0;
  double mean_ = 0, ci95_ = 0;
};

}  // namespace dtec::learner
