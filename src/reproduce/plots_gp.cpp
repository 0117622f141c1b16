#include "plots_gp.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce::gp {
namespace fs = std::filesystem;

double width_of(Format f) { return f == Format::kColumn ? kColumnWidthIn : kPageWidthIn; }

const policy::PlotStyle& style_of(const registry::Registry& table, const std::string& algorithm) {
  return table.at(algorithm).style;
}

std::string label(std::string s) {
  for (const char* sub : {"_max", "_th"}) {
    for (std::size_t at = s.find(sub); at != std::string::npos; at = s.find(sub, at + 3)) {
      s.replace(at, std::string(sub).size(), std::string("_{") + (sub + 1) + "}");
    }
  }
  // Labels go between single quotes, where gnuplot writes one as two.
  for (std::size_t at = s.find('\''); at != std::string::npos; at = s.find('\'', at + 2)) {
    s.insert(at, 1, '\'');
  }
  return s;
}

std::string num(double v) { return std::isnan(v) ? "NaN" : fmt::format("{:.9g}", v); }

std::string band_row(double x, const MeanCi& m, double floor) {
  const double ci = std::isnan(m.ci95) ? 0.0 : m.ci95;
  return fmt::format("{} {} {} {}\n", num(x), num(m.mean), num(std::max(floor, m.mean - ci)),
                     num(m.mean + ci));
}

Grid::Box Grid::cell_box(int cell) const {
  const int r = cell / cols, c = cell % cols;
  const double w = width(), h = height();
  const double x0 = left_band + c * cell_width(), top = h - top_band - r * cell_height;
  return {x0 / w, (x0 + cell_width()) / w, (top - cell_height) / h, top / h};
}

Grid::Box Grid::plot_area(int cell) const {
  const Box b = cell_box(cell);
  const double w = width(), h = height();
  return {b.left + margins.left / w, b.right - margins.right / w, b.bottom + margins.bottom / h,
          b.top - margins.top / h};
}

std::string Grid::place(int cell) const {
  const Box b = plot_area(cell);
  return fmt::format(
      "set lmargin at screen {}\nset rmargin at screen {}\nset bmargin at screen {}\n"
      "set tmargin at screen {}\n",
      num(b.left), num(b.right), num(b.bottom), num(b.top));
}

// gnuplot sizes a key entry as about 0.07 in per character of its longest
// title at 8 pt plus `width`; long titles need less than it reserves, short
// ones (with subscripts) more.
int key_width_adjust(std::size_t chars) { return chars > 15 ? -3 : 1; }

int key_columns(std::size_t chars, double width_in) {
  const double entry = (static_cast<double>(chars) + 4.5 + key_width_adjust(chars)) * 0.07;
  return std::max(1, static_cast<int>(width_in / entry));
}

double key_height(int entries, int columns) {
  return ((entries + columns - 1) / columns) * 0.14 + 0.1;
}

std::string key_panel(const Grid::Box& region, int columns, std::size_t chars,
                      const std::string& entries) {
  // A key of its own plot gets the region's width for its columns (a key
  // placed from a panel gets only that panel's); -1 is off the y range, a
  // plot needs one element that is not a keyentry.
  return fmt::format(
      "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset grid\n"
      "unset arrow\nunset logscale\nset xrange [0:1]\nset yrange [0:1]\n"
      "set lmargin at screen {}\nset rmargin at screen {}\nset bmargin at screen {}\n"
      "set tmargin at screen {}\n"
      "set key inside center center horizontal maxcols {} Left reverse samplen 1.5 spacing 1 "
      "width {} nobox noopaque\n"
      "plot -1 notitle{}\n",
      num(region.left), num(region.right), num(region.bottom), num(region.top), columns,
      key_width_adjust(chars), entries);
}

std::string linear_tics(const std::string& axis, double lo, double hi, double length_in) {
  if (!(lo < hi)) return fmt::format("set {}tics autofreq\n", axis);
  // About one labelled tick per 0.25 in keeps 8-pt labels apart.
  const double most = std::max(3.0, std::floor(length_in / 0.25));
  const double raw = (hi - lo) / most;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (double f : {1.0, 2.0, 2.5, 5.0}) {
    if (f * decade >= raw) {
      step = f * decade;
      break;
    }
  }
  return fmt::format("set {}tics {}\n", axis, num(step));
}

