// Fig. 5 (each measure per algorithm) and Figs. 7-10 (measures against a
// swept parameter, a line per algorithm with 95% error bars).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtec/reproduce/plots.hpp"
#include "dtec/util/atomic_file.hpp"
#include "plots_figures.hpp"
#include "plots_gp.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;
using gp::Format;
using gp::num;

namespace {

constexpr const char* kThresholdStyle = "dt 2 lw 0.6 lc rgb '#808080'";

/// A linear range that shows every value with a margin; bands and error bars
/// wider than that (two seeds give wide intervals) are clipped rather than
/// squeezing the means together.
std::pair<double, double> linear_range(const std::vector<double>& values, Axis axis) {
  auto [lo, hi] = gp::span_of(values);
  if (std::isnan(lo)) return {0, 1};
  const double pad = std::max(0.08 * (hi - lo), 0.02 * std::max(std::abs(hi), 1e-3));
  lo -= pad;
  hi += pad;
  if (axis != Axis::kSigned) lo = std::max(lo, 0.0);
  if (axis == Axis::kRate) hi = std::min(hi, 1.005);
  if (axis == Axis::kCount) hi = std::max(hi, 1.0);
  return {lo, hi};
}

/// Axis settings ("x" or "y") for the values of a measure over `length_in`.
std::string measure_axis(const std::string& xy, const Measure& m, std::vector<double> values,
                         bool log, double length_in) {
  if (!std::isnan(m.threshold)) values.push_back(m.threshold);
  if (log) {
    std::vector<double> positive;
    for (double v : values) {
      if (v > 0) positive.push_back(v);
    }
    auto [lo, hi] = gp::span_of(positive);
    if (std::isnan(lo)) lo = 1, hi = 10;
    return fmt::format("set logscale {0}\nset {0}range [{1}:{2}]\n", xy, num(lo / 1.25),
                       num(hi * 1.25)) +
           gp::log_tics(xy, lo / 1.25, hi * 1.25);
  }
  const auto [lo, hi] = linear_range(values, m.axis);
  return fmt::format("unset logscale {0}\nset {0}range [{1}:{2}]\nset m{0}tics default\n", xy,
                     num(lo), num(hi)) +
         gp::linear_tics(xy, lo, hi, length_in);
}

double plot_length(const gp::Grid& g, int cell, bool horizontal) {
  const gp::Grid::Box b = g.plot_area(cell);
  return horizontal ? (b.right - b.left) * g.width() : (b.top - b.bottom) * g.height();
}

/// Fig. 5: a dot with its 95% error bar per algorithm (the rows, named on
/// the left) and measure (the panels).
gp::Drawing fig5_drawing(const registry::Registry& table, const Aggregates& a,
                         const std::vector<Measure>& measures, Format f) {
  const int n_alg = static_cast<int>(a.curve_algorithms.size());
  std::size_t chars = 0;
  for (const std::string& alg : a.curve_algorithms)
    chars = std::max(chars, display_name(table, alg).size());
  gp::Grid g;
  g.format = f;
  g.cols = std::min<int>(static_cast<int>(measures.size()), f == Format::kPage ? 4 : 2);
  g.cells = static_cast<int>(measures.size());
  g.left_band = static_cast<double>(chars) * 0.062 + 0.05;
  g.margins.left = 0.08;
  g.margins.right = 0.14;
  g.margins.bottom = 0.3;  // tick labels only: the panel titles name the measure
  g.cell_height = n_alg * 0.13 + 0.7;
  g.top_band = f == Format::kPage ? 0.24 : 0.38;
  std::string names;
  for (int i = 0; i < n_alg; ++i) {
    names += fmt::format("{}'{}' {}", i ? ", " : "", display_name(table, a.curve_algorithms[i]),
                         n_alg - 1 - i);
  }
  const int seeds = a.fig5.empty() ? 0 : a.fig5[0].reward.n;
  std::string body = fmt::format(
      "set multiplot title \"Mean over the last {} rounds and {} seeds, 95% CI;{}dashed: "
      "T_{{th}}, hfQoE_{{th}}\" font ',{}'\n",
      a.curve_tail_rounds, seeds, f == Format::kPage ? " " : "\\n", gp::kTitlePt);
  body += fmt::format("unset key\nset yrange [-0.6:{}]\nset grid xtics ytics\n", n_alg - 0.4);
  // Beside the names a column leaves panels under 1 in wide: 8-pt titles keep them apart.
  if (f == Format::kColumn) body += fmt::format("set title font ',{}'\n", gp::kTextPt);
  const char* letters = "abcdefgh";
  for (std::size_t m = 0; m < measures.size(); ++m) {
    const Measure& me = measures[m];
    const std::string data = fmt::format("fig5-{}.dat", m + 1);
    std::vector<double> means;
    for (const Tail& t : a.fig5) means.push_back((t.*me.member).mean);
    const int cell = static_cast<int>(m);
    body += g.place(cell);
    body +=
        fmt::format("set title '({}) {}'\nunset xlabel\n", letters[m], gp::label(me.fig5_panel_title()));
    body += cell % g.cols == 0 ? fmt::format("set ytics ({})\n", names) : "set ytics 1 format ''\n";
    body += measure_axis("x", me, means, false, plot_length(g, cell, true));
    body += "unset arrow\n";
    if (!std::isnan(me.threshold)) {
      body +=
          fmt::format("set arrow from first {0}, graph 0 to first {0}, graph 1 nohead {1} back\n",
                      num(me.threshold), kThresholdStyle);
    }
    std::string plot = "plot ";
    for (int i = 0; i < n_alg; ++i) {
      const policy::PlotStyle& s = gp::style_of(table, a.curve_algorithms[i]);
      plot += fmt::format(
          "{}'{}' index {} using 2:1:3:4 with xerrorbars lw {} pt {} lc rgb '{}' notitle",
          i ? ", " : "", data, i, gp::kCurveLw, s.point, s.color);
    }
    body += plot + "\n";
  }
  return {body, g.height()};
}

}  // namespace

