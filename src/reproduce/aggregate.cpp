#include "dtec/reproduce/aggregate.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string_view>

#include "dtec/policy/names.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "aggregate_detail.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;
using experiment::RoundMetrics;
namespace {

/// The per-round quantities the figures and tables show: each a metrics.csv
/// column and a field of Tail, in Tail's order.
struct TailMetric {
  double RoundMetrics::*column;
  MeanCi Tail::*tail;
};
constexpr std::array<TailMetric, 8> kTailMetrics = {{
    {&RoundMetrics::reward, &Tail::reward},
    {&RoundMetrics::latency_ms, &Tail::latency_ms},
    {&RoundMetrics::delivery_rate, &Tail::delivery_rate},
    {&RoundMetrics::qoe, &Tail::qoe},
    {&RoundMetrics::hfqoe, &Tail::hfqoe},
    {&RoundMetrics::greedy_reward, &Tail::greedy_reward},
    {&RoundMetrics::delivered_latency_ms, &Tail::delivered_latency_ms},
    {&RoundMetrics::p95_latency_ms, &Tail::p95_latency_ms},
}};

/// The per-round fairness columns (Fig. 8's fairness panels), averaged
/// like kTailMetrics but written to fairness.csv only, so that the
/// aggregate.csv files keep their columns.
struct FairnessMetric {
  std::string_view name;  ///< the metrics.csv column
  double (*value)(const RoundMetrics&);
  MeanCi Tail::*tail;
};
constexpr std::array<FairnessMetric, 3> kFairnessMetrics = {{
    {"jain_delivered", [](const RoundMetrics& m) { return m.jain_delivered; },
     &Tail::jain_delivered},
    {"starved_users", [](const RoundMetrics& m) { return double(m.starved_users); },
     &Tail::starved_users},
    {"longest_starvation_slots",
     [](const RoundMetrics& m) { return double(m.longest_starvation_slots); },
     &Tail::longest_starvation_slots},
}};

/// One run's means of kTailMetrics and kFairnessMetrics over its last rounds.
struct RunTail {
  std::array<double, kTailMetrics.size()> mean{};
  std::array<double, kFairnessMetrics.size()> fairness{};
  double reward() const { return mean[0]; }
};

RunTail run_tail(const std::vector<RoundMetrics>& rounds, int tail_rounds, int rounds_used) {
  RunTail t;
  const int from = rounds_used - tail_rounds;
  for (int i = from; i < rounds_used; ++i) {
    const RoundMetrics& m = rounds[static_cast<std::size_t>(i)];
    for (std::size_t f = 0; f < kTailMetrics.size(); ++f) t.mean[f] += m.*kTailMetrics[f].column;
    for (std::size_t f = 0; f < kFairnessMetrics.size(); ++f) {
      t.fairness[f] += kFairnessMetrics[f].value(m);
    }
  }
  const double n = tail_rounds;
  for (double& x : t.mean) x /= n;
  for (double& x : t.fairness) x /= n;
  return t;
}

Tail over_seeds(const std::vector<RunTail>& runs) {
  Tail out;
  std::vector<double> x(runs.size());
  for (std::size_t f = 0; f < kTailMetrics.size(); ++f) {
    for (std::size_t s = 0; s < runs.size(); ++s) x[s] = runs[s].mean[f];
    out.*kTailMetrics[f].tail = mean_ci95(x);
  }
  for (std::size_t f = 0; f < kFairnessMetrics.size(); ++f) {
    for (std::size_t s = 0; s < runs.size(); ++s) x[s] = runs[s].fairness[f];
    out.*kFairnessMetrics[f].tail = mean_ci95(x);
  }
  return out;
}

/// The tail metrics' column names, comma-separated.
std::string tail_names() {
  std::string names;
  for (const TailMetric& f : kTailMetrics) {
    names += fmt::format("{}{}", names.empty() ? "" : ",",
                         experiment::metric_column(f.column).name);
  }
  return names;
}

std::vector<MeanCi> reward_curve(const std::vector<const std::vector<RoundMetrics>*>& runs,
                                 int rounds) {
  std::vector<MeanCi> out;
  std::vector<double> x(runs.size());
  for (int t = 0; t < rounds; ++t) {
    for (std::size_t s = 0; s < runs.size(); ++s) x[s] = (*runs[s])[static_cast<std::size_t>(t)].reward;
    out.push_back(mean_ci95(x));
  }
  return out;
}

bool is_fig6(SweepParameter p) {
  return p == SweepParameter::kAlpha || p == SweepParameter::kBeta || p == SweepParameter::kMu;
}

}  // namespace

