#include "dtec/reproduce/plots.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "dtec/experiment/policy_registry.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace fs = std::filesystem;
namespace {

/// An algorithm's look, from its registry row.
const policy::PlotStyle& style_of(const std::string& algorithm) {
  return experiment::policy_info(algorithm).style;
}

/// A label in gnuplot's enhanced text: subscripts braced (f_max, not f_m ax).
std::string gp_label(std::string s) {
  for (const char* sub : {"_max", "_th"}) {
    for (std::size_t at = s.find(sub); at != std::string::npos; at = s.find(sub, at + 3)) {
      s.replace(at, std::string(sub).size(), std::string("_{") + (sub + 1) + "}");
    }
  }
  return s;
}

std::string num(double v) { return std::isnan(v) ? "NaN" : fmt::format("{:.9g}", v); }

/// The terminal-independent part of a script is written once and drawn
/// twice, to PNG and to SVG.
std::string both_terminals(const std::string& name, const std::string& body, int width,
                           int height) {
  const std::string common =
      "set encoding utf8\n"
      "set grid lc rgb '#d9d9d9' lw 1\n"
      "set border lw 1.2\n"
      "set key box opaque samplen 2.5 spacing 1.1\n"
      "set datafile missing 'NaN'\n";
  return fmt::format(
      "# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot {0}.gp` in this directory.\n"
      "set terminal pngcairo size {1},{2} enhanced font 'DejaVu Sans,11'\n"
      "set output '{0}.png'\n{3}{4}unset multiplot\nset output\n"
      "set terminal svg size {1},{2} dynamic enhanced font 'DejaVu Sans,11'\n"
      "set output '{0}.svg'\n{3}{4}unset multiplot\nset output\n",
      name, width, height, common, body);
}

/// Runs `gnuplot SCRIPT` in `dir` with its output in dir/gnuplot.log, without
/// a shell (a directory name may hold any character). Returns its exit
/// status (127: could not be started, e.g. not installed).
int spawn_gnuplot(const fs::path& dir, const std::string& script_name) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "gnuplot.log",
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::string program = "gnuplot";
  std::string arg = script_name;
  char* argv[] = {program.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return 127;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void run_gnuplot(const fs::path& dir, const std::string& name, const std::string& script) {
  write_file_atomic(dir / (name + ".gp"), script);
  const int rc = spawn_gnuplot(dir, name + ".gp");
  if (rc != 0) {
    std::string log;
    try {
      log = read_file(dir / "gnuplot.log");
    } catch (const InputError&) {
    }
    if (log.size() > 600) log = "..." + log.substr(log.size() - 600);
    throw InputError(fmt::format(
        "{}: gnuplot failed (exit status {}): {}; is gnuplot installed (Debian gnuplot-nox, "
        "scripts/install-deps.sh)?",
        (dir / (name + ".gp")).string(), rc, log.empty() ? "no output" : log));
  }
  std::error_code ec;
  fs::remove(dir / "gnuplot.log", ec);
}

/// A y range that shows every mean with a margin; bands and error bars wider
/// than that (two seeds give wide intervals) are clipped rather than
/// squeezing the curves flat. `cap` bounds it (rates never exceed 1).
std::string yrange_of(const std::vector<double>& means, double floor = -1e300, double cap = 1e300) {
  double lo = 1e300, hi = -1e300;
  for (double m : means) {
    if (std::isnan(m)) continue;
    lo = std::min(lo, m);
    hi = std::max(hi, m);
  }
  if (lo > hi) return "set yrange [*:*]\n";
  const double pad = std::max(0.08 * (hi - lo), 0.02 * std::max(std::abs(hi), 1e-3));
  return fmt::format("set yrange [{}:{}]\n", num(std::max(floor, lo - pad)),
                     num(std::min(cap, hi + pad)));
}

/// "mean lo hi" columns of a band or an error bar.
std::string band_row(double x, const MeanCi& m) {
  const double ci = std::isnan(m.ci95) ? 0.0 : m.ci95;
  return fmt::format("{} {} {} {}\n", num(x), num(m.mean), num(m.mean - ci), num(m.mean + ci));
}

/// Per-round curves with shaded 95% bands: one data block per curve.
std::string curves_plot(const fs::path& dir, const std::string& data_name,
                        const std::vector<std::vector<MeanCi>>& curves,
                        const std::vector<std::string>& titles,
                        const std::vector<std::string>& colors, const std::vector<int>& dashes) {
  std::string dat;
  for (const auto& c : curves) {
    for (std::size_t t = 0; t < c.size(); ++t) dat += band_row(static_cast<double>(t + 1), c[t]);
    dat += "\n\n";
  }
  write_file_atomic(dir / data_name, dat);
  std::string bands, lines;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    bands += fmt::format("'{}' index {} using 1:3:4 with filledcurves fs transparent solid 0.18 "
                         "noborder lc rgb '{}' notitle, ",
                         data_name, i, colors[i]);
    lines += fmt::format("{}'{}' index {} using 1:2 with lines lw 1.6 dt {} lc rgb '{}' title '{}'",
                         i ? ", " : "", data_name, i, dashes[i], colors[i], titles[i]);
  }
  return "plot " + bands + lines + "\n";
}

}  // namespace

