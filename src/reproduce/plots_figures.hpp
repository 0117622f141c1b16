#pragma once
// The figures (private to src/reproduce): per-round curves (Figs. 4, 6),
// per-algorithm measures (Fig. 5) and sweeps (Figs. 7-10).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/aggregate.hpp"

namespace dtec::reproduce {

/// How a measure's axis is drawn.
enum class Axis {
  kSigned,   ///< linear, fitted to the means (rewards may be negative)
  kNonNeg,   ///< linear, from 0 up
  kRate,     ///< linear, at most 1
  kCount,    ///< linear, from 0 to at least 1 (a mean count: all 0 must not fill the axis)
  kLatency,  ///< in the sweeps (Figs. 8-10) a log axis with 1-2-5 ticks, in Fig. 5 linear
};

/// One per-setting measure (a member of Tail) as a panel shows it.
struct Measure {
  MeanCi Tail::*member;
  std::string title;       ///< of a sweep panel ("average latency")
  std::string axis_label;  ///< with the unit; Fig. 5's panel titles
  Axis axis;
  double threshold = std::nan("");  ///< a dashed line (T_th, hfQoE_th), NaN for none
  /// Fig. 5's panel title where axis_label does not tell the panels apart
  /// (three latency measures); empty: axis_label.
  std::string fig5_title = {};
  const std::string& fig5_panel_title() const { return fig5_title.empty() ? axis_label : fig5_title; }
};

/// One panel of a sweep figure: a measure against a swept parameter.
struct SweepPanel {
  SweepParameter parameter;
  Measure measure;
  std::string title;  ///< without the "(a) "
};

/// Trailing moving-average window of Figs. 4 and 6 for curves of `rounds`.
int smoothing_window(int rounds);

/// `table` names and styles the algorithms (Fig. 6 is FPER-CDDPG's alone).
void draw_fig4(const registry::Registry& table, const Aggregates& a,
               const std::filesystem::path& dir);
void draw_fig5(const registry::Registry& table, const Aggregates& a,
               const std::vector<Measure>& measures, const std::filesystem::path& dir);
void draw_fig6(const Aggregates& a, const std::filesystem::path& dir);
void draw_sweep_figure(const registry::Registry& table, const Aggregates& a,
                       const std::vector<SweepPanel>& panels, const std::filesystem::path& dir,
                       const std::string& name);

}  // namespace dtec::reproduce
