// The synthetic reports of dtec-serve-load and its in-process baseline.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "dtec/env/edge_state.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/serve/session.hpp"
#include "dtec/v1/edge.pb.h"
#include "serve_load.hpp"
#include "serve_load_clock.hpp"

namespace dtec::serve_load {

ReportSource::ReportSource(const Config& config, std::uint64_t seed, int session)
    : shape_(config),
      rng_(seed, static_cast<std::uint64_t>(session)),
      report_(shape_) {
  const model::SystemParams params(config.system);
  for (int k = 0; k < shape_.users; ++k) {
    mean_gain_.push_back(std::pow(params.distance_m[k], -config.system.path_loss_exponent));
  }
}

void ReportSource::draw_round() {
  const int n = shape_.tiles;
  round_.resize(static_cast<std::size_t>(shape_.slots_per_round * shape_.users));
  for (gaze::TileCounts& t : round_) {
    const int uhd = std::min(n, 1 + static_cast<int>(rng_.uniform_index(3)));
    const int hd = std::min(n - uhd, 4 + static_cast<int>(rng_.uniform_index(10)));
    t = {static_cast<std::uint16_t>(n - hd - uhd), static_cast<std::uint16_t>(hd),
         static_cast<std::uint16_t>(uhd)};
  }
}

const serve::SlotReport& ReportSource::next(std::int64_t slot) {
  const int per_round = shape_.slots_per_round;
  const int users = shape_.users;
  report_.slot = slot;
  if (slot % per_round == 0) {
    previous_round_.swap(round_);
    draw_round();
    report_.round_attention = round_;
  } else {
    report_.round_attention.clear();
  }
  report_.has_feedback = slot > 0;
  if (slot == 0) return report_;
  // The previous slot's tiles: those reported for it (in the previous round
  // when this slot starts a round).
  const auto prev = static_cast<std::size_t>((slot - 1) % per_round) * users;
  const auto& shown_round = slot % per_round == 0 ? previous_round_ : round_;
  const double deadline_s = 0.15;
  for (int k = 0; k < users; ++k) {
    report_.shown[k] = shown_round[prev + static_cast<std::size_t>(k)];
    const bool delivered = rng_.uniform01() < 0.95;
    const double late = rng_.uniform01();
    report_.measured[k] = {
        delivered,
        delivered ? rng_.uniform(0.3, 1.0) * deadline_s
                  : (late < 0.5 ? std::numeric_limits<double>::infinity()
                                : rng_.uniform(1.0, 2.0) * deadline_s),
        rng_.uniform(1e7, 5e7)};
    // A Rayleigh channel's power: exponential, > 0.
    report_.feedback.channel_gain[k] =
        mean_gain_[k] * std::max(1e-3, -std::log1p(-rng_.uniform01()));
    report_.feedback.rate_bias_fraction[k] = rng_.uniform(0.0, 0.2);
    report_.feedback.cpu_bias_fraction[k] = rng_.uniform(0.0, 0.2);
  }
  return report_;
}

namespace {

/// One session decided in this process, as serve::Session decides it:
/// decode the report, record it (reset at slot 0), decide, predict, encode
/// the decision; then decode it as the client does.
struct LocalSession {
  LocalSession(const Config& config, const Options& o, int index)
      : source(config, o.seed, index),
        shape(config),
        edge(config),
        report(shape),
        allocation(config.system.users),
        received(config.system.users),
        greedy(config.system.users),
        measured(config.system.users),
        physical(config.system.users) {
    const policy::PolicyInfo& row = registry::builtin().at(o.algorithm);
    policy::PolicyOptions p;
    p.profile = config.agent.default_profile;
    p.seed = 1;
    p.state_dim = edge.state_dim();
    p.action_dim = edge.action_dim();
    policy = row.make(row, config, p);
    policy->prepare(config, std::make_shared<gaze::AttentionTrace>(), 1);
  }

  /// The slot's report as a message, before its time.
  void prepare(std::int64_t slot) { serve::encode_report(source.next(slot), message); }

  /// What the server and the client compute for it; false if refused.
  bool decide(const SystemConfig& system) {
    if (serve::decode_report(message, shape, message.slot(), report)) return false;
    if (report.slot == 0) {
      edge.reset(report.round_attention);
    } else {
      serve::record_report(edge, report, measured, physical);
    }
    policy->decide(edge, allocation);
    edge.predict(allocation);
    serve::encode_decision(report.slot, allocation, false, 0, {}, decision);
    return !serve::decode_decision(decision, system, report.slot, received, greedy, &has_greedy,
                                   stats);
  }

  ReportSource source;
  serve::SessionShape shape;
  env::EdgeState edge;
  std::unique_ptr<policy::Policy> policy;
  v1::SlotReport message;
  serve::SlotReport report;
  model::Allocation allocation, received, greedy;
  bool has_greedy = false;
  policy::RoundStats stats;
  model::SlotConditions measured;
  model::SlotOutcome physical;
  v1::Decision decision;
};

}  // namespace

Result run_in_process(const Config& config, const Options& o) {
  std::vector<std::unique_ptr<LocalSession>> sessions;
  for (int s = 0; s < o.sessions; ++s) {
    sessions.push_back(std::make_unique<LocalSession>(config, o, s));
  }
  const bool paced = o.mode != Mode::closed_loop && o.rate_hz > 0;
  const Schedule schedule(Clock::now() + std::chrono::milliseconds(10), o.rate_hz, o.sessions);
  const auto count_from = schedule.t0 + seconds(o.warmup_s);
  const auto end = count_from + seconds(o.duration_s);
  const auto spin = spin_for(o.spin, o.rate_hz * o.sessions);
  Result r;
  std::vector<std::int64_t> slot(sessions.size(), 0);
  for (auto& s : sessions) s->prepare(0);
  for (std::size_t turn = 0;; ++turn) {
    // Paced: the session whose next slot is due first; else round robin.
    std::size_t s = turn % sessions.size();
    if (paced) {
      for (std::size_t i = 0; i < sessions.size(); ++i) {
        if (schedule.due(i, slot[i]) < schedule.due(s, slot[s])) s = i;
      }
      const auto due = schedule.due(s, slot[s]);
      if (due >= end) break;
      wait_until(due, spin);
    } else if (Clock::now() >= end) {
      break;
    }
    const auto start = Clock::now();
    const bool ok = sessions[s]->decide(config.system);
    const auto done = Clock::now();
    if (!ok) ++r.errors;
    if ((paced ? schedule.due(s, slot[s]) : start) >= count_from) {
      r.latency_s.push_back(std::chrono::duration<double>(done - start).count());
      r.session_of.push_back(static_cast<int>(s));
      r.slot_of.push_back(slot[s]);
      ++r.decisions;
    }
    sessions[s]->prepare(++slot[s]);
  }
  r.measured_s = o.duration_s;
  return r;
}

Result run_wakeups(const Options& o) {
  Result r;
  const auto start = Clock::now();
  const auto end = start + seconds(o.warmup_s + o.duration_s);
  const auto count_from = start + seconds(o.warmup_s);
  for (auto t = start + std::chrono::milliseconds(1); t < end; t += std::chrono::milliseconds(1)) {
    wait_until(t, Clock::duration::zero());
    if (t >= count_from) {
      r.latency_s.push_back(std::chrono::duration<double>(Clock::now() - t).count());
      r.session_of.push_back(0);
      r.slot_of.push_back(static_cast<std::int64_t>(r.slot_of.size()));
    }
  }
  r.decisions = static_cast<std::int64_t>(r.latency_s.size());
  r.measured_s = o.duration_s;
  return r;
}

}  // namespace dtec::serve_load