std::string display_name(const std::string& algorithm) {
  return experiment::policy_info(algorithm).display_name;
}

namespace {

void draw_fig4(const Aggregates& a, const fs::path& dir) {
  std::vector<std::string> titles, colors;
  std::vector<int> dashes;
  for (const std::string& alg : a.curve_algorithms) {
    const policy::PlotStyle& s = style_of(alg);
    titles.push_back(display_name(alg));
    colors.push_back(s.color);
    dashes.push_back(s.dash);
  }
  std::string body = fmt::format(
      "set title 'Reward per DT-update round (mean of {} seeds, 95% CI shaded)'\n"
      "set xlabel 'DT-update round (100 slots each)'\nset ylabel 'reward (eq. 13)'\n"
      "set key outside right center vertical\nset xrange [1:{}]\n",
      a.fig5.empty() ? 0 : a.fig5[0].reward.n, a.curve_rounds);
  std::vector<double> means;
  for (const auto& c : a.fig4) {
    for (const MeanCi& m : c) means.push_back(m.mean);
  }
  body += yrange_of(means);
  body += curves_plot(dir, "fig4.dat", a.fig4, titles, colors, dashes);
  run_gnuplot(dir, "fig4", both_terminals("fig4", body, 1150, 600));
}

void draw_fig5(const Aggregates& a, const fs::path& dir) {
  std::string dat;
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    const Tail& t = a.fig5[i];
    auto ci = [](const MeanCi& m) { return std::isnan(m.ci95) ? 0.0 : m.ci95; };
    dat += fmt::format("\"{}\" {} {} {} {} {} {} {} {}\n", display_name(a.curve_algorithms[i]),
                       num(t.latency_ms.mean), num(ci(t.latency_ms)), num(t.delivery_rate.mean),
                       num(ci(t.delivery_rate)), num(t.qoe.mean), num(ci(t.qoe)),
                       num(t.hfqoe.mean), num(ci(t.hfqoe)));
  }
  write_file_atomic(dir / "fig5.dat", dat);
  double lat_hi = 0, qoe_hi = 0, deliv_lo = 1, hf_lo = 1;
  for (const Tail& t : a.fig5) {
    lat_hi = std::max(lat_hi, t.latency_ms.mean);
    qoe_hi = std::max(qoe_hi, t.qoe.mean);
    deliv_lo = std::min(deliv_lo, t.delivery_rate.mean);
    hf_lo = std::min(hf_lo, t.hfqoe.mean);
  }
  auto rate_floor = [](double lo) { return std::max(0.0, std::floor((lo - 0.03) * 20) / 20); };
  const std::string common =
      "set style data histograms\nset style histogram errorbars gap 1.5 lw 1.2\n"
      "set style fill solid 0.55 border -1\nset boxwidth 0.8\n"
      "set xtics rotate by -25 left nomirror\nset ytics nomirror\nset y2tics\n"
      "set key top left\nset grid y\nset bmargin 7\n";
  std::string body = "set multiplot layout 1,2\n" + common;
  body += fmt::format(
      "set title '(a) latency and delivery rate, last {} rounds'\n"
      "set ylabel 'average latency (ms)'\nset y2label 'successful delivery rate'\n"
      "set yrange [0:{}]\nset y2range [{}:1.005]\n"
      "plot 'fig5.dat' using 2:3:xtic(1) lc rgb '#0072B2' title 'latency', "
      "'' using 0:4:5 axes x1y2 with yerrorbars pt 7 ps 1.3 lc rgb '#D00000' title 'delivery rate'\n",
      a.curve_tail_rounds, num(1.3 * lat_hi), num(rate_floor(deliv_lo)));
  body += fmt::format(
      "set title '(b) QoE and horizon-fairness QoE'\n"
      "set ylabel 'average QoE per user'\nset y2label 'hfQoE'\nset yrange [0:{}]\n"
      "set y2range [{}:1.005]\n"
      "plot 'fig5.dat' using 6:7:xtic(1) lc rgb '#009E73' title 'QoE', "
      "'' using 0:8:9 axes x1y2 with yerrorbars pt 7 ps 1.3 lc rgb '#D00000' title 'hfQoE'\n",
      num(1.3 * qoe_hi), num(rate_floor(hf_lo)));
  run_gnuplot(dir, "fig5", both_terminals("fig5", body, 1300, 600));
}

