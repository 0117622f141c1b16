#pragma once
/// Policies that choose an allocation from what the twin knows, and the two
/// baselines of Section IV-C (docs/model.md, "Baselines").
#include <iosfwd>
#include <memory>
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/model/system.hpp"

namespace dtec::baseline {

/// Chooses the allocation of the slot the environment executes next.
class Policy {
public:
  virtual ~Policy() = default;
  virtual std::string_view name() const = 0;
  /// Fills `out` (sized for the env's users). Must not allocate.
  virtual void decide(const env::DtecEnv& env, model::Allocation& out) = 0;
  /// Runs one slot: decide, then execute in the env. Learning policies
  /// override it (act, execute, store the transition, train).
  virtual env::StepResult step(env::DtecEnv& env);
  /// Called once before a run's first slot with the run's attention data
  /// (offline training happens here). Default: nothing.
  virtual void prepare(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace,
                       std::uint64_t seed);
  /// Full learning state, for checkpoints (stateless policies write nothing).
  virtual void save(std::ostream& out) const;
  virtual void load(std::istream& in);

private:
  model::Allocation allocation_;
};

/// "2K Resolution with Average Allocation": r = 4/9 (2560×1440 of 4K) at
/// every attention level, B_k = B_max/K, f_k = f_max/K.
class TwoKAverage final : public Policy {
public:
  explicit TwoKAverage(const BaselineConfig& config) : resolution_(config.twok_resolution) {}
  std::string_view name() const override { return "avg2k"; }
  void decide(const env::DtecEnv& env, model::Allocation& out) override;

private:
  double resolution_;
};

/// "Average Allocation" with adaptive attention resolution: B_k = B_max/K,
/// f_k = f_max/K, and per user the QoE-maximising resolutions whose
/// twin-predicted latency is at most (1 − margin)·T_th.
class AdaptiveAverage final : public Policy {
public:
  explicit AdaptiveAverage(const BaselineConfig& config) : margin_(config.adaptive_margin) {}
  std::string_view name() const override { return "avg"; }
  void decide(const env::DtecEnv& env, model::Allocation& out) override;

private:
  double margin_;
};

/// Average allocation B_max/K, f_max/K (shared by both baselines).
void average_shares(const model::SystemParams& p, model::Allocation& out);

/// Names accepted by make_baseline, for messages.
inline constexpr std::string_view kBaselineNames = "avg2k, avg";

/// The baseline called `name`; nullptr if there is none.
std::unique_ptr<Policy> make_baseline(std::string_view name, const Config& config);

}  // namespace dtec::baseline
