#pragma once
/// A finished run's outputs: summary.json (means over rounds and the
/// provenance of the binary), beside metrics.csv and the resolved config.toml.
#include <nlohmann/json.hpp>

#include "dtec/config/config.hpp"
#include "dtec/experiment/simulation.hpp"

namespace dtec::experiment {

/// summary.json: means of the summary columns (MetricColumn::in_summary)
/// over all rounds and over the last min(100, N) rounds.
nlohmann::json summary_json(const Config& config, const RunOptions& options,
                            const RunResult& result);

/// Writes config.toml, metrics.csv and summary.json atomically into out_dir.
void write_outputs(const Config& config, const RunOptions& options, const RunResult& result);

}  // namespace dtec::experiment