namespace aggregate_detail {

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.6g}", v);
}

std::string tail_header() {
  std::string h;
  for (const TailMetric& f : kTailMetrics) {
    const std::string_view name = experiment::metric_column(f.column).name;
    h += fmt::format(",{}_mean,{}_ci95", name, name);
  }
  return h;
}

std::string tail_cells(const Tail& t) {
  std::string s;
  for (const TailMetric& f : kTailMetrics) {
    const MeanCi& m = t.*f.tail;
    s += fmt::format(",{},{}", num(m.mean), num(m.ci95));
  }
  return s;
}

std::string fairness_header() {
  std::string h;
  for (const FairnessMetric& f : kFairnessMetrics) h += fmt::format(",{}_mean,{}_ci95", f.name, f.name);
  return h;
}

std::string fairness_cells(const Tail& t) {
  std::string s;
  for (const FairnessMetric& f : kFairnessMetrics) {
    s += fmt::format(",{},{}", num((t.*f.tail).mean), num((t.*f.tail).ci95));
  }
  return s;
}

}  // namespace aggregate_detail

using aggregate_detail::num;
using aggregate_detail::tail_cells;
using aggregate_detail::tail_header;

std::string sweep_figure(SweepParameter p) {
  switch (p) {
    case SweepParameter::kAlpha:
    case SweepParameter::kBeta:
    case SweepParameter::kMu: return "fig6";
    case SweepParameter::kUsers: return "fig8";
    case SweepParameter::kUsersScaled: return "fig8s";
    case SweepParameter::kCpuMax: return "fig9";
    case SweepParameter::kBandwidthMax: return "fig10";
    default: return "fig7";
  }
}

std::string fair_series_name(const std::string& display_name, FairnessMode mode) {
  return mode == FairnessMode::kGuarantee ? display_name + " (fair)"
                                          : fmt::format("{} (fairness {})", display_name, to_string(mode));
}

const SweepResult* Aggregates::sweep(SweepParameter p) const {
  for (const SweepResult& s : sweeps) {
    if (s.parameter == p) return &s;
  }
  return nullptr;
}

int Aggregates::curve_index(const std::string& algorithm) const {
  for (std::size_t i = 0; i < curve_algorithms.size(); ++i) {
    if (curve_algorithms[i] == algorithm) return static_cast<int>(i);
  }
  return -1;
}

std::string sweep_label(SweepParameter p) {
  switch (p) {
    case SweepParameter::kAlpha: return "β1 (degree of prioritisation)";
    case SweepParameter::kBeta: return "β2 (importance-sampling correction)";
    case SweepParameter::kMu: return "μ (freshness discount)";
    case SweepParameter::kDeadline: return "T_th (ms)";
    case SweepParameter::kHfqoeThreshold: return "hfQoE_th";
    case SweepParameter::kCompressionRatio: return "ω (compression ratio)";
    case SweepParameter::kUsers:
    case SweepParameter::kUsersScaled: return "users K";
    case SweepParameter::kCpuMax: return "f_max (GHz)";
    case SweepParameter::kBandwidthMax: return "B_max (MHz)";
  }
  return "?";
}

double sweep_display_value(SweepParameter p, double v) {
  switch (p) {
    case SweepParameter::kDeadline: return v * 1e3;
    case SweepParameter::kCpuMax: return v * 1e-9;
    case SweepParameter::kBandwidthMax: return v * 1e-6;
    default: return v;
  }
}

