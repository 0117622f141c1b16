#include "dtec/serve/protocol.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dtec/model/slot_checks.hpp"
#include "dtec/util/binary_io.hpp"
#include "dtec/v1/edge.pb.h"

namespace dtec::serve {
namespace {

// The field's name is built only for an error (`field` is called then): a
// message that passes allocates nothing.
// Message is TileCounts or UserAttention's counts form (the same fields).
template <class Message, class Field>
std::optional<ProtocolError> tiles_into(const Message& in, int tiles, const Field& field,
                                        gaze::TileCounts& out) {
  if (auto problem = model::tile_counts_problem(in.sd(), in.hd(), in.uhd(), tiles)) {
    return ProtocolError{field(), std::move(*problem)};
  }
  out = {static_cast<std::uint16_t>(in.sd()), static_cast<std::uint16_t>(in.hd()),
         static_cast<std::uint16_t>(in.uhd())};
  return std::nullopt;
}

template <class Field>
std::optional<ProtocolError> check(std::optional<std::string> problem, const Field& field) {
  if (problem) return ProtocolError{field(), std::move(*problem)};
  return std::nullopt;
}

/// A gaze-form entry of round_attention (`i`): F finite direction
/// fractions in each array, no counts beside them; its counts are the gaze
/// module's own tiling of the GoP, so that a served twin receives what
/// `dtec run`'s receives from the same samples.
std::optional<ProtocolError> gaze_into(const v1::UserAttention& in, int i,
                                       const SessionShape& shape, SlotReport& scratch,
                                       gaze::TileCounts& out) {
  if (in.sd() != 0 || in.hd() != 0 || in.uhd() != 0) {
    return ProtocolError{fmt::format("round_attention[{}]", i),
                         "gives both counts (sd, hd, uhd) and gaze: expected one form"};
  }
  const v1::GazeSamples& g = in.gaze();
  const int frames = shape.tiling.frames_per_gop;
  using Samples = google::protobuf::RepeatedField<double>;
  const std::pair<const Samples*, const char*> arrays[4] = {
      {&g.head_x(), "head_x"}, {&g.head_y(), "head_y"}, {&g.gaze_x(), "gaze_x"},
      {&g.gaze_y(), "gaze_y"}};
  for (const auto& [values, name] : arrays) {
    if (values->size() != frames) {
      return ProtocolError{fmt::format("round_attention[{}].gaze.{}", i, name),
                           fmt::format("expected {} samples (one per frame: frames_per_gop F), "
                                       "got {}",
                                       frames, values->size())};
    }
    for (int f = 0; f < frames; ++f) {
      if (auto problem = model::range_problem(values->Get(f), 0, 1)) {
        return ProtocolError{fmt::format("round_attention[{}].gaze.{}[{}]", i, name, f),
                             std::move(*problem)};
      }
    }
  }
  for (int f = 0; f < frames; ++f) {
    gaze::GazeSample& s = scratch.gop[static_cast<std::size_t>(f)];
    s.frame = f;
    s.head_x = g.head_x(f);
    s.head_y = g.head_y(f);
    s.gaze_x = g.gaze_x(f);
    s.gaze_y = g.gaze_y(f);
  }
  out = gaze::gop_tile_counts(scratch.gop, scratch.counter);
  return std::nullopt;
}

}  // namespace

// The Python package computes the same text without linking this module
// (python/src/config.cpp, dtec.config_hash): change both together
// (python/tests/test_client.py compares them).
std::string config_hash(const Config& config) {
  return fmt::format("{:016x}", bin::fnv1a64(to_toml(config)));
}

SlotReport::SlotReport(const SessionShape& shape)
    : gop(static_cast<std::size_t>(shape.tiling.frames_per_gop)), counter(shape.tiling) {
  const auto k = static_cast<std::size_t>(shape.users);
  round_attention.reserve(k * static_cast<std::size_t>(shape.slots_per_round));
  shown.assign(k, {0, 0, 0});
  measured.assign(k, {});
  feedback.channel_gain.assign(k, 0.0);
  feedback.rate_bias_fraction.assign(k, 0.0);
  feedback.cpu_bias_fraction.assign(k, 0.0);
}

std::optional<std::string> handshake_problem(const v1::Hello& hello, const std::string& hash,
                                             int users) {
  if (hello.protocol_version() != kProtocolVersion) {
    return fmt::format("protocol_version: the client speaks version {}, this server version {}",
                       hello.protocol_version(), kProtocolVersion);
  }
  if (hello.config_hash() != hash) {
    return fmt::format(
        "config_hash: the client's configuration hashes to '{}', this server's to '{}' (run "
        "both with the same configuration file)",
        hello.config_hash(), hash);
  }
  if (static_cast<long long>(hello.users()) != users) {
    return fmt::format("users: the client has K = {} users, this server's configuration K = {}",
                       hello.users(), users);
  }
  return std::nullopt;
}

std::optional<ProtocolError> decode_report(const v1::SlotReport& in, const SessionShape& shape,
                                           std::int64_t expected_slot, SlotReport& out) {
  if (in.slot() != expected_slot) {
    return ProtocolError{"slot", fmt::format("expected slot {}, got {} ({})", expected_slot,
                                             in.slot(),
                                             in.slot() < expected_slot ? "stale or duplicate"
                                                                       : "ahead of the session")};
  }
  out.slot = in.slot();
  const bool round_starts = in.slot() % shape.slots_per_round == 0;
  const int want_attention = round_starts ? shape.slots_per_round * shape.users : 0;
  if (in.round_attention_size() != want_attention) {
    return ProtocolError{
        "round_attention",
        round_starts ? fmt::format("slot {} starts a round: expected {} tile counts "
                                   "(slots_per_round {} x K {}), got {}",
                                   in.slot(), want_attention, shape.slots_per_round, shape.users,
                                   in.round_attention_size())
                     : fmt::format("slot {} does not start a round: expected none, got {}",
                                   in.slot(), in.round_attention_size())};
  }
  out.round_attention.resize(static_cast<std::size_t>(want_attention));  // within the reserve
  for (int i = 0; i < want_attention; ++i) {
    const v1::UserAttention& a = in.round_attention(i);
    if (auto e = a.has_gaze()
                     ? gaze_into(a, i, shape, out, out.round_attention[i])
                     : tiles_into(a, shape.tiles,
                                  [i] { return fmt::format("round_attention[{}]", i); },
                                  out.round_attention[i])) {
      return e;
    }
  }
  const int want_feedback = in.slot() == 0 ? 0 : shape.users;
  if (in.feedback_size() != want_feedback) {
    return ProtocolError{"feedback", fmt::format("expected {} entries (K = {}{}), got {}",
                                                 want_feedback, shape.users,
                                                 in.slot() == 0 ? "; none at slot 0" : "",
                                                 in.feedback_size())};
  }
  out.has_feedback = want_feedback > 0;
  for (int k = 0; k < want_feedback; ++k) {
    const v1::UserFeedback& f = in.feedback(k);
    const auto field = [k](const char* name) {
      return [k, name] { return fmt::format("feedback[{}].{}", k, name); };
    };
    if (!f.has_shown()) return ProtocolError{field("shown")(), "missing"};
    if (auto e = tiles_into(f.shown(), shape.tiles, field("shown"), out.shown[k])) return e;
    if (std::isnan(f.latency_s()) || f.latency_s() < 0) {
      return ProtocolError{field("latency_s")(),
                           fmt::format("expected a number >= 0 (or +inf), got {}", f.latency_s())};
    }
    if (auto e = check(model::number_problem(f.rate_bps(), 0, false, "a finite number >= 0"),
                       field("rate_bps"))) {
      return e;
    }
    if (auto e = check(model::number_problem(f.channel_gain(), 0, true, "a finite number > 0"),
                       field("channel_gain"))) {
      return e;
    }
    if (auto e = check(model::range_problem(f.rate_shortfall(), 0, 1), field("rate_shortfall"))) {
      return e;
    }
    if (auto e = check(model::range_problem(f.cpu_shortfall(), 0, 1), field("cpu_shortfall"))) {
      return e;
    }
    out.measured[k] = {f.delivered(), f.latency_s(), f.rate_bps()};
    out.feedback.channel_gain[k] = f.channel_gain();
    out.feedback.rate_bias_fraction[k] = f.rate_shortfall();
    out.feedback.cpu_bias_fraction[k] = f.cpu_shortfall();
  }
  return std::nullopt;
}

void encode_report(const SlotReport& report, v1::SlotReport& out) {
  out.Clear();
  out.set_slot(report.slot);
  if (!report.round_gaze.empty()) {
    for (const std::span<const gaze::GazeSample> gop : report.round_gaze) {
      v1::GazeSamples* g = out.add_round_attention()->mutable_gaze();
      for (const gaze::GazeSample& x : gop) {
        g->add_head_x(x.head_x);
        g->add_head_y(x.head_y);
        g->add_gaze_x(x.gaze_x);
        g->add_gaze_y(x.gaze_y);
      }
    }
  } else {
    for (const gaze::TileCounts& t : report.round_attention) {
      v1::UserAttention* m = out.add_round_attention();
      m->set_sd(t[0]);
      m->set_hd(t[1]);
      m->set_uhd(t[2]);
    }
  }
  if (!report.has_feedback) return;
  for (std::size_t k = 0; k < report.shown.size(); ++k) {
    v1::UserFeedback* f = out.add_feedback();
    v1::TileCounts* s = f->mutable_shown();
    s->set_sd(report.shown[k][0]);
    s->set_hd(report.shown[k][1]);
    s->set_uhd(report.shown[k][2]);
    f->set_delivered(report.measured[k].delivered);
    f->set_latency_s(report.measured[k].latency_s);
    f->set_rate_bps(report.measured[k].rate_bps);
    f->set_channel_gain(report.feedback.channel_gain[k]);
    f->set_rate_shortfall(report.feedback.rate_bias_fraction[k]);
    f->set_cpu_shortfall(report.feedback.cpu_bias_fraction[k]);
  }
}

namespace {

void encode_users(const model::Allocation& a,
                  google::protobuf::RepeatedPtrField<v1::UserAllocation>& out) {
  const int users = a.users();
  // Reuses the message's elements: a session's decisions allocate once.
  while (out.size() > users) out.RemoveLast();
  while (out.size() < users) out.Add();
  for (int k = 0; k < users; ++k) {
    v1::UserAllocation* u = out.Mutable(k);
    u->set_resolution_sd(a.resolution[k][0]);
    u->set_resolution_hd(a.resolution[k][1]);
    u->set_resolution_uhd(a.resolution[k][2]);
    u->set_bandwidth_hz(a.bandwidth_hz[k]);
    u->set_cpu_hz(a.cpu_hz[k]);
  }
}

std::optional<ProtocolError> decode_users(
    const google::protobuf::RepeatedPtrField<v1::UserAllocation>& in, const SystemConfig& system,
    const char* name, model::Allocation& out) {
  if (in.size() != system.users || out.users() != system.users) {
    return ProtocolError{name, fmt::format("expected {} entries (K), got {}", system.users,
                                           in.size())};
  }
  double b_sum = 0, f_sum = 0;
  for (int k = 0; k < system.users; ++k) {
    const v1::UserAllocation& u = in.Get(k);
    const auto field = [name, k](const char* f) {
      return [name, k, f] { return fmt::format("{}[{}].{}", name, k, f); };
    };
    const double r[3] = {u.resolution_sd(), u.resolution_hd(), u.resolution_uhd()};
    const char* names[3] = {"resolution_sd", "resolution_hd", "resolution_uhd"};
    for (int a = 0; a < 3; ++a) {
      if (auto e = check(model::number_problem(r[a], 0, true, "a finite number > 0"),
                         field(names[a]))) {
        return e;
      }
      out.resolution[k][a] = r[a];
    }
    if (auto e = check(model::number_problem(u.bandwidth_hz(), 0, false, "a finite number >= 0"),
                       field("bandwidth_hz"))) {
      return e;
    }
    if (auto e = check(model::number_problem(u.cpu_hz(), 0, false, "a finite number >= 0"),
                       field("cpu_hz"))) {
      return e;
    }
    out.bandwidth_hz[k] = u.bandwidth_hz();
    out.cpu_hz[k] = u.cpu_hz();
    b_sum += u.bandwidth_hz();
    f_sum += u.cpu_hz();
  }
  if (auto e = check(model::bandwidth_sum_problem(b_sum, system),
                     [name] { return fmt::format("{}[].bandwidth_hz", name); })) {
    return e;
  }
  return check(model::cpu_sum_problem(f_sum, system),
               [name] { return fmt::format("{}[].cpu_hz", name); });
}

}  // namespace

void encode_decision(std::int64_t slot, const model::Allocation& a, bool fallback,
                     std::int64_t durable_slot, const DecisionExtras& extras, v1::Decision& out) {
  out.set_slot(slot);
  out.set_fallback(fallback);
  out.set_durable_slot(durable_slot);
  encode_users(a, *out.mutable_users());
  if (extras.greedy) {
    encode_users(*extras.greedy, *out.mutable_greedy());
  } else {
    out.clear_greedy();
  }
  if (extras.round_stats) {
    v1::RoundStats* st = out.mutable_round_stats();
    st->set_critic_loss(extras.round_stats->critic_loss);
    st->set_mean_abs_td(extras.round_stats->mean_abs_td);
    st->set_actor_q(extras.round_stats->actor_q);
    st->set_updates(extras.round_stats->updates);
  } else {
    out.clear_round_stats();
  }
}

std::optional<ProtocolError> decode_decision(const v1::Decision& in, const SystemConfig& system,
                                             std::int64_t expected_slot, model::Allocation& out,
                                             model::Allocation& greedy, bool* has_greedy,
                                             policy::RoundStats& stats) {
  if (in.slot() != expected_slot) {
    return ProtocolError{"slot", fmt::format("expected slot {}, got {}", expected_slot, in.slot())};
  }
  if (auto e = decode_users(in.users(), system, "users", out)) return e;
  *has_greedy = in.greedy_size() > 0;
  if (*has_greedy) {
    if (auto e = decode_users(in.greedy(), system, "greedy", greedy)) return e;
  }
  const v1::RoundStats& st = in.round_stats();
  for (const auto& [x, name] : {std::pair{st.critic_loss(), "round_stats.critic_loss"},
                                std::pair{st.mean_abs_td(), "round_stats.mean_abs_td"},
                                std::pair{st.actor_q(), "round_stats.actor_q"}}) {
    if (!std::isfinite(x)) return ProtocolError{name, fmt::format("expected a finite number, got {}", x)};
  }
  stats = {st.critic_loss(), st.mean_abs_td(), st.actor_q(), st.updates()};
  return std::nullopt;
}

}  // namespace dtec::serve
