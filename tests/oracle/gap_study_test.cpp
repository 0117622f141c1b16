// The optimality-gap study of docs/oracle.md: on random slots (K = 2, 3, 4;
// T_th = 150 ms and a tight 100 ms; random horizon states), the oracle's
// reward against an independent reference search over the 2K-dimensional
// share space (grid + multi-start compass search). The worst relative
// shortfall must stay ≤ 0.1%.
//
// Scale it with DTEC_ORACLE_GAP_SLOTS (default 150), DTEC_ORACLE_GAP_STARTS
// (random starts of the reference, default 4), DTEC_ORACLE_GAP_SEED and
// DTEC_ORACLE_GAP_NOISE=psd; scripts/oracle-gap-study.sh runs the large one.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "oracle_fixture.hpp"

namespace dtec::oracle {
namespace {

long env_long(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

struct Arm {
  Config config;
  std::unique_ptr<model::SystemParams> params;
  std::unique_ptr<SlotOracle> oracle;
  std::unique_ptr<SlotEvaluator> eval;
  std::unique_ptr<test::ReferenceSearch> ref;
};

/// Both allocations of a slot where the reference won, for diagnosis.
void dump(Arm& arm, const model::SlotConditions& t, const model::HorizonFairness* f,
          const model::Allocation& a) {
  const int users = t.users();
  const auto& st = arm.oracle->stats();
  std::printf("  oracle stats: solves %d, candidates %d, proven %d, bound %.6f, served %d\n",
              st.convex_solves, st.candidates, st.proven, st.upper_bound, st.served);
  model::Allocation b(users);
  test::allocation_from_shares(*arm.params, t, arm.ref->best_x, b);
  const model::Allocation* both[] = {&b, &a};
  for (const model::Allocation* x : both) {
    SlotEvaluator ev(*arm.params);
    const double r = ev.reward(t, *x, f);
    std::printf("  %s: reward %.6f, hfQoE %.5f\n", x == &a ? "oracle" : "reference", r, ev.hfqoe());
    for (int k = 0; k < users; ++k) {
      const auto& u = ev.outcome().users[k];
      std::printf("    user %d tiles (%d,%d,%d) h %.3f: B %.4g f %.4g r (%.4f, %.4f) QoE %.4f "
                  "T %.5f\n",
                  k, t.tiles[k][0], t.tiles[k][1], t.tiles[k][2], t.channel_gain[k],
                  x->bandwidth_hz[k], x->cpu_hz[k], x->resolution[k][0], x->resolution[k][1],
                  u.qoe, u.t_total_s);
    }
  }
}

/// Runs the study; `with_horizon`: hfQoE from a random horizon state (the
/// reward of eq. 13 as a run sees it), else no hfQoE term (the part the
/// oracle solves exactly). Returns the worst relative shortfall.
double gap_study(bool with_horizon) {
  const long slots = env_long("DTEC_ORACLE_GAP_SLOTS", 150);
  const int starts = static_cast<int>(env_long("DTEC_ORACLE_GAP_STARTS", 4));
  const auto seed = static_cast<std::uint64_t>(env_long("DTEC_ORACLE_GAP_SEED", 1));
  const char* noise = std::getenv("DTEC_ORACLE_GAP_NOISE");
  const bool psd = noise && std::string(noise) == "psd";
  EXPECT_GE(slots, 100);

  std::vector<Arm> arms;
  for (int users : {2, 3, 4}) {
    for (double deadline : {0.150, 0.100}) {
      Arm arm;
      arm.config = test::oracle_config(users);
      arm.config.system.deadline_s = deadline;
      if (psd) arm.config.system.noise_mode = NoiseMode::kPsd;
      arm.params = std::make_unique<model::SystemParams>(arm.config.system);
      arm.oracle = std::make_unique<SlotOracle>(*arm.params);
      arm.eval = std::make_unique<SlotEvaluator>(*arm.params);
      // Grid units per resource: 24 (K = 2), 10 (K = 3), 6 (K = 4).
      arm.ref = std::make_unique<test::ReferenceSearch>(*arm.params, starts,
                                                         users == 2 ? 24 : (users == 3 ? 10 : 6));
      arms.push_back(std::move(arm));
    }
  }
  Rng rng(seed);
  double worst = 0, sum_gap = 0, max_us = 0, sum_us = 0;
  long better = 0, equal = 0, proven = 0, hf_penalised = 0;
  for (long i = 0; i < slots; ++i) {
    Arm& arm = arms[static_cast<std::size_t>(i % static_cast<long>(arms.size()))];
    const int users = arm.config.system.users;
    model::SlotConditions t(users);
    model::Allocation a(users);
    model::HorizonFairness f(users, arm.config.system.hfqoe_horizon,
                             arm.config.system.hfqoe_window_slots);
    test::random_truth(rng, t);
    const int history[] = {0, 1, 3, 10, 30, 300};
    test::warm_fairness(rng, users, history[rng.uniform_index(6)], f);
    const model::HorizonFairness* horizon = with_horizon ? &f : nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    arm.oracle->solve(t, horizon, a);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    const double mine = arm.eval->reward(t, a, horizon);
    hf_penalised += arm.eval->hfqoe_penalty();
    proven += arm.oracle->stats().proven;
    const double ref = arm.ref->best(t, horizon, rng);
    const double gap = (ref - mine) / std::max(1.0, std::abs(ref));
    worst = std::max(worst, gap);
    sum_gap += std::max(0.0, gap);
    better += gap < -1e-9;
    equal += std::abs(gap) <= 1e-9;
    sum_us += us;
    max_us = std::max(max_us, us);
    const bool verbose = std::getenv("DTEC_ORACLE_GAP_VERBOSE") != nullptr;
    if (verbose && us > 3000) {
      // Again, to tell the solver's cost from the machine's noise.
      double again = 1e300;
      for (int rep = 0; rep < 3; ++rep) {
        const auto r0 = std::chrono::steady_clock::now();
        arm.oracle->solve(t, horizon, a);
        again = std::min(again, std::chrono::duration<double, std::micro>(
                                    std::chrono::steady_clock::now() - r0).count());
      }
      std::printf("slow slot %ld (K=%d): %.0f us (again: %.0f us), %d solves, %d candidates, "
                  "hfQoE %.4f\n",
                  i, users, us, again, arm.oracle->stats().convex_solves,
                  arm.oracle->stats().candidates, arm.oracle->stats().hfqoe);
    }
    if (gap > 1e-4) {
      std::printf("slot %ld (K=%d, T_th=%.3f): oracle %.6f, reference %.6f\n", i, users,
                  arm.config.system.deadline_s, mine, ref);
      if (verbose) dump(arm, t, horizon, a);
    }
  }
  std::printf(
      "gap study (%s, %s, seed %llu): %ld slots, worst relative shortfall %.3e, mean %.3e; oracle "
      "better in %ld, equal (1e-9) in %ld; proven %ld; hfQoE penalty kept in %ld; oracle %.1f us "
      "mean, %.1f us max\n",
      psd ? "psd" : "total", with_horizon ? "hfQoE horizon" : "no hfQoE term",
      static_cast<unsigned long long>(seed), slots, worst,
      sum_gap / static_cast<double>(slots), better, equal, proven, hf_penalised,
      sum_us / static_cast<double>(slots), max_us);
  return worst;
}

// The convex decomposition and the search over which users to serve and
// hold at QoE_th are exact: nothing the reference finds is better.
TEST(OracleGap, WithoutTheHfqoeTermNothingBeatsTheOracle) {
  const char* noise = std::getenv("DTEC_ORACLE_GAP_NOISE");
  const bool psd = noise && std::string(noise) == "psd";
  EXPECT_LE(gap_study(false), psd ? 1e-3 : 1e-7);
}

// With hfQoE from horizon states as a run sees them (0 to 300 slots of
// history): its penalty is searched locally, the worst shortfall stays
// below 0.1% here (docs/oracle.md has the larger study and its exceptions).
TEST(OracleGap, WithTheHorizonWorstShortfallIsBelowATenthOfAPercent) {
  EXPECT_LE(gap_study(true), 1e-3);
}

}  // namespace
}  // namespace dtec::oracle

namespace dtec::oracle {
namespace {

// K = 16 with the paper's budgets: not every user fits, so which users to
// serve is searched heuristically (docs/oracle.md). Compares the default
// budget with a 60 times larger one on a few slots (DTEC_ORACLE_K16_SLOTS=N
// for the larger study of scripts/oracle-gap-study.sh).
TEST(OracleGap, LargeKSelectionAgainstALargerSearchBudget) {
  const long slots = std::max(1L, env_long("DTEC_ORACLE_K16_SLOTS", 3));
  const int users = 16;
  const Config c = test::oracle_config(users);
  const model::SystemParams p(c.system);
  OracleOptions big;
  big.max_search_solves = 2000;
  SlotOracle fast(p), slow(p, big);
  model::SlotConditions t(users);
  model::Allocation a(users), b(users);
  Rng rng(static_cast<std::uint64_t>(env_long("DTEC_ORACLE_GAP_SEED", 1)));
  double worst = 0, sum = 0, us_fast = 0, us_slow = 0, served = 0;
  for (long i = 0; i < slots; ++i) {
    test::random_truth(rng, t);
    auto t0 = std::chrono::steady_clock::now();
    fast.solve(t, nullptr, a);
    auto t1 = std::chrono::steady_clock::now();
    slow.solve(t, nullptr, b);
    auto t2 = std::chrono::steady_clock::now();
    us_fast += std::chrono::duration<double, std::micro>(t1 - t0).count();
    us_slow += std::chrono::duration<double, std::micro>(t2 - t1).count();
    const double gap = (slow.stats().reward - fast.stats().reward) /
                       std::max(1.0, std::abs(slow.stats().reward));
    worst = std::max(worst, gap);
    sum += gap;
    served += fast.stats().served;
  }
  const double n = static_cast<double>(slots);
  std::printf("K = 16, %ld slots: default vs 60x budget: mean relative shortfall %.3e, worst %.3e "
              "(negative: default better); %.1f users served on average; %.0f us vs %.0f us\n",
              slots, sum / n, worst, served / n, us_fast / n, us_slow / n);
  // 50 slots measured a worst shortfall of 5.7%: a heuristic, but a close one.
  EXPECT_LE(worst, 0.10);
  EXPECT_GT(served / n, 0.0);
}

}  // namespace
}  // namespace dtec::oracle
