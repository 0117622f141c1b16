#pragma once
/// The randomised paired test that the deployment gate and the plan
/// selector decide by (docs/learning.md, "Deployment gate"): whether a
/// candidate is taken over an incumbent. Each slot a draw from the test's
/// own stream says whether the slot probes (executes the one not taken, a
/// share `probe_share` of the slots); each slot's outcome y goes to one of
/// two arms, the candidate (0) or the incumbent (1); per round,
/// d = mean y of arm 0 − mean y of arm 1 (a round with either arm
/// unmeasured adds none). Over the last `window` rounds' d, from half of
/// them on: not taken, the candidate is taken once the 95% confidence
/// interval of their mean lies above 0; taken, it is dropped once their
/// mean falls to 0 or below. Round means, not slots, are the samples: slots
/// within a round share their shadowing and blockage, rounds much less.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "dtec/util/rng.hpp"

namespace dtec::learner {

class PairedRounds {
public:
  /// Draws from stream `stream` of `seed`.
  PairedRounds(std::size_t window, double probe_share, std::uint64_t seed, std::uint64_t stream);

  /// This slot: whether it probes (a draw every slot).
  bool probe() { return rng_.uniform01() < probe_share_; }
  /// Whether the candidate is taken.
  bool taken() const { return taken_; }

  /// A slot's outcome for `arm` (0 or 1). Allocates nothing.
  void add(int arm, double y) {
    sum_[arm] += y;
    ++count_[arm];
  }
  /// The round's end: its d into the window, then the decision.
  void end_round();
  /// Not taken, everything measured forgotten (a new run); the draws go on.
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
  double probe_share_;
  Rng rng_;
  bool taken_ = false;
  double sum_[2] = {0, 0};
  long long count_[2] = {0, 0};
  std::vector<double> window_d_;  ///< ring of the last window_ rounds' d
  std::size_t next_ = 0, filled_ = 0;
  double mean_ = 0, ci95_ = 0;
};

}  // namespace dtec::learner
