#include "dtec/reproduce/plots.hpp"

#include "plots_figures.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;

std::string display_name(const registry::Registry& table, const std::string& algorithm) {
  return table.at(algorithm).display_name;
}

namespace {

/// A latency measure: log axis in the sweeps, the deadline T_th dashed.
/// `fig5_title`: a narrow column panel's title, at most 18 characters with
/// its letter (the report's text says what each measure is).
Measure latency(MeanCi Tail::*member, std::string title, std::string fig5_title,
                const SystemConfig& sys) {
  return {member, title, "latency (ms)", Axis::kLatency, sys.deadline_s * 1e3, fig5_title};
}

/// The per-setting measures of Fig. 5 and of Figs. 8-10, one panel each.
std::vector<Measure> resource_measures(const SystemConfig& sys) {
  return {latency(&Tail::latency_ms, "average latency", "latency (ms)", sys),
          latency(&Tail::delivered_latency_ms, "latency of delivered FoVs", "delivered (ms)", sys),
          latency(&Tail::p95_latency_ms, "p95 latency", "p95 (ms)", sys),
          {&Tail::delivery_rate, "delivery rate", "delivery rate", Axis::kRate},
          {&Tail::qoe, "average QoE", "QoE per user", Axis::kNonNeg},
          {&Tail::hfqoe, "hfQoE", "hfQoE", Axis::kRate, sys.hfqoe_th}};
}

/// A sweep panel's title for measure `m` (at most 22 characters, the page
/// format's four columns): the latency measures say which (user, slot)
/// pairs they cover, which Fig. 5's column titles cannot.
std::string sweep_title(const Measure& m) {
  if (m.member == &Tail::latency_ms) return "latency: finite T_k";
  if (m.member == &Tail::delivered_latency_ms) return "delivered FoVs only";
  if (m.member == &Tail::p95_latency_ms) return "p95: all (user, slot)";
  return m.title;
}

std::vector<SweepPanel> resource_panels(SweepParameter p, const SystemConfig& sys) {
  std::vector<SweepPanel> panels;
  for (Measure m : resource_measures(sys)) {
    // Undelivered FoVs rank at the cap: a p95 there means ≥ 5% never arrived.
    if (m.member == &Tail::p95_latency_ms) m.axis_label = "p95 (ms), lost at cap";
    panels.push_back({p, m, sweep_title(m)});
  }
  if (p == SweepParameter::kUsers || p == SweepParameter::kUsersScaled) {
    // More users share the cell: who is left behind?
    panels.push_back(
        {p, {&Tail::jain_delivered, "fairness", "Jain's index", Axis::kRate},
         "fairness of deliveries"});
    panels.push_back(
        {p, {&Tail::starved_users, "starved users", "users per round", Axis::kCount},
         "starved users"});
  }
  return panels;
}

}  // namespace

void draw_figures(const Aggregates& a, const Plan& plan, const fs::path& out) {
  const SystemConfig& sys = plan.profile.config.system;
  const registry::Registry& table = plan.policies;
  draw_fig4(table, a, out / "fig4");
  draw_fig5(table, a, resource_measures(sys), out / "fig5");
  draw_fig6(a, out / "fig6");
  const Measure reward{&Tail::reward, "reward", "reward (eq. 13)", Axis::kSigned};
  draw_sweep_figure(table, a,
                    {{SweepParameter::kDeadline, reward, "deadline T_th"},
                     {SweepParameter::kHfqoeThreshold, reward, "fairness hfQoE_th"},
                     {SweepParameter::kCompressionRatio, reward, "compression ratio ω"}},
                    out / "fig7", "fig7");
  draw_sweep_figure(table, a, resource_panels(SweepParameter::kUsers, sys), out / "fig8", "fig8");
  draw_sweep_figure(table, a, resource_panels(SweepParameter::kUsersScaled, sys), out / "fig8s",
                    "fig8s");
  draw_sweep_figure(table, a, resource_panels(SweepParameter::kCpuMax, sys), out / "fig9", "fig9");
  draw_sweep_figure(table, a, resource_panels(SweepParameter::kBandwidthMax, sys), out / "fig10",
                    "fig10");
}

}  // namespace dtec::reproduce
