// The service's message translation (serve/protocol.hpp), on the server's
// hot path once per report: decode_report of a report with feedback (every
// slot) and of a round's first report (ΔT × K attention counts besides), and
// the client's decode_decision, at K = 4 and 16.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "dtec/model/system.hpp"
#include "dtec/serve/protocol.hpp"
#include "dtec/v1/edge.pb.h"

namespace {

using namespace dtec;

v1::SlotReport report_message(const serve::SessionShape& shape, std::int64_t slot) {
  serve::SlotReport r(shape);
  r.slot = slot;
  if (slot % shape.slots_per_round == 0) {
    for (int i = 0; i < shape.slots_per_round * shape.users; ++i) r.round_attention.push_back({11, 4, 1});
  }
  r.has_feedback = slot > 0;
  for (int k = 0; k < shape.users; ++k) {
    r.shown[k] = {10, 5, 1};
    r.measured[k] = {true, 0.1, 2e7};
    r.feedback.channel_gain[k] = 1e-6;
    r.feedback.rate_bias_fraction[k] = 0.1;
    r.feedback.cpu_bias_fraction[k] = 0.05;
  }
  v1::SlotReport m;
  serve::encode_report(r, m);
  return m;
}

/// range(0) = K, range(1) = 1: a round's first slot (with its attention).
void BM_Serve_DecodeReport(benchmark::State& state) {
  const Config config = bench::config_for(static_cast<int>(state.range(0)));
  const serve::SessionShape shape(config);
  const std::int64_t slot = state.range(1) != 0 ? 100 : 101;
  const v1::SlotReport m = report_message(shape, slot);
  serve::SlotReport out(shape);
  for (auto _ : state) {
    auto e = serve::decode_report(m, shape, slot, out);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_Serve_DecodeReport)->ArgsProduct({{4, 16}, {0, 1}})->ArgNames({"K", "round"});

void BM_Serve_DecodeDecision(benchmark::State& state) {
  const Config config = bench::config_for(static_cast<int>(state.range(0)));
  const int users = config.system.users;
  model::Allocation a(users);
  for (int k = 0; k < users; ++k) {
    a.resolution[k] = {0.2, 0.4, 1.0};
    a.bandwidth_hz[k] = config.system.bandwidth_budget_hz() / users;
    a.cpu_hz[k] = config.system.cpu_budget_hz() / users;
  }
  v1::Decision d;
  serve::encode_decision(7, a, false, 0, {}, d);
  model::Allocation out(users), greedy(users);
  bool has_greedy = false;
  policy::RoundStats stats;
  for (auto _ : state) {
    auto e = serve::decode_decision(d, config.system, 7, out, greedy, &has_greedy, stats);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_Serve_DecodeDecision)->Arg(4)->Arg(16)->ArgName("K");

}  // namespace
