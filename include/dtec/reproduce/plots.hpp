#pragma once
/// The figures, drawn by gnuplot (PNG through its cairo terminal, and SVG)
/// from the aggregated numbers: labelled axes with units, a legend, and
/// 95% confidence bands as shaded areas or error bars.
#include <filesystem>
#include <string>

#include "dtec/reproduce/aggregate.hpp"

namespace dtec::reproduce {

/// How the report and the plots name an algorithm ("FPER-CDDPG", ...).
std::string display_name(const std::string& algorithm);

/// Writes figN/figN.gp with its data files and runs gnuplot on each, giving
/// figN/figN.png and figN/figN.svg. InputError if gnuplot is missing or fails
/// (naming the script and gnuplot's message).
void draw_figures(const Aggregates& a, const Plan& plan, const std::filesystem::path& out);

}  // namespace dtec::reproduce
