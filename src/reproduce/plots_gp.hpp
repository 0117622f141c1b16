#pragma once
// The figures' shared gnuplot machinery (private to src/reproduce): the
// outputs every figure is drawn to, the panel grid in inches, ticks, data
// rows and running gnuplot.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dtec/policy/policy_info.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/aggregate.hpp"

namespace dtec::reproduce::gp {

/// The two print layouts. PNG and SVG are drawn with the page layout.
enum class Format { kColumn, kPage };

inline constexpr double kColumnWidthIn = 3.5;  ///< IEEE single column
inline constexpr double kPageWidthIn = 7.16;   ///< IEEE double column
inline constexpr int kTextPt = 8;              ///< ticks, axis labels, keys
inline constexpr int kTitlePt = 9;             ///< panel and figure titles
/// Line widths in points at print size (the terminals scale gnuplot's lw).
inline constexpr double kCurveLw = 1.0, kThinLw = 0.6, kBorderLw = 0.5, kGridLw = 0.3;
inline constexpr double kPointSize = 0.35;  ///< markers on the PDFs

double width_of(Format f);

/// An algorithm's look, from its row in `table`.
const policy::PlotStyle& style_of(const registry::Registry& table, const std::string& algorithm);
/// A label in gnuplot's enhanced text, for single quotes: subscripts braced
/// (f_max, not f_m ax), each quote doubled.
std::string label(std::string s);
std::string num(double v);
/// "x mean lo hi" row of a band or an error bar (lo floored at `floor`).
std::string band_row(double x, const MeanCi& m, double floor = -1e300);

/// Space around a panel's plot area, inches.
struct Margins {
  double left = 0.5, right = 0.14, top = 0.26, bottom = 0.42;
};

/// Panels in a grid of equal cells below a band for the figure's title and
/// shared key, optionally right of a band for row labels (Fig. 5's names).
struct Grid {
  Format format = Format::kPage;
  int cols = 1;
  int cells = 1;             ///< panels, plus one for the key where it sits in a cell
  double cell_height = 1.6;  ///< inches
  double top_band = 0;       ///< inches above the cells
  double left_band = 0;      ///< inches left of the first column
  Margins margins;

  int rows() const { return (cells + cols - 1) / cols; }
  double width() const { return width_of(format); }
  double height() const { return top_band + rows() * cell_height; }
  double cell_width() const { return (width() - left_band) / cols; }
  /// Plot area of cell i (row-major from the top), screen fractions.
  struct Box {
    double left, right, bottom, top;
  };
  Box plot_area(int cell) const;
  Box cell_box(int cell) const;
  /// "set lmargin at screen ..." for the four sides of cell i.
  std::string place(int cell) const;
  bool bottom_of_column(int cell, int panels) const { return cell + cols >= panels; }
};

/// Key entries per row that fit `width_in`, for titles of up to `chars` characters.
int key_columns(std::size_t chars, double width_in);
/// Inches a key of `entries` rows x columns needs.
double key_height(int entries, int columns);
/// A key alone in `region` (screen fractions), at most `columns` entries a
/// row of titles up to `chars` characters, from `entries` (", keyentry ... title '...'" items): a
/// multiplot's last plot, since it unsets the panels' axes.
std::string key_panel(const Grid::Box& region, int columns, std::size_t chars,
                      const std::string& entries);

/// "set ytics ..." for a linear axis over [lo, hi] with about one tick per
/// 0.3 in of `length_in`; the same for x with `axis` = "x".
std::string linear_tics(const std::string& axis, double lo, double hi, double length_in);
/// 1-2-5 ticks of a log axis over [lo, hi] (powers of ten over many
/// decades), labelled as powers of ten from 10^4 on.
std::string log_tics(const std::string& axis, double lo, double hi);
/// Lowest and highest finite value; {NaN, NaN} if none.
std::pair<double, double> span_of(const std::vector<double>& v);

/// Text settings of every output, then the figure.
std::string common_settings();

/// A figure drawn for one layout: the gnuplot commands and its height.
struct Drawing {
  std::string body;
  double height_in = 0;
};
using Draw = std::function<Drawing(Format)>;

/// Writes dir/NAME.gp drawing NAME.png, NAME.svg, NAME-page.pdf (the page
/// layout) and NAME-column.pdf (the column layout), and runs gnuplot on it.
/// InputError if gnuplot is missing or fails.
void draw(const std::filesystem::path& dir, const std::string& name, const Draw& drawing);

}  // namespace dtec::reproduce::gp
