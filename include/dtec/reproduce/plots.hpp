#pragma once
/// The figures, drawn by gnuplot from the aggregated numbers: labelled axes
/// with units, legends outside the data, and 95% confidence bands as shaded
/// areas or error bars. Each is drawn at IEEE print sizes (vector PDFs at
/// 3.5 in and 7.16 in wide, text 8 pt, titles 9 pt) and as PNG and SVG of the
/// 7.16-in layout.
#include <filesystem>
#include <string>

#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/aggregate.hpp"

namespace dtec::reproduce {

/// How the report and the plots name an algorithm ("FPER-CDDPG", ...): its
/// row's display name in `table`.
std::string display_name(const registry::Registry& table, const std::string& algorithm);

/// Writes figN/figN.gp with its data files and runs gnuplot on each (the
/// algorithms named and drawn by their rows in plan.policies), giving
/// figN/figN.png, figN.svg, figN-page.pdf (double column) and
/// figN-column.pdf (single column). InputError if gnuplot is missing or fails
/// (naming the script and gnuplot's message).
void draw_figures(const Aggregates& a, const Plan& plan, const std::filesystem::path& out);

}  // namespace dtec::reproduce
