#pragma once
/// `dtec reproduce` and `dtec merge`: run a profile's plan (or one shard of
/// it) into an output directory, and turn finished runs into the figures'
/// CSVs, plots and REPORT.md.
///
/// Output directory layout:
///   shard.json            what this directory holds: profile (with its text and
///                         its base configuration's), shard I/N, run ids, wall time
///   runs/ID/              one directory per run, as `dtec run` writes it
///   table4/timings.json   Table IV's measurement (shard 1 only)
///   figN/, gap/, table4/  aggregated CSVs, raw CSVs, plots (complete plans only)
///   REPORT.md
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/plan.hpp"

namespace dtec::reproduce {

struct ReproduceOptions {
  std::string profile;            ///< name or path (find_profile)
  std::vector<std::string> overrides;  ///< `--set section.key=value`, over the profile's config
  std::filesystem::path out;
  int jobs = 1;
  Shard shard;
  bool force = false;             ///< reuse a directory that holds another reproduction
  bool terminal = false;          ///< live progress line
  double progress_every_s = 0;    ///< else a progress log line this often (0: none)
};

/// Runs the plan's runs of this shard (skipping finished ones, resuming
/// half-finished ones), then, for an unsharded run, the figures and
/// REPORT.md. The profile's algorithms are rows of `table`. Returns the
/// report's path, or empty for a shard.
std::filesystem::path reproduce(const registry::Registry& table, const ReproduceOptions& options);

/// Combines shard directories (all of one profile, together covering its
/// plan) into `out`: copies their runs into out/runs and writes the same
/// figures and REPORT.md as an unsharded run, with `table`'s rows.
std::filesystem::path merge(const registry::Registry& table, const std::filesystem::path& out,
                            const std::vector<std::filesystem::path>& shards, bool force);

/// Table IV as `dtec bench --json` measures it, with the profile's network
/// and timing_repetitions.
nlohmann::json measure_table_iv(const Plan& plan);

}  // namespace dtec::reproduce
