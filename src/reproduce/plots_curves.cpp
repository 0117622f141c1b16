// Figs. 4 and 6: reward per DT-update round, smoothed, with 95% bands.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtec/policy/names.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/util/atomic_file.hpp"
#include "plots_figures.hpp"
#include "plots_gp.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;
using gp::Format;
using gp::num;

// Per-round rewards of a few seeds swing by several units from round to
// round; a window of 2% of the rounds (at least 10) shows the trend at any
// length without hiding the first rounds' learning.
int smoothing_window(int rounds) { return std::max(10, rounds / 50); }

namespace {

/// Trailing moving average over `window` rounds (fewer at the start) of the
/// means and of the CI half-widths. The averaged half-width overstates the
/// interval of the windowed mean (rounds are not perfectly correlated): the
/// band errs wide, never narrow.
std::vector<MeanCi> smoothed(const std::vector<MeanCi>& c, int window) {
  std::vector<MeanCi> out(c.size());
  for (std::size_t t = 0; t < c.size(); ++t) {
    const std::size_t from = t + 1 >= static_cast<std::size_t>(window) ? t + 1 - window : 0;
    double mean = 0, ci = 0;
    for (std::size_t s = from; s <= t; ++s) {
      mean += c[s].mean;
      ci += std::isnan(c[s].ci95) ? 0.0 : c[s].ci95;
    }
    const double k = static_cast<double>(t - from + 1);
    out[t] = {mean / k, ci / k, c[t].n, {}};
  }
  return out;
}

/// One data block per curve, "round mean lo hi".
void write_curves(const fs::path& path, const std::vector<std::vector<MeanCi>>& curves) {
  std::string dat;
  for (const auto& c : curves) {
    for (std::size_t t = 0; t < c.size(); ++t)
      dat += gp::band_row(static_cast<double>(t + 1), c[t]);
    dat += "\n\n";
  }
  write_file_atomic(path, dat);
}

/// A y range over the smoothed means from the first full window on (the
/// first rounds' low rewards would flatten the rest; they enter from below).
std::pair<double, double> curve_range(const std::vector<std::vector<MeanCi>>& curves, int window) {
  std::vector<double> means;
  for (const auto& c : curves) {
    // Curves no longer than a window (test profiles) are shown whole.
    const std::size_t from = c.size() > static_cast<std::size_t>(window) ? window - 1 : 0;
    for (std::size_t t = from; t < c.size(); ++t) means.push_back(c[t].mean);
  }
  auto [lo, hi] = gp::span_of(means);
  if (std::isnan(lo)) return {-1, 1};
  const double pad = std::max(0.06 * (hi - lo), 0.01 * std::max(std::abs(hi), 1e-3));
  return {lo - pad, hi + pad};
}

std::string band(const std::string& data, std::size_t index, const std::string& color) {
  return fmt::format(
      "'{}' index {} using 1:3:4 with filledcurves fs transparent solid 0.2 "
      "noborder lc rgb '{}' notitle",
      data, index, color);
}

std::string line(const std::string& data, std::size_t index, const policy::PlotStyle& s,
                 double lw) {
  return fmt::format("'{}' index {} using 1:2 with lines lw {} dt {} lc rgb '{}' notitle", data,
                     index, lw, s.dash, s.color);
}

/// Axis settings of a reward-per-round panel in cell i of g.
std::string round_axes(const gp::Grid& g, int i, int panels, int rounds,
                       std::pair<double, double> y) {
  const gp::Grid::Box b = g.plot_area(i);
  const double plot_w = (b.right - b.left) * g.width(), plot_h = (b.top - b.bottom) * g.height();
  std::string s = g.place(i);
  s += fmt::format("set xrange [1:{}]\nset yrange [{}:{}]\n", std::max(rounds, 2), num(y.first),
                   num(y.second));
  s += gp::linear_tics("x", 0, rounds, plot_w) + gp::linear_tics("y", y.first, y.second, plot_h);
  s += g.bottom_of_column(i, panels) ? "set xlabel 'DT-update round'\n" : "unset xlabel\n";
  s += i % g.cols == 0 ? "set ylabel 'reward (eq. 13)'\n" : "unset ylabel\n";
  return s;
}

struct Fig4Panels {
  std::vector<std::size_t> panels, references;  ///< indices into curve_algorithms
};

/// One panel per algorithm against the same references (the 2K baseline
/// and the causal bound) where they ran; all algorithms if only those ran.
Fig4Panels fig4_panels(const Aggregates& a) {
  Fig4Panels p;
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    const std::string& alg = a.curve_algorithms[i];
    (alg == policy::kAvg2k || alg == policy::kCausal ? p.references : p.panels).push_back(i);
  }
  if (p.panels.empty()) std::swap(p.panels, p.references);
  return p;
}