void draw_fig6(const Aggregates& a, const fs::path& dir) {
  std::vector<const SweepResult*> panels;
  for (SweepParameter p : {SweepParameter::kAlpha, SweepParameter::kBeta, SweepParameter::kMu}) {
    if (const SweepResult* r = a.sweep(p)) panels.push_back(r);
  }
  if (panels.empty()) return;
  static const char* kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                  "#56B4E9", "#000000", "#F0E442"};
  std::string body = fmt::format("set multiplot layout 1,{}\n", panels.size());
  body += "set xlabel 'DT-update round'\nset ylabel 'reward (eq. 13)'\nset key bottom right\n";
  const char* letters = "abc";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const SweepResult& r = *panels[i];
    std::vector<std::string> titles, colors;
    std::vector<int> dashes;
    for (std::size_t v = 0; v < r.values.size(); ++v) {
      titles.push_back(fmt::format("{} = {:g}", sweep_key(r.parameter) == "alpha"  ? "β_1"
                                                : sweep_key(r.parameter) == "beta" ? "β_2"
                                                                                   : "μ",
                                   r.values[v]));
      colors.push_back(kColors[v % 8]);
      dashes.push_back(1);
    }
    body += fmt::format("set title '({}) FPER-CDDPG, {}'\nset xrange [1:{}]\n", letters[i],
                        sweep_label(r.parameter), r.curves.empty() ? 1 : r.curves[0].size());
    std::vector<double> means;
    for (const auto& c : r.curves) {
      for (const MeanCi& m : c) means.push_back(m.mean);
    }
    body += yrange_of(means);
    body += curves_plot(dir, fmt::format("fig6-{}.dat", sweep_key(r.parameter)), r.curves,
                        titles, colors, dashes);
  }
  run_gnuplot(dir, "fig6", both_terminals("fig6", body, 500 * static_cast<int>(panels.size()), 520));
}

/// One metric of a sweep against the parameter's value, a line per
/// algorithm with 95% error bars.
struct Panel {
  SweepParameter parameter;
  MeanCi Tail::*metric;
  std::string ylabel;
  double threshold = std::nan("");  ///< a dashed horizontal line (T_th, hfQoE_th)
};

