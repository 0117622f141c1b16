#include "dtec/env/edge_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "dtec/model/equations.hpp"
#include "dtec/util/archive.hpp"

namespace dtec::env {
namespace {

constexpr int kFeaturesPerUser = 14;
constexpr double kLatencyClip = 10.0;  ///< latencies enter the state as T/T_th, at most this
constexpr double kShareFloor = 1e-3;   ///< keeps every share positive and 0/0 impossible
// Shares are scaled by this so that rounding can never push Σ over the budget.
constexpr double kBudgetSafety = 1.0 - 1e-12;

float clip_latency(double t_over_th) {
  if (!(t_over_th < kLatencyClip)) return static_cast<float>(kLatencyClip);  // also +∞
  return static_cast<float>(t_over_th);
}

}  // namespace

EdgeState::EdgeState(const Config& config, int slot_limit)
    : config_(config),
      params_(config.system),
      slot_limit_(slot_limit),
      twin_(params_, config.twin),
      physical_fairness_(config.system.users, config.system.hfqoe_horizon,
                         config.system.hfqoe_window_slots),
      twin_fairness_(config.system.users, config.system.hfqoe_horizon,
                     config.system.hfqoe_window_slots),
      deliveries_(config.system.users, config.fairness.delivery_floor),
      allocation_(config.system.users),
      physical_(config.system.users),
      twin_outcome_(config.system.users) {
  const int users = params_.users();
  const auto k = static_cast<std::size_t>(users);
  state_dim_ = state_dim_for(users);
  state_.assign(static_cast<std::size_t>(state_dim_), 0.0f);
  qoe_scratch_.assign(k, 0.0);
  previous_tiles_.assign(k, {0, 0, 0});
  feedback_.channel_gain.assign(k, 0.0);
  feedback_.rate_bias_fraction.assign(k, 0.0);
  feedback_.cpu_bias_fraction.assign(k, 0.0);
  const SystemConfig& s = params_.config;
  // Largest QoE a user can have: every tile at level 3 and full resolution.
  qoe_scale_ = model::psnr_db(true, s.psnr_epsilon) * model::kLevels *
               std::log(model::tile_bits(s.resolution_uhd, s.tile_bits_max) / s.tile_bits_th);
  for (int kk = 0; kk < users; ++kk) {
    rate_scale_.push_back(model::user_rate_bps(params_, kk, s.bandwidth_budget_hz(), 1.0));
  }
}

void EdgeState::reset(std::span<const gaze::TileCounts> round_reports) {
  twin_.reset();
  physical_fairness_.reset();
  twin_fairness_.reset();
  deliveries_.reset();
  slot_ = 0;
  for (auto& u : twin_outcome_.users) u = model::UserOutcome{};
  for (auto& u : physical_.users) u = model::UserOutcome{};
  for (double& b : allocation_.bandwidth_hz) b = 0;
  for (double& f : allocation_.cpu_hz) f = 0;
  for (auto* v : {&feedback_.channel_gain, &feedback_.rate_bias_fraction,
                  &feedback_.cpu_bias_fraction}) {
    std::fill(v->begin(), v->end(), 0.0);
  }
  twin_.begin_round(0, round_reports);
  for (int k = 0; k < params_.users(); ++k) previous_tiles_[k] = twin_.tiles(0, k);
  write_state();
}

int EdgeState::state_dim_for(int users) { return kFeaturesPerUser * users + 1; }

void EdgeState::map_action(std::span<const float> action, model::Allocation& out) const {
  const int users = params_.users();
  if (static_cast<int>(action.size()) != action_dim()) {
    throw std::invalid_argument("EdgeState::map_action: action has " + std::to_string(action.size()) +
                                " values, expected " + std::to_string(action_dim()));
  }
  auto unit = [&](int i) {
    const float x = action[static_cast<std::size_t>(i)];
    if (std::isnan(x)) {
      throw std::invalid_argument("EdgeState::map_action: NaN in actor output at index " +
                                  std::to_string(i));
    }
    return (std::clamp(static_cast<double>(x), -1.0, 1.0) + 1.0) / 2.0;  // ±∞ clamp safely
  };
  double bw_total = 0, cpu_total = 0;
  for (int k = 0; k < users; ++k) {
    auto& r = out.resolution[k];
    for (int a = 0; a < 2; ++a) {
      const double lo = params_.resolution_lo(a), hi = params_.resolution_hi(a);
      r[a] = lo + unit(4 * k + a) * (hi - lo);
    }
    r[2] = params_.config.resolution_uhd;
    out.bandwidth_hz[k] = unit(4 * k + 2) + kShareFloor;
    out.cpu_hz[k] = unit(4 * k + 3) + kShareFloor;
    bw_total += out.bandwidth_hz[k];
    cpu_total += out.cpu_hz[k];
  }
  const double bw_unit = kBudgetSafety * params_.config.bandwidth_budget_hz() / bw_total;
  const double cpu_unit = kBudgetSafety * params_.config.cpu_budget_hz() / cpu_total;
  for (int k = 0; k < users; ++k) {
    out.bandwidth_hz[k] *= bw_unit;
    out.cpu_hz[k] *= cpu_unit;
  }
}

void EdgeState::action_of(const model::Allocation& a, std::span<float> action) const {
  const int users = params_.users();
  if (static_cast<int>(action.size()) != action_dim() || a.users() != users) {
    throw std::invalid_argument("EdgeState::action_of: sizes do not fit K = " +
                                std::to_string(users));
  }
  double bw_max = 0, cpu_max = 0;
  for (int k = 0; k < users; ++k) {
    bw_max = std::max(bw_max, a.bandwidth_hz[k]);
    cpu_max = std::max(cpu_max, a.cpu_hz[k]);
  }
  // map_action's weights are unit + floor with unit in [0, 1]: the largest
  // share gets unit 1, the others their proportion of it.
  auto unit_of_share = [](double share, double largest) {
    const double weight = largest > 0 ? share / largest * (1.0 + kShareFloor) : 1.0 + kShareFloor;
    return std::clamp(weight - kShareFloor, 0.0, 1.0);
  };
  auto to_action = [](double unit) { return static_cast<float>(2.0 * unit - 1.0); };
  for (int k = 0; k < users; ++k) {
    for (int l = 0; l < 2; ++l) {
      const double lo = params_.resolution_lo(l), hi = params_.resolution_hi(l);
      const double unit = hi > lo ? (a.resolution[k][l] - lo) / (hi - lo) : 0.0;
      action[static_cast<std::size_t>(4 * k + l)] = to_action(std::clamp(unit, 0.0, 1.0));
    }
    action[static_cast<std::size_t>(4 * k + 2)] = to_action(unit_of_share(a.bandwidth_hz[k], bw_max));
    action[static_cast<std::size_t>(4 * k + 3)] = to_action(unit_of_share(a.cpu_hz[k], cpu_max));
  }
}

const model::SlotOutcome& EdgeState::predict(const model::Allocation& a) {
  if (&a != &allocation_) allocation_ = a;  // keeps the last allocation for the state
  twin_.predict(slot_, a, twin_outcome_);
  return twin_outcome_;
}

void EdgeState::record(const model::SlotOutcome& physical, const world::Feedback& feedback) {
  const int users = params_.users();
  const SystemConfig& s = params_.config;
  if (physical.users.size() != physical_.users.size() ||
      feedback.channel_gain.size() != feedback_.channel_gain.size()) {
    throw std::invalid_argument("EdgeState::record: outcome or feedback not for K = " +
                                std::to_string(users));
  }
  physical_.users = physical.users;  // same sizes: copies into the existing storage
  physical_.qoe_sum = physical.qoe_sum;
  physical_.qoe_penalties = physical.qoe_penalties;
  feedback_ = feedback;
  twin_.record_feedback(feedback_);

  for (int k = 0; k < users; ++k) qoe_scratch_[k] = twin_outcome_.users[k].qoe;
  const double twin_hf = twin_fairness_.update(qoe_scratch_);
  for (int k = 0; k < users; ++k) qoe_scratch_[k] = physical_.users[k].qoe;
  const double phys_hf = physical_fairness_.update(qoe_scratch_);
  deliveries_.update(physical_);

  info_.slot = slot_;
  info_.round = round();
  info_.physical = &physical_;
  info_.twin = &twin_outcome_;
  info_.twin_hfqoe = twin_hf;
  info_.physical_hfqoe = phys_hf;
  info_.twin_reward = model::reward(twin_outcome_.qoe_sum, twin_outcome_.qoe_penalties,
                                    model::hfqoe_penalty(twin_hf, s.hfqoe_th), s.penalty_qoe,
                                    s.penalty_hfqoe);
  info_.physical_reward = model::reward(physical_.qoe_sum, physical_.qoe_penalties,
                                        model::hfqoe_penalty(phys_hf, s.hfqoe_th), s.penalty_qoe,
                                        s.penalty_hfqoe);
  double desync = 0;
  int finite = 0;
  info_.infinite_latencies = 0;
  for (int k = 0; k < users; ++k) {
    const double tp = physical_.users[k].t_total_s, tt = twin_outcome_.users[k].t_total_s;
    if (!std::isfinite(tp)) ++info_.infinite_latencies;
    if (std::isfinite(tp) && std::isfinite(tt)) {
      desync += std::abs(tt - tp);
      ++finite;
    }
  }
  info_.desync_s = finite > 0 ? desync / finite : 0.0;

  for (int k = 0; k < users; ++k) previous_tiles_[k] = twin_.tiles(slot_, k);
  ++slot_;
}

void EdgeState::begin_slot(std::span<const gaze::TileCounts> round_reports) {
  if (round_starts()) {
    // Algorithm 1, lines 1–2: DT update at the start of every round.
    twin_.begin_round(round(), round_reports);
    physical_fairness_.begin_round();
    twin_fairness_.begin_round();
  }
  write_state();
}

void EdgeState::write_state() {
  // Eq. (12): D_k(t−1), D_k(t), D_e(t) and the latencies, per user, from the
  // twin (the last slot's values where the current ones are not known yet).
  const int users = params_.users();
  const SystemConfig& s = params_.config;
  const double n = s.tiles();
  float* x = state_.data();
  for (int k = 0; k < users; ++k) {
    const auto& prev = previous_tiles_[k];
    const auto& now = twin_.tiles(slot_, k);
    const auto& last = twin_outcome_.users[k];
    for (int a = 0; a < 3; ++a) *x++ = static_cast<float>(prev[a] / n);
    *x++ = static_cast<float>(last.qoe / qoe_scale_);
    for (int a = 0; a < 3; ++a) *x++ = static_cast<float>(now[a] / n);
    const double effective_rate =
        (1.0 - twin_.rate_bias_estimate(k)) * last.rate_bps;  // R_k − ΔR_k of the last slot
    *x++ = static_cast<float>(effective_rate / rate_scale_[k]);
    *x++ = static_cast<float>(allocation_.cpu_hz[k] / s.cpu_budget_hz());
    *x++ = static_cast<float>(twin_.rate_bias_estimate(k));
    *x++ = static_cast<float>(twin_.cpu_bias_estimate(k));
    *x++ = clip_latency(last.t_download_s / s.deadline_s);
    *x++ = clip_latency(last.t_render_s / s.deadline_s);
    *x++ = clip_latency(last.t_total_s / s.deadline_s);
  }
  *x++ = static_cast<float>(twin_fairness_.value());
}

namespace {

// A checkpoint's payload is checksummed, so these checks guard against a
// bug or a hand-made file rather than disk damage: every size, index and
// count is checked before it is used, so that a checkpoint either restores
// a state the simulation can continue from or is refused. The section
// reader puts the section's name in front.
[[noreturn]] void corrupt(const std::string& what) {
  throw std::runtime_error("inconsistent environment state: " + what);
}

void require_finite(const std::vector<double>& v, const char* what) {
  for (const double x : v) {
    if (!std::isfinite(x)) corrupt(std::string(what) + " holds a non-finite value");
  }
}

void require_tiles(const std::vector<gaze::TileCounts>& v, int tiles, const char* what) {
  for (const gaze::TileCounts& c : v) {
    if (c[0] + c[1] + c[2] != tiles) corrupt(std::string(what) + ": N_1 + N_2 + N_3 != N");
  }
}

/// Outcomes are stored as their memory image; `delivered` is a bool, so its
/// byte is checked before any code reads it as one.
void require_outcomes(const std::vector<model::UserOutcome>& v) {
  for (const model::UserOutcome& u : v) {
    unsigned char flag = 0;
    std::memcpy(&flag, reinterpret_cast<const unsigned char*>(&u) +
                           offsetof(model::UserOutcome, delivered), 1);
    if (flag > 1) corrupt("an outcome's delivered flag is not 0 or 1");
    for (const double x : {u.rate_bps, u.gop_bits, u.t_download_s, u.t_render_s, u.t_total_s,
                           u.psnr_db, u.qoe}) {
      if (std::isnan(x)) corrupt("an outcome holds NaN");
    }
  }
}

/// A horizon's hfQoE tracker; `Fairness` is model::HorizonFairness or const.
template <class A, class Fairness>
void visit_fairness(A& a, Fairness& f, const SystemConfig& s) {
  const bool window = s.hfqoe_horizon == FairnessHorizon::kWindow;
  const long long w = window ? s.hfqoe_window_slots : 0;
  model::HorizonFairness::State st = f.state();
  a.field("fairness sums", st.sum_per_user, bin::exactly(s.users));
  a.field("fairness window", st.window_qoe, bin::exactly(w * s.users));
  a.field("fairness window", st.window_max, bin::exactly(w));
  a.field("fairness window", st.window_min, bin::exactly(w));
  a.field("fairness", st.count);
  a.field("fairness", st.head);
  a.field("fairness", st.highest);
  a.field("fairness", st.lowest);
  a.field("fairness", st.value);
  if constexpr (A::kReading) {
    // The window is a ring filled in order: head = count until it is full.
    const bool ring_ok = window ? st.count >= 0 && st.count <= w && st.head >= 0 &&
                                      st.head < w && (st.count == w || st.head == st.count)
                                : st.count >= 0 && st.head == 0;
    if (!ring_ok) corrupt("hfQoE horizon count or position out of range");
    for (const auto* v : {&st.sum_per_user, &st.window_qoe, &st.window_max, &st.window_min}) {
      require_finite(*v, "hfQoE horizon");
    }
    require_finite({st.highest, st.lowest, st.value}, "hfQoE horizon");
    f.set_state(st);
  }
}

}  // namespace

template <class A, class Self>
void EdgeState::visit_state(A& a, Self& self) {
  const long long k = self.params_.users();
  const SystemConfig& s = self.params_.config;
  a.expect("users", static_cast<std::int32_t>(k), [k](std::int32_t got) {
    return "an environment of " + std::to_string(got) + " users, this one has " +
           std::to_string(k);
  });
  std::int32_t slot = self.slot_;
  a.field("slot", slot);
  if constexpr (A::kReading) {
    if (slot < 0 || slot > self.slot_limit_) {
      corrupt("slot outside the attention data");
    }
  }
  visit_fairness(a, self.physical_fairness_, s);
  visit_fairness(a, self.twin_fairness_, s);
  {
    model::DeliveryLedger::State st;
    if constexpr (!A::kReading) st = self.deliveries_.state();
    a.field("delivery ages", st.age_slots, bin::exactly(k));
    a.field("delivery deficits", st.deficit, bin::exactly(k));
    if constexpr (A::kReading) {
      try {
        self.deliveries_.set_state(st);
      } catch (const std::invalid_argument& e) {
        corrupt(e.what());
      }
    }
  }
  a.field("allocation", self.allocation_.resolution, bin::exactly(k));
  a.field("allocation", self.allocation_.bandwidth_hz, bin::exactly(k));
  a.field("allocation", self.allocation_.cpu_hz, bin::exactly(k));
  a.field("outcomes", self.physical_.users, bin::exactly(k));
  a.field("outcomes", self.twin_outcome_.users, bin::exactly(k));
  a.field("tiles", self.previous_tiles_, bin::exactly(k));
  a.field("state", self.state_, bin::exactly(self.state_dim_));
  if constexpr (A::kReading) {
    for (const auto& r : self.allocation_.resolution) {
      require_finite({r[0], r[1], r[2]}, "allocation");
    }
    require_finite(self.allocation_.bandwidth_hz, "allocation");
    require_finite(self.allocation_.cpu_hz, "allocation");
    require_outcomes(self.physical_.users);
    require_outcomes(self.twin_outcome_.users);
    require_tiles(self.previous_tiles_, s.tiles(), "previous tiles");
    for (const float x : self.state_) {
      if (!std::isfinite(x)) corrupt("the RL state holds a non-finite value");
    }
    self.slot_ = slot;
  }
}

template void EdgeState::visit_state(bin::ArchiveWriter&, const EdgeState&);
template void EdgeState::visit_state(bin::ArchiveReader&, EdgeState&);

}  // namespace dtec::env
