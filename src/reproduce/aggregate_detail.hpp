#pragma once
// The aggregated CSVs' cells (private to src/reproduce): shared by
// aggregate.cpp and the fairness variants' files.
#include <filesystem>
#include <string>

#include "dtec/reproduce/aggregate.hpp"

namespace dtec::reproduce::aggregate_detail {

/// A CSV number: 6 significant digits, "nan" for NaN.
std::string num(double v);
/// ",M_mean,M_ci95" for every tail metric (the aggregate.csv files' columns).
std::string tail_header();
std::string tail_cells(const Tail& t);
/// The same for the fairness measures (jain_delivered, starved_users,
/// longest_starvation_slots).
std::string fairness_header();
std::string fairness_cells(const Tail& t);

/// figN/fairness_variants.csv (each variant's tail and fairness means) and
/// figN/price_of_fairness.csv (variant − plain reward, paired by seed), for
/// every sweep with fairness variants.
void write_fairness_variant_csvs(const Aggregates& a, const std::filesystem::path& out);

}  // namespace dtec::reproduce::aggregate_detail
