// Writes the seeds of the serve_message fuzzer (fuzz/corpus/serve_message/):
// valid messages of a session of configs/paper.toml (K = 4, ΔT = 100, N =
// 16; attention as counts, and as gaze samples in the -gaze seeds), serialized, each after its mode byte (serve_message_fuzzer.cpp). Built
// beside the fuzzers (build-fuzz/fuzz/serve-message-seeds); run it when
// proto/dtec/v1/edge.proto or the configuration's hash changes:
//   build-fuzz/fuzz/serve-message-seeds fuzz/corpus/serve_message
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/model/system.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/v1/edge.pb.h"

namespace {

using namespace dtec;

void write(const std::filesystem::path& dir, const std::string& name, unsigned char mode,
           const google::protobuf::MessageLite& message) {
  std::ofstream out(dir / name, std::ios::binary);
  out.put(static_cast<char>(mode));
  out << message.SerializeAsString();
}

/// A GoP of gaze samples: the head turning slowly, the gaze wandering
/// about it (a different walk for each `seed`), inside [0, 1].
std::vector<gaze::GazeSample> gop(int frames, int seed) {
  std::vector<gaze::GazeSample> g(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    const double head = 0.3 + 0.01 * seed + 0.002 * f;
    g[f] = {f, head, 0.5, head + 0.05 * std::sin(0.7 * f + seed), 0.5 + 0.1 * std::cos(0.3 * f)};
  }
  return g;
}

/// A report of `slot` as a headset sends it: a round's attention at a
/// round's start (with `gaze_entries`, its first entries as gaze samples,
/// the rest as counts), the previous slot's feedback after slot 0.
v1::ClientMessage report(const serve::SessionShape& shape, std::int64_t slot, bool lost,
                         int gaze_entries = 0) {
  serve::SlotReport r(shape);
  r.slot = slot;
  if (slot % shape.slots_per_round == 0) {
    for (int i = 0; i < shape.slots_per_round * shape.users; ++i) {
      const auto uhd = static_cast<std::uint16_t>(1 + i % 3);
      const auto hd = static_cast<std::uint16_t>(4 + i % 10);
      r.round_attention.push_back(
          {static_cast<std::uint16_t>(shape.tiles - hd - uhd), hd, uhd});
    }
  }
  r.has_feedback = slot > 0;
  for (int k = 0; k < shape.users; ++k) {
    r.shown[k] = {static_cast<std::uint16_t>(shape.tiles - 6 - k), static_cast<std::uint16_t>(5),
                  static_cast<std::uint16_t>(1 + k)};
    const bool delivered = !(lost && k == 1);
    r.measured[k] = {delivered,
                     delivered ? 0.08 + 0.01 * k : std::numeric_limits<double>::infinity(),
                     2.0e7 + 1.0e6 * k};
    r.feedback.channel_gain[k] = 1.0e-6 * (k + 1);
    r.feedback.rate_bias_fraction[k] = k == 2 ? 1.0 : 0.05 * k;
    r.feedback.cpu_bias_fraction[k] = k == 3 ? 0.0 : 0.1;
  }
  v1::ClientMessage m;
  serve::encode_report(r, *m.mutable_report());
  for (int i = 0; i < gaze_entries && i < m.report().round_attention_size(); ++i) {
    v1::UserAttention* a = m.mutable_report()->mutable_round_attention(i);
    a->Clear();
    v1::GazeSamples* g = a->mutable_gaze();
    for (const gaze::GazeSample& s : gop(shape.tiling.frames_per_gop, i)) {
      g->add_head_x(s.head_x);
      g->add_head_y(s.head_y);
      g->add_gaze_x(s.gaze_x);
      g->add_gaze_y(s.gaze_y);
    }
  }
  return m;
}

v1::Decision decision(const SystemConfig& system, std::int64_t slot, bool fallback) {
  model::Allocation a(system.users);
  for (int k = 0; k < system.users; ++k) {
    a.resolution[k] = {fallback ? 0.125 : 0.25, fallback ? 0.25 : 0.5, 1.0};
    a.bandwidth_hz[k] = system.bandwidth_budget_hz() / system.users;
    a.cpu_hz[k] = system.cpu_budget_hz() / system.users * (fallback ? 1.0 : 0.9);
  }
  v1::Decision d;
  serve::encode_decision(slot, a, fallback, slot - slot % 100, {}, d);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: serve-message-seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const Config config = load_config(DTEC_SOURCE_DIR "/configs/paper.toml");
  const serve::SessionShape shape(config);

  v1::ClientMessage hello;
  hello.mutable_hello()->set_protocol_version(serve::kProtocolVersion);
  hello.mutable_hello()->set_config_hash(serve::config_hash(config));
  hello.mutable_hello()->set_users(static_cast<std::uint32_t>(config.system.users));
  write(dir, "hello-new", 0, hello);
  hello.mutable_hello()->set_session_id("0123456789abcdef0123456789abcdef");
  write(dir, "hello-resume", 0, hello);

  // The messages of mode 0 must be accepted: else they seed nothing past
  // the first refusal.
  for (const std::int64_t slot : {0, 1, 100}) {
    serve::SlotReport decoded(shape);
    for (const int variant : {0, 1, 2}) {  // as written: lost, gaze-form attention
      const bool lost = variant == 1;
      if (const auto e = serve::decode_report(
              report(shape, slot, lost, variant == 2 ? 8 : 0).report(), shape, slot, decoded)) {
        std::fprintf(stderr, "serve-message-seeds: report of slot %lld refused: %s\n",
                     static_cast<long long>(slot), e->text().c_str());
        return 1;
      }
    }
  }
  for (const bool fallback : {false, true}) {
    model::Allocation decoded(config.system.users), greedy(config.system.users);
    bool has_greedy = false;
    policy::RoundStats stats;
    if (const auto e = serve::decode_decision(decision(config.system, 1, fallback), config.system,
                                              1, decoded, greedy, &has_greedy, stats)) {
      std::fprintf(stderr, "serve-message-seeds: decision refused: %s\n", e->text().c_str());
      return 1;
    }
  }
  if (serve::handshake_problem(hello.hello(), serve::config_hash(config), config.system.users)) {
    std::fprintf(stderr, "serve-message-seeds: the Hello is refused\n");
    return 1;
  }
  write(dir, "report-slot0", 0, report(shape, 0, false));
  write(dir, "report-slot1", 0, report(shape, 1, false));
  write(dir, "report-slot1-lost", 0, report(shape, 1, true));
  write(dir, "report-slot57-expect-slot0", 3, report(shape, 57, false));
  write(dir, "report-slot100", 0, report(shape, 100, false));
  write(dir, "report-slot100-expect-101", 2, report(shape, 100, false));
  // Gaze-form attention: the round's first slot of every user as samples.
  write(dir, "report-slot0-gaze", 0, report(shape, 0, false, 8));
  write(dir, "report-slot100-gaze", 0, report(shape, 100, false, 8));

  write(dir, "decision-slot1", 0, decision(config.system, 1, false));
  write(dir, "decision-slot100-fallback", 0, decision(config.system, 100, true));
  write(dir, "decision-slot3-expect-2", 1, decision(config.system, 3, false));
  std::printf("seeds written: %s\n", dir.c_str());
  return 0;
}