/// What Fig. 4 draws, in its title (two lines on a column).
std::string fig4_title(const Aggregates& a, int window, Format f) {
  const int seeds = a.fig5.empty() ? 0 : a.fig5[0].reward.n;
  return f == Format::kPage
             ? fmt::format(
                   "Reward per DT-update round: {}-round moving average of the mean of {} "
                   "seeds; shaded: its 95% CI",
                   window, seeds)
             : fmt::format(
                   "Reward per round: {}-round moving average\\nof the mean of {} seeds; "
                   "shaded: its 95% CI",
                   window, seeds);
}

/// Fig. 4's one key: a line and a band in no panel's colour, the references.
std::string fig4_key(const registry::Registry& table, const Aggregates& a, const Fig4Panels& p) {
  std::string entries = fmt::format(
      ", keyentry with lines lw {} lc rgb '#404040' title 'algorithm of the panel'"
      ", keyentry with filledcurves fs transparent solid 0.2 lc rgb '#404040' title '95% CI'",
      gp::kCurveLw);
  for (std::size_t r : p.references) {
    const policy::PlotStyle& rs = gp::style_of(table, a.curve_algorithms[r]);
    entries += fmt::format(", keyentry with lines lw {} dt {} lc rgb '{}' title '{}'", gp::kThinLw,
                           rs.dash, rs.color, display_name(table, a.curve_algorithms[r]));
  }
  return entries;
}

gp::Drawing fig4_drawing(const registry::Registry& table, const Aggregates& a, const Fig4Panels& p,
                         const std::vector<std::vector<MeanCi>>& curves, int window, Format f) {
  gp::Grid g;
  g.format = f;
  g.cols = f == Format::kPage ? 4 : 2;
  g.cell_height = f == Format::kPage ? 1.5 : 1.2;
  const int n = static_cast<int>(p.panels.size());
  const bool key_in_cell = n % g.cols != 0;  // a free cell holds the key
  g.cells = n + (key_in_cell ? 1 : 0);
  const double title_band = f == Format::kPage ? 0.24 : 0.38;
  const int n_entries = static_cast<int>(p.references.size()) + 2;
  std::size_t chars = 22;  // "algorithm of the panel"
  for (std::size_t r : p.references)
    chars = std::max(chars, display_name(table, a.curve_algorithms[r]).size());
  const int key_cols = key_in_cell ? 1 : gp::key_columns(chars, g.width() - 0.2);
  g.top_band = title_band + (key_in_cell ? 0 : gp::key_height(n_entries, key_cols));
  const auto y = curve_range(curves, window);
  std::string body = fmt::format("set multiplot title \"{}\" font ',{}'\n",
                                 fig4_title(a, window, f), gp::kTitlePt);
  for (int i = 0; i < n; ++i) {
    const std::size_t alg = p.panels[i];
    const policy::PlotStyle& s = gp::style_of(table, a.curve_algorithms[alg]);
    body += round_axes(g, i, n, a.curve_rounds, y);
    body += fmt::format("set title '{}'\n", display_name(table, a.curve_algorithms[alg]));
    std::string plot = "plot " + band("fig4.dat", alg, s.color);
    for (std::size_t r : p.references)
      plot += ", " + line("fig4.dat", r, gp::style_of(table, a.curve_algorithms[r]), gp::kThinLw);
    plot += ", " + line("fig4.dat", alg, s, gp::kCurveLw);
    body += plot + "\n";
  }
  const double h = g.height();
  body += gp::key_panel(
      key_in_cell ? g.cell_box(n) : gp::Grid::Box{0, 1, 1 - g.top_band / h, 1 - title_band / h},
      key_cols, chars, fig4_key(table, a, p));
  return {body, g.height()};
}

}  // namespace

void draw_fig4(const registry::Registry& table, const Aggregates& a, const fs::path& dir) {
  if (a.curve_algorithms.empty()) return;  // a profile of sweeps only
  const int window = smoothing_window(a.curve_rounds);
  std::vector<std::vector<MeanCi>> curves;
  for (const auto& c : a.fig4) curves.push_back(smoothed(c, window));
  write_curves(dir / "fig4.dat", curves);
  const Fig4Panels p = fig4_panels(a);
  gp::draw(dir, "fig4", [&](Format f) { return fig4_drawing(table, a, p, curves, window, f); });
}

