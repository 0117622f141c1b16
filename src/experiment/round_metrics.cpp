#include "dtec/experiment/round_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include "csv_rows.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

using M = RoundMetrics;
using F = MetricColumn::Format;

constexpr std::array<MetricColumn, 27> kColumns = {{
    {"round", &M::round, F::kRound, false},
    {"reward", &M::reward, F::kFixed, true},
    {"greedy_reward", &M::greedy_reward, F::kFixed, true},
    {"latency_ms", &M::latency_ms, F::kFixed, true},
    {"delivery_rate", &M::delivery_rate, F::kFixed, true},
    {"delivered_latency_ms", &M::delivered_latency_ms, F::kFixed, true},
    {"p95_latency_ms", &M::p95_latency_ms, F::kFixed, true},
    {"qoe", &M::qoe, F::kFixed, true},
    {"hfqoe", &M::hfqoe, F::kFixed, true},
    {"twin_reward", &M::twin_reward, F::kFixed, true},
    {"desync_ms", &M::desync_ms, F::kFixed, true},
    {"twin_latency_ms", &M::twin_latency_ms, F::kFixed, false},
    {"qoe_penalty_rate", &M::qoe_penalty_rate, F::kFixed, true},
    {"hfqoe_penalty_rate", &M::hfqoe_penalty_rate, F::kFixed, true},
    {"rate_bias_true", &M::rate_bias_true, F::kFixed, false},
    {"rate_bias_est", &M::rate_bias_est, F::kFixed, false},
    {"cpu_bias_true", &M::cpu_bias_true, F::kFixed, false},
    {"cpu_bias_est", &M::cpu_bias_est, F::kFixed, false},
    {"infinite_latencies", &M::infinite_latencies, F::kCount, false},
    {"critic_loss", &M::critic_loss, F::kGeneral, false},
    {"mean_abs_td", &M::mean_abs_td, F::kGeneral, false},
    {"updates", &M::updates, F::kCount, false},
    {"actor_q", &M::actor_q, F::kGeneral, false},
    // Not means over rounds in summary.json: its fairness keys are computed
    // from users.csv's rows (summary.cpp).
    {"jain_delivered", &M::jain_delivered, F::kFixed, false},
    {"jain_qoe", &M::jain_qoe, F::kFixed, false},
    {"starved_users", &M::starved_users, F::kCount, false},
    {"longest_starvation_slots", &M::longest_starvation_slots, F::kCount, false},
}};

void append_cell(std::string& out, const MetricColumn& c, const RoundMetrics& m) {
  std::visit(
      [&](auto member) {
        const auto v = m.*member;
        auto it = std::back_inserter(out);
        if constexpr (std::is_floating_point_v<decltype(v)>) {
          if (c.format == F::kGeneral) {
            fmt::format_to(it, "{:.6g}", v);
          } else {
            fmt::format_to(it, "{:.6f}", v);
          }
        } else {
          fmt::format_to(it, "{}", c.format == F::kRound ? v + 1 : v);
        }
      },
      c.member);
}

/// One field of a metrics.csv row; InputError naming the file, line and column.
}  // namespace

std::span<const MetricColumn> metric_columns() { return kColumns; }

double delivered_latency_ms(double delivered_sum_s, int delivered, double deadline_s) {
  return 1e3 * (delivered > 0 ? delivered_sum_s / delivered : deadline_s);
}

double p95_latency_ms(std::span<double> latencies_s) {
  const std::size_t n = latencies_s.size();
  if (n == 0) return 0;
  // NaN has no rank (and breaks nth_element's ordering).
  for (const double t : latencies_s) {
    if (std::isnan(t)) throw std::logic_error("p95_latency_ms: a NaN latency");
  }
  const std::size_t rank = (95 * n + 99) / 100;  // ⌈0.95·n⌉, 1-based, exact in integers
  const auto nth = latencies_s.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(latencies_s.begin(), nth, latencies_s.end());
  return std::min(1e3 * *nth, kLatencyCap_ms);
}

const MetricColumn& metric_column(double RoundMetrics::*member) {
  for (const MetricColumn& c : kColumns) {
    const auto* d = std::get_if<double RoundMetrics::*>(&c.member);
    if (d && *d == member) return c;
  }
  throw std::logic_error("metric_column: a member without a column");
}

std::string metrics_csv(const std::vector<RoundMetrics>& rounds) {
  std::string out;
  for (const MetricColumn& c : kColumns) {
    if (!out.empty()) out += ',';
    out += c.name;
  }
  out += '\n';
  for (const RoundMetrics& m : rounds) {
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      if (i > 0) out += ',';
      append_cell(out, kColumns[i], m);
    }
    out += '\n';
  }
  return out;
}

std::vector<RoundMetrics> parse_metrics_csv(std::string_view text, std::string_view name) {
  std::vector<RoundMetrics> rows;
  const auto header = [](std::size_t c) { return kColumns[c].name; };
  const auto row = [&](int line, const std::array<std::string_view, kColumns.size()>& cells) {
    RoundMetrics m;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const MetricColumn& col = kColumns[c];
      std::visit(
          [&](auto member) {
            using T = std::remove_reference_t<decltype(m.*member)>;
            m.*member = detail::parse_csv_number<T>(cells[c], name, line, col.name);
          },
          col.member);
      if (col.format == F::kRound) {
        int& round = m.*std::get<int RoundMetrics::*>(col.member);
        if (--round != static_cast<int>(rows.size())) {
          throw InputError(fmt::format("{}:{}: expected round {}, got {}", name, line,
                                       rows.size() + 1, cells[c]));
        }
      }
    }
    rows.push_back(m);
  };
  if (detail::for_each_csv_row<kColumns.size()>(text, name, "metrics.csv", header, row) == 0) {
    throw InputError(fmt::format("{}: empty file, expected a metrics.csv", name));
  }
  return rows;
}

}  // namespace dtec::experiment