void draw_fig5(const registry::Registry& table, const Aggregates& a,
               const std::vector<Measure>& measures, const fs::path& dir) {
  if (a.curve_algorithms.empty()) return;
  // One file per measure, a block per algorithm: "row mean lo hi", the
  // first algorithm on the top row.
  const int n_alg = static_cast<int>(a.curve_algorithms.size());
  for (std::size_t m = 0; m < measures.size(); ++m) {
    std::string dat;
    for (int i = 0; i < n_alg; ++i)
      dat += gp::band_row(n_alg - 1 - i, a.fig5[i].*measures[m].member) + "\n\n";
    write_file_atomic(dir / fmt::format("fig5-{}.dat", m + 1), dat);
  }
  gp::draw(dir, "fig5", [&](Format f) { return fig5_drawing(table, a, measures, f); });
}

namespace {

/// The x axis of a swept parameter: a tick at every value, a margin beside
/// the first and last (users K on a log2 axis).
std::string sweep_x_axis(SweepParameter p, const std::vector<double>& raw_values) {
  std::vector<double> v;
  for (double x : raw_values) v.push_back(sweep_display_value(p, x));
  auto [lo, hi] = gp::span_of(v);
  std::string tics;
  for (double x : v) tics += (tics.empty() ? "" : ", ") + num(x);
  std::string s = fmt::format("set xtics ({})\nset format x '%g'\nunset mxtics\n", tics);
  if (p == SweepParameter::kUsers || p == SweepParameter::kUsersScaled) {
    return s + fmt::format("set logscale x 2\nset xrange [{}:{}]\n", num(lo / 1.3), num(hi * 1.3));
  }
  const double pad = lo < hi ? 0.1 * (hi - lo) : std::max(0.1 * std::abs(lo), 1.0);
  return s + fmt::format("unset logscale x\nset xrange [{}:{}]\n", num(lo - pad), num(hi + pad));
}

/// One line of a sweep figure: an algorithm, or its fairness variant (same
/// colour, dotted, open markers), with its means at every value.
struct SweepSeries {
  std::string name;
  std::string color;
  int dash = 1;
  int point = 7;
  std::vector<const Tail*> tail;  ///< [value]
};

std::vector<SweepSeries> sweep_series(const registry::Registry& table, const SweepResult& r) {
  std::vector<SweepSeries> out;
  auto per_value = [](const std::vector<Tail>& tails) {
    std::vector<const Tail*> t;
    for (const Tail& x : tails) t.push_back(&x);
    return t;
  };
  for (std::size_t al = 0; al < r.algorithms.size(); ++al) {
    const policy::PlotStyle& st = gp::style_of(table, r.algorithms[al]);
    out.push_back({display_name(table, r.algorithms[al]), st.color, st.dash, st.point,
                   per_value(r.tail[al])});
  }
  for (const FairSeries& f : r.fair) {
    const policy::PlotStyle& st = gp::style_of(table, f.algorithm);
    // gnuplot's filled markers (5, 7, 9, ...) follow their open ones (4, 6, 8, ...).
    const int open = st.point >= 5 && st.point % 2 == 1 ? st.point - 1 : st.point;
    out.push_back({fair_series_name(display_name(table, f.algorithm), f.mode), st.color, 3, open,
                   per_value(f.tail)});
  }
  return out;
}

/// The key of a sweep figure: the threshold (where a panel has one) and the
/// series, as key-only entries of the first panel.
std::string sweep_key_entries(const std::vector<SweepSeries>& series, bool threshold) {
  std::string s =
      threshold ? fmt::format(", keyentry with lines {} title 'threshold'", kThresholdStyle) : "";
  for (const SweepSeries& l : series) {
    s += fmt::format(", keyentry with linespoints lw {} dt {} pt {} lc rgb '{}' title '{}'",
                     gp::kCurveLw, l.dash, l.point, l.color, l.name);
  }
  return s;
}

struct SweepLayout {
  gp::Grid grid;
  bool key_in_cell = false;
  int key_cols = 1;
};

SweepLayout sweep_layout(std::size_t panels, std::size_t entries, std::size_t chars, Format f) {
  SweepLayout l;
  l.grid.format = f;
  l.grid.cols = std::min<int>(static_cast<int>(panels), f == Format::kPage ? 4 : 2);
  l.key_in_cell = panels % l.grid.cols != 0;
  l.grid.cells = static_cast<int>(panels) + (l.key_in_cell ? 1 : 0);
  l.grid.cell_height = f == Format::kPage ? 1.9 : 1.6;
  l.key_cols = l.key_in_cell ? 1 : gp::key_columns(chars, l.grid.width() - 0.2);
  l.grid.top_band = l.key_in_cell ? 0.02 : gp::key_height(static_cast<int>(entries), l.key_cols);
  return l;
}

gp::Drawing sweep_drawing(const registry::Registry& table, const Aggregates& a,
                          const std::vector<const SweepPanel*>& panels, const std::string& name,
                          Format f) {
  const std::vector<SweepSeries> first = sweep_series(table, *a.sweep(panels[0]->parameter));
  bool threshold = false;
  for (const SweepPanel* p : panels) threshold = threshold || !std::isnan(p->measure.threshold);
  std::size_t chars = 9;  // "threshold"
  for (const SweepSeries& l : first) chars = std::max(chars, l.name.size());
  const SweepLayout l = sweep_layout(panels.size(), first.size() + (threshold ? 1 : 0), chars, f);
  const gp::Grid& g = l.grid;
  std::string body = "set multiplot\n";
  const char* letters = "abcdefgh";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const SweepPanel& p = *panels[i];
    const SweepResult& r = *a.sweep(p.parameter);
    const std::vector<SweepSeries> series = sweep_series(table, r);
    const int cell = static_cast<int>(i);
    std::vector<double> means;
    for (const SweepSeries& line : series) {
      for (const Tail* t : line.tail) means.push_back((t->*p.measure.member).mean);
    }
    body += g.place(cell);
    body += fmt::format("set title '({}) {}'\nset xlabel '{}'\nset ylabel '{}'\n", letters[i],
                        gp::label(p.title), gp::label(sweep_label(p.parameter)),
                        gp::label(p.measure.axis_label));
    body += sweep_x_axis(p.parameter, r.values);
    body += measure_axis("y", p.measure, means, p.measure.axis == Axis::kLatency,
                         plot_length(g, cell, false));
    std::string plot = "plot ";
    if (!std::isnan(p.measure.threshold)) {
      plot += fmt::format("{} with lines {} notitle, ", num(p.measure.threshold), kThresholdStyle);
    }
    const std::string data = fmt::format("{}-{}.dat", name, i + 1);
    for (std::size_t al = 0; al < series.size(); ++al) {
      const SweepSeries& s = series[al];
      plot += fmt::format(
          "{}'{}' index {} using 1:2:3:4 with yerrorlines lw {} dt {} pt {} lc rgb '{}' notitle",
          al ? ", " : "", data, al, gp::kCurveLw, s.dash, s.point, s.color);
    }
    body += plot + "\n";
  }
  const gp::Grid::Box k =
      l.key_in_cell ? g.cell_box(g.cells - 1) : gp::Grid::Box{0, 1, 1 - g.top_band / g.height(), 1};
  body += gp::key_panel(k, l.key_cols, chars, sweep_key_entries(first, threshold));
  return {body, g.height()};
}

}  // namespace