namespace {

std::string value_title(SweepParameter p, double v) {
  const char* symbol = p == SweepParameter::kAlpha  ? "β_1"
                       : p == SweepParameter::kBeta ? "β_2"
                                                    : "μ";
  return fmt::format("{} = {:g}", symbol, v);
}

/// Fig. 6: one panel per replay parameter, a curve per value, each panel's
/// own key below its x label.
gp::Drawing fig6_drawing(const std::vector<const SweepResult*>& panels,
                         const std::vector<std::vector<std::vector<MeanCi>>>& curves, int window,
                         Format f) {
  static const char* kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                  "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  gp::Grid g;
  g.format = f;
  g.cols = f == Format::kPage ? static_cast<int>(panels.size()) : 1;
  g.cells = static_cast<int>(panels.size());
  std::size_t values = 1;
  for (const SweepResult* r : panels) values = std::max(values, r->values.size());
  const int key_cols = gp::key_columns(10, g.cell_width());
  const double key_h = gp::key_height(static_cast<int>(values), key_cols);
  g.margins.bottom += key_h;
  g.cell_height = (f == Format::kPage ? 1.55 : 1.35) + key_h;
  g.top_band = f == Format::kPage ? 0.24 : 0.38;
  std::vector<std::vector<MeanCi>> all;
  for (const auto& c : curves) all.insert(all.end(), c.begin(), c.end());
  const auto y = curve_range(all, window);
  std::string body = fmt::format(
      "set multiplot title \"FPER-CDDPG, reward per round:{}{}-round moving average; shaded: "
      "its 95% CI\" font ',{}'\n",
      f == Format::kPage ? " " : "\\n", window, gp::kTitlePt);
  const char* letters = "abcdefgh";
  std::string keys;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const SweepResult& r = *panels[i];
    const int rounds = r.curves.empty() ? 1 : static_cast<int>(r.curves[0].size());
    body += round_axes(g, static_cast<int>(i), static_cast<int>(panels.size()), rounds, y);
    body += "set xlabel 'DT-update round'\n";
    body += fmt::format("set title '({}) {}'\n", letters[i], sweep_label(r.parameter));
    const gp::Grid::Box c = g.cell_box(static_cast<int>(i));
    const std::string data = fmt::format("fig6-{}.dat", sweep_key(r.parameter));
    std::string bands, lines, entries;
    for (std::size_t v = 0; v < r.values.size(); ++v) {
      bands += band(data, v, kColors[v % 8]) + ", ";
      lines += fmt::format("{}'{}' index {} using 1:2 with lines lw {} lc rgb '{}' notitle",
                           v ? ", " : "", data, v, gp::kCurveLw, kColors[v % 8]);
      entries += fmt::format(", keyentry with lines lw {} lc rgb '{}' title '{}'", gp::kCurveLw,
                             kColors[v % 8], value_title(r.parameter, r.values[v]));
    }
    // Each panel's key under its x label, drawn after every panel.
    keys += gp::key_panel({c.left, c.right, c.bottom, c.bottom + key_h / g.height()}, key_cols, 10,
                          entries);
    body += "plot " + bands + lines + "\n";
  }
  return {body + keys, g.height()};
}

}  // namespace

void draw_fig6(const Aggregates& a, const fs::path& dir) {
  std::vector<const SweepResult*> panels;
  for (SweepParameter p : {SweepParameter::kAlpha, SweepParameter::kBeta, SweepParameter::kMu}) {
    if (const SweepResult* r = a.sweep(p)) panels.push_back(r);
  }
  if (panels.empty()) return;
  const int window = smoothing_window(
      panels[0]->curves.empty() ? 0 : static_cast<int>(panels[0]->curves[0].size()));
  std::vector<std::vector<std::vector<MeanCi>>> curves;
  for (const SweepResult* r : panels) {
    curves.emplace_back();
    for (const auto& c : r->curves) curves.back().push_back(smoothed(c, window));
    write_curves(dir / fmt::format("fig6-{}.dat", sweep_key(r->parameter)), curves.back());
  }
  gp::draw(dir, "fig6", [&](Format f) { return fig6_drawing(panels, curves, window, f); });
}

}  // namespace dtec::reproduce