std::string log_tics(const std::string& axis, double lo, double hi) {
  auto within = [&](std::initializer_list<double> mantissas) {
    std::vector<double> v;
    for (double d = std::pow(10.0, std::floor(std::log10(lo))); d <= hi; d *= 10) {
      for (double m : mantissas) {
        if (m * d >= lo && m * d <= hi) v.push_back(m * d);
      }
    }
    return v;
  };
  std::vector<double> v = within({1, 2, 5});
  if (v.size() < 3) v = within({1, 1.5, 2, 3, 5, 7});
  // Over many decades (a p95 at its 10^6 ms cap) 1-2-5 steps crowd the
  // axis: powers of ten, every other one where even those are many.
  if (v.size() > 6) v = within({1});
  if (v.size() > 6) {
    std::vector<double> every_other;
    for (std::size_t i = 0; i < v.size(); i += 2) every_other.push_back(v[i]);
    v = every_other;
  }
  std::string list;
  for (double t : v) {
    // Under 10^4 plainly; from it on as a power of ten (enhanced text), so
    // that no label is wider than "5000".
    const double e = std::floor(std::log10(t) + 1e-9);
    const double mantissa = t / std::pow(10.0, e);
    const std::string text = t < 1e4 ? num(t)
                             : std::abs(mantissa - 1) < 1e-9
                                 ? fmt::format("10^{{{}}}", e)
                                 : fmt::format("{}·10^{{{}}}", num(mantissa), e);
    list += fmt::format("{}\"{}\" {}", list.empty() ? "" : ", ", text, num(t));
  }
  return fmt::format("set {}tics ({})\nset m{}tics default\n", axis, list, axis);
}

std::pair<double, double> span_of(const std::vector<double>& v) {
  double lo = std::nan(""), hi = std::nan("");
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    lo = std::isnan(lo) ? x : std::min(lo, x);
    hi = std::isnan(hi) ? x : std::max(hi, x);
  }
  return {lo, hi};
}

std::string common_settings() {
  return fmt::format(
      "set encoding utf8\n"
      "set datafile missing 'NaN'\n"
      "set border lw {}\n"
      "set grid lc rgb '#d9d9d9' lw {}\n"
      "set tics scale 0.5 font ',{}'\n"
      "set title font ',{}'\n"
      // gnuplot leaves a line's gap between tick labels and axis labels;
      // half of it is enough at print size.
      "set xlabel font ',{}' offset 0,0.4\nset ylabel font ',{}' offset 1,0\n"
      "set key font ',{}'\nunset key\n"
      "set bars small\n",
      kBorderLw, kGridLw, kTextPt, kTitlePt, kTextPt, kTextPt, kTextPt);
}

namespace {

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

// Cairo renders a font of N pt at 96 dpi (N * 4/3 pt on a PDF page) and a
// pdfcairo line of lw 1 at 0.5 pt; a PNG pixel at 96 dpi is 1/96 in, an SVG
// unit 1/96 in. These factors make `font 8` 8 pt and `lw 1` 1 pt at the
// stated print size on every output (measured in 300-dpi renders).
constexpr double kPngPerIn = 150;  // the PNG is the page layout at 150 dpi

/// Markers ignore the terminals' scales: `pointsize` for the same size
/// (about 4 pt across) on each, measured in the renders.
double pointsize_of(const std::string& kind) {
  return kPointSize * (kind == "png" ? 2.1 : kind == "svg" ? 2.6 : 1.0);
}

std::string terminal(const std::string& kind, double w_in, double h_in) {
  const std::string font = fmt::format("enhanced font 'DejaVu Sans,{}'", kTextPt);
  if (kind == "png") {
    return fmt::format("set terminal pngcairo size {},{} {} fontscale {} linewidth {}\n",
                       std::lround(w_in * kPngPerIn), std::lround(h_in * kPngPerIn), font,
                       num(kPngPerIn / 96), num(kPngPerIn / 96));
  }
  if (kind == "svg") {
    return fmt::format("set terminal svg size {},{} dynamic {} fontscale {} linewidth {}\n",
                       std::lround(w_in * 96), std::lround(h_in * 96), font, num(96.0 / 72),
                       num(96.0 / 72));
  }
  return fmt::format("set terminal pdfcairo size {}in,{}in {} fontscale 0.75 linewidth 2\n",
                     num(w_in), num(h_in), font);
}

}  // namespace

void draw(const fs::path& dir, const std::string& name, const Draw& drawing) {
  const Drawing page = drawing(Format::kPage);
  const Drawing column = drawing(Format::kColumn);
  std::string script = fmt::format(
      "# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot {}.gp` in this directory.\n"
      "# {}.png, .svg and {}-page.pdf: {} in wide (IEEE double column); {}-column.pdf: {} in\n"
      "# (single column). Text {} pt, titles {} pt at that size.\n",
      name, name, name, num(kPageWidthIn), name, num(kColumnWidthIn), kTextPt, kTitlePt);
  auto section = [&](const std::string& kind, const std::string& file, Format f, const Drawing& d) {
    script += "reset\n" + terminal(kind, width_of(f), d.height_in);
    script += fmt::format("set output '{}'\n", file) + common_settings();
    script += fmt::format("set pointsize {}\n", num(pointsize_of(kind))) + d.body;
    script += "unset multiplot\nset output\n";
  };
  section("png", name + ".png", Format::kPage, page);
  section("svg", name + ".svg", Format::kPage, page);
  section("pdf", name + "-page.pdf", Format::kPage, page);
  section("pdf", name + "-column.pdf", Format::kColumn, column);
  run_gnuplot(dir, name, script);
}

}  // namespace dtec::reproduce::gp