RunData load_runs(const Plan& plan, const fs::path& runs_dir) {
  RunData data;
  for (const RunItem& run : plan.runs) {
    const fs::path dir = runs_dir / run.id;
    std::error_code ec;
    if (!fs::exists(dir / "summary.json", ec)) {
      throw InputError(fmt::format("{}: run {} is missing or unfinished (no summary.json)",
                                   dir.string(), run.id));
    }
    const fs::path file = dir / "metrics.csv";
    auto rows = experiment::parse_metrics_csv(read_file(file), file.string());
    if (static_cast<int>(rows.size()) != run.rounds) {
      throw InputError(fmt::format("{}: holds {} rounds, the run has {}", file.string(),
                                   rows.size(), run.rounds));
    }
    data.emplace(run.id, std::move(rows));
  }
  return data;
}

Aggregates aggregate(const Plan& plan, const RunData& data) {
  const Profile& p = plan.profile;
  Aggregates a;
  a.curve_rounds = p.curve_rounds;
  a.curve_tail_rounds = p.curve_tail_rounds;
  a.sweep_tail_rounds = p.sweep_tail_rounds;
  a.curve_algorithms = p.curve_algorithms;
  auto rows = [&](const std::string& alg, const std::string& setting, int rounds,
                  std::uint64_t seed) -> const std::vector<RoundMetrics>& {
    return data.at(plan.find(alg, setting, rounds, seed).id);
  };
  std::vector<std::vector<double>> tail_rewards;  // [algorithm][seed], for the gap
  for (const std::string& alg : p.curve_algorithms) {
    std::vector<const std::vector<RoundMetrics>*> runs;
    std::vector<RunTail> tails;
    std::vector<double> rewards;
    for (std::uint64_t s : p.curve_seeds) {
      const auto& r = rows(alg, "base", p.curve_rounds, s);
      runs.push_back(&r);
      tails.push_back(run_tail(r, p.curve_tail_rounds, p.curve_rounds));
      rewards.push_back(tails.back().reward());
    }
    a.fig4.push_back(reward_curve(runs, p.curve_rounds));
    a.fig5.push_back(over_seeds(tails));
    tail_rewards.push_back(rewards);
  }
  if (const int o = a.curve_index(policy::kOracle); o >= 0) {
    const int c = a.curve_index(policy::kCausal);
    auto paired_gap = [&](int bound, std::size_t i) {
      std::vector<double> gap;
      for (std::size_t s = 0; s < p.curve_seeds.size(); ++s) {
        gap.push_back(tail_rewards[static_cast<std::size_t>(bound)][s] - tail_rewards[i][s]);
      }
      return mean_ci95(gap);
    };
    for (std::size_t i = 0; i < p.curve_algorithms.size(); ++i) {
      if (static_cast<int>(i) == o) continue;
      GapRow g{p.curve_algorithms[i], a.fig5[i].reward, paired_gap(o, i), 0};
      g.gap_percent = 100.0 * g.gap.mean / a.fig5[static_cast<std::size_t>(o)].reward.mean;
      if (c >= 0) g.causal_gap = paired_gap(c, i);
      g.deployable = plan.policies.at(g.algorithm).deployable();
      a.gaps.push_back(g);
    }
  }
  for (const SweepGrid& g : p.grids) {
    SweepResult r;
    r.parameter = g.parameter;
    r.values = g.values;
    r.algorithms = is_fig6(g.parameter) ? std::vector<std::string>{kProposedAlgorithm}
                                        : p.sweep_algorithms;
    for (const std::string& alg : r.algorithms) {
      std::vector<Tail> per_value;
      std::vector<std::vector<double>> raw;
      for (double v : g.values) {
        const std::string setting = fmt::format("{}={:g}", sweep_key(g.parameter), v);
        std::vector<RunTail> tails;
        std::vector<double> rewards;
        std::vector<const std::vector<RoundMetrics>*> runs;
        for (std::uint64_t s : p.sweep_seeds) {
          const auto& m = rows(alg, setting, p.sweep_rounds, s);
          runs.push_back(&m);
          tails.push_back(run_tail(m, p.sweep_tail_rounds, p.sweep_rounds));
          rewards.push_back(tails.back().reward());
        }
        per_value.push_back(over_seeds(tails));
        raw.push_back(rewards);
        if (is_fig6(g.parameter)) r.curves.push_back(reward_curve(runs, p.sweep_rounds));
      }
      r.tail.push_back(std::move(per_value));
      r.raw.push_back(std::move(raw));
    }
    for (FairnessMode mode : is_fig6(g.parameter) ? std::vector<FairnessMode>{} : p.sweep_fairness) {
      for (const std::string& alg : p.fairness_algorithms) {
        FairSeries f{alg, mode, {}, {}, 0};
        while (r.algorithms[f.plain] != alg) ++f.plain;  // the profile checked it is there
        for (std::size_t v = 0; v < g.values.size(); ++v) {
          const std::string setting =
              fairness_setting(fmt::format("{}={:g}", sweep_key(g.parameter), g.values[v]), mode);
          std::vector<RunTail> tails;
          for (std::uint64_t s : p.sweep_seeds) {
            tails.push_back(run_tail(rows(alg, setting, p.sweep_rounds, s), p.sweep_tail_rounds,
                                     p.sweep_rounds));
          }
          f.tail.push_back(over_seeds(tails));
          f.price.push_back(paired_difference(f.tail.back().reward, r.tail[f.plain][v].reward));
        }
        r.fair.push_back(std::move(f));
      }
    }
    a.sweeps.push_back(std::move(r));
  }
  return a;
}