void draw_sweep_figure(const Aggregates& a, const fs::path& dir, const std::string& name,
                       const std::vector<Panel>& panels, int columns) {
  std::vector<const Panel*> present;
  for (const Panel& p : panels) {
    if (a.sweep(p.parameter)) present.push_back(&p);
  }
  if (present.empty()) return;
  const int rows = (static_cast<int>(present.size()) + columns - 1) / columns;
  std::string body = fmt::format("set multiplot layout {},{}\n", rows,
                                 std::min<int>(columns, static_cast<int>(present.size())));
  const char* letters = "abcdefgh";
  for (std::size_t i = 0; i < present.size(); ++i) {
    const Panel& p = *present[i];
    const SweepResult& r = *a.sweep(p.parameter);
    const std::string data = fmt::format("{}-{}.dat", name, i + 1);
    std::string dat;
    for (std::size_t al = 0; al < r.algorithms.size(); ++al) {
      for (std::size_t v = 0; v < r.values.size(); ++v) {
        dat += band_row(sweep_display_value(p.parameter, r.values[v]), r.tail[al][v].*p.metric);
      }
      dat += "\n\n";
    }
    write_file_atomic(dir / data, dat);
    std::vector<double> means;
    for (const auto& per_alg : r.tail) {
      for (const Tail& t : per_alg) means.push_back((t.*p.metric).mean);
    }
    if (!std::isnan(p.threshold)) means.push_back(p.threshold);
    const bool rate = p.metric == &Tail::delivery_rate || p.metric == &Tail::hfqoe;
    double lo = 1e300, hi = 0;
    for (double m : means) {
      if (!std::isnan(m) && m > 0) lo = std::min(lo, m), hi = std::max(hi, m);
    }
    if (p.metric == &Tail::latency_ms && lo < hi && hi / lo > 30) {
      // Starved users' latencies span orders of magnitude: a log axis keeps
      // the threshold and the well-served settings readable.
      body += fmt::format("set logscale y\nset yrange [{}:{}]\n", num(lo / 1.5), num(hi * 1.5));
    } else {
      body += "unset logscale y\n";
      body += yrange_of(means, p.metric == &Tail::reward ? -1e300 : 0.0, rate ? 1.005 : 1e300);
    }
    // One legend for the figure, on its first panel.
    body += i == 0 ? "set key top left box opaque\n" : "unset key\n";
    body += fmt::format("set title '({}) {}'\nset xlabel '{}'\nset ylabel '{}'\n", letters[i],
                        p.ylabel, gp_label(sweep_label(p.parameter)), p.ylabel);
    body += p.parameter == SweepParameter::kUsers ? "set logscale x 2\nset xtics 2\n"
                                                  : "unset logscale x\nset xtics autofreq\n";
    body += "set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08\n";
    std::string plot = "plot ";
    if (!std::isnan(p.threshold)) {
      plot += fmt::format("{} with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{{th}}, "
                          "hfQoE_{{th}})', ",
                          num(p.threshold));
    }
    for (std::size_t al = 0; al < r.algorithms.size(); ++al) {
      const policy::PlotStyle& s = style_of(r.algorithms[al]);
      plot += fmt::format("{}'{}' index {} using 1:2:3:4 with yerrorlines lw 1.6 dt {} pt {} ps 0.9 "
                          "lc rgb '{}' title '{}'",
                          al ? ", " : "", data, al, s.dash, s.point, s.color,
                          display_name(r.algorithms[al]));
    }
    body += plot + "\n";
  }
  run_gnuplot(dir, name,
              both_terminals(name, body, 520 * std::min<int>(columns, static_cast<int>(present.size())),
                             440 * rows));
}

}  // namespace

void draw_figures(const Aggregates& a, const Plan& plan, const fs::path& out) {
  const SystemConfig& sys = plan.profile.config.system;
  draw_fig4(a, out / "fig4");
  draw_fig5(a, out / "fig5");
  draw_fig6(a, out / "fig6");
  draw_sweep_figure(a, out / "fig7", "fig7",
                    {{SweepParameter::kDeadline, &Tail::reward, "reward (eq. 13)"},
                     {SweepParameter::kHfqoeThreshold, &Tail::reward, "reward (eq. 13)"},
                     {SweepParameter::kCompressionRatio, &Tail::reward, "reward (eq. 13)"}},
                    3);
  auto resource_panels = [&](SweepParameter p) {
    return std::vector<Panel>{
        {p, &Tail::latency_ms, "average latency (ms)", sys.deadline_s * 1e3},
        {p, &Tail::delivery_rate, "successful delivery rate"},
        {p, &Tail::qoe, "average QoE per user"},
        {p, &Tail::hfqoe, "hfQoE", sys.hfqoe_th}};
  };
  draw_sweep_figure(a, out / "fig8", "fig8", resource_panels(SweepParameter::kUsers), 2);
  draw_sweep_figure(a, out / "fig9", "fig9", resource_panels(SweepParameter::kCpuMax), 2);
  draw_sweep_figure(a, out / "fig10", "fig10", resource_panels(SweepParameter::kBandwidthMax), 2);
}

}  // namespace dtec::reproduce