void draw_sweep_figure(const registry::Registry& table, const Aggregates& a,
                       const std::vector<SweepPanel>& panels, const fs::path& dir,
                       const std::string& name) {
  std::vector<const SweepPanel*> present;
  for (const SweepPanel& p : panels) {
    if (a.sweep(p.parameter)) present.push_back(&p);
  }
  if (present.empty()) return;
  for (std::size_t i = 0; i < present.size(); ++i) {
    const SweepPanel& p = *present[i];
    const SweepResult& r = *a.sweep(p.parameter);
    // A log axis has no place for a bar's lower end at or below 0: it is
    // drawn to the bottom of the axis instead.
    const double floor = p.measure.axis == Axis::kLatency ? 1e-9 : -1e300;
    std::string dat;
    for (const SweepSeries& line : sweep_series(table, r)) {
      for (std::size_t v = 0; v < r.values.size(); ++v) {
        dat += gp::band_row(sweep_display_value(p.parameter, r.values[v]),
                            (*line.tail[v]).*p.measure.member, floor);
      }
      dat += "\n\n";
    }
    write_file_atomic(dir / fmt::format("{}-{}.dat", name, i + 1), dat);
  }
  gp::draw(dir, name, [&](Format f) { return sweep_drawing(table, a, present, name, f); });
}

}  // namespace dtec::reproduce