void write_aggregate_csvs(const Aggregates& a, const Plan& plan, const RunData& data,
                          const fs::path& out) {
  const Profile& p = plan.profile;
  auto write = [&](const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    write_file_atomic(file, text);
  };
  if (!a.curve_algorithms.empty()) {  // Fig. 4: reward per round
    std::string agg = "round";
    for (const std::string& alg : a.curve_algorithms) agg += fmt::format(",{}_mean,{}_ci95", alg, alg);
    agg += "\n";
    for (int t = 0; t < a.curve_rounds; ++t) {
      agg += std::to_string(t + 1);
      for (const auto& curve : a.fig4) {
        agg += fmt::format(",{},{}", num(curve[static_cast<std::size_t>(t)].mean),
                           num(curve[static_cast<std::size_t>(t)].ci95));
      }
      agg += "\n";
    }
    write(out / "fig4" / "aggregate.csv", agg);
    std::string raw = "algorithm,seed,round," + tail_names() + "\n";
    for (const std::string& alg : a.curve_algorithms) {
      for (std::uint64_t s : p.curve_seeds) {
        const auto& rows = data.at(plan.find(alg, "base", p.curve_rounds, s).id);
        for (const RoundMetrics& m : rows) {
          raw += fmt::format("{},{},{}", alg, s, m.round + 1);
          for (const TailMetric& f : kTailMetrics) raw += fmt::format(",{}", num(m.*f.column));
          raw += "\n";
        }
      }
    }
    write(out / "fig4" / "raw.csv", raw);
  }
  if (!a.curve_algorithms.empty()) {  // Fig. 5: the last rounds' means per algorithm
    std::string agg = "algorithm,n" + tail_header() + "\n";
    for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
      agg += a.curve_algorithms[i] + "," + std::to_string(a.fig5[i].reward.n) +
             tail_cells(a.fig5[i]) + "\n";
    }
    write(out / "fig5" / "aggregate.csv", agg);
    std::string raw = "algorithm,seed," + tail_names() + "\n";
    for (const std::string& alg : a.curve_algorithms) {
      for (std::uint64_t s : p.curve_seeds) {
        const auto& rows = data.at(plan.find(alg, "base", p.curve_rounds, s).id);
        const RunTail t = run_tail(rows, p.curve_tail_rounds, p.curve_rounds);
        raw += fmt::format("{},{}", alg, s);
        for (double x : t.mean) raw += fmt::format(",{}", num(x));
        raw += "\n";
      }
    }
    write(out / "fig5" / "raw.csv", raw);
  }
  if (!a.gaps.empty()) {
    std::string agg =
        "algorithm,deployable,n,reward_mean,reward_ci95,gap_mean,gap_ci95,gap_percent,"
        "causal_gap_mean,causal_gap_ci95\n";
    for (const GapRow& g : a.gaps) {
      agg += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", g.algorithm, g.deployable ? 1 : 0,
                         g.gap.n, num(g.reward.mean), num(g.reward.ci95), num(g.gap.mean),
                         num(g.gap.ci95), num(g.gap_percent),
                         g.causal_gap ? num(g.causal_gap->mean) : "",
                         g.causal_gap ? num(g.causal_gap->ci95) : "");
    }
    write(out / "gap" / "aggregate.csv", agg);
  }
  // Figs. 6-10: one file per figure, one row per (parameter, value, algorithm).
  for (const char* fig : {"fig6", "fig7", "fig8", "fig8s", "fig9", "fig10"}) {
    std::string agg = "parameter,value,algorithm,n" + tail_header() + "\n";
    std::string raw = "parameter,value,algorithm,seed,tail_reward\n";
    bool any = false;
    for (const SweepResult& r : a.sweeps) {
      if (sweep_figure(r.parameter) != fig) continue;
      any = true;
      for (std::size_t v = 0; v < r.values.size(); ++v) {
        for (std::size_t al = 0; al < r.algorithms.size(); ++al) {
          agg += fmt::format("{},{},{},{}{}\n", sweep_key(r.parameter), num(r.values[v]),
                             r.algorithms[al], r.tail[al][v].reward.n, tail_cells(r.tail[al][v]));
          for (std::size_t s = 0; s < p.sweep_seeds.size(); ++s) {
            raw += fmt::format("{},{},{},{},{}\n", sweep_key(r.parameter), num(r.values[v]),
                               r.algorithms[al], p.sweep_seeds[s], num(r.raw[al][v][s]));
          }
        }
      }
      if (!r.curves.empty()) {  // Fig. 6 also per round
        std::string curves = "round";
        for (double v : r.values) {
          curves += fmt::format(",{}={}_mean,{}={}_ci95", sweep_key(r.parameter), num(v),
                                sweep_key(r.parameter), num(v));
        }
        curves += "\n";
        for (std::size_t t = 0; t < r.curves[0].size(); ++t) {
          curves += std::to_string(t + 1);
          for (const auto& c : r.curves) curves += fmt::format(",{},{}", num(c[t].mean), num(c[t].ci95));
          curves += "\n";
        }
        write(out / fig / fmt::format("aggregate-{}.csv", sweep_key(r.parameter)), curves);
      }
    }
    if (!any) continue;
    write(out / fig / "aggregate.csv", agg);
    write(out / fig / "raw.csv", raw);
  }
  // Figs. 8 and 8s's fairness panels.
  for (SweepParameter users : {SweepParameter::kUsers, SweepParameter::kUsersScaled}) {
    const SweepResult* r = a.sweep(users);
    if (!r) continue;
    std::string csv = "parameter,value,algorithm,n" + aggregate_detail::fairness_header() + "\n";
    for (std::size_t v = 0; v < r->values.size(); ++v) {
      for (std::size_t al = 0; al < r->algorithms.size(); ++al) {
        const Tail& t = r->tail[al][v];
        csv += fmt::format("{},{},{},{}", sweep_key(r->parameter), num(r->values[v]),
                           r->algorithms[al], t.reward.n) +
               aggregate_detail::fairness_cells(t) + "\n";
      }
    }
    write(out / sweep_figure(users) / "fairness.csv", csv);
  }
  aggregate_detail::write_fairness_variant_csvs(a, out);
}

}  // namespace dtec::reproduce
