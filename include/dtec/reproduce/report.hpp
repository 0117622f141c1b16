#pragma once
/// REPORT.md: every figure embedded, and for each the paper's statements
/// beside our measurement with a one-line verdict; the gap of every
/// algorithm to the oracle; Table IV.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "dtec/reproduce/aggregate.hpp"
#include "dtec/reproduce/claims.hpp"

namespace dtec::reproduce {

struct ReportContext {
  double wall_s = 0;      ///< of the runs, over every invocation (summed over shards for a merge)
  std::string how;        ///< the command(s) that produced it
  int invocations = 1;    ///< `dtec reproduce` calls that wall_s adds up (resumes: > 1)
  int runs_already_finished = 0;  ///< runs the last invocation found finished
  int runs_resumed = 0;           ///< runs it continued from a checkpoint
  int shards = 0;                 ///< a merge: shards merged (0: not a merge)
  /// What made the runs: each distinct "provenance" of their run.json files
  /// (dtec::provenance_json), with the ids of the runs it made.
  std::vector<std::pair<nlohmann::json, std::vector<std::string>>> provenance;
};

/// Which builds made the runs, and on which CPU (a table; empty without
/// provenance records): learner results depend on the compiler, its flags,
/// the product kernels and the code.
std::string provenance_markdown(
    const std::vector<std::pair<nlohmann::json, std::vector<std::string>>>& made_by);

/// The section "The price of fairness" (empty without fairness variants):
/// per sweep, value and variant, the variant's tail reward minus the plain
/// (reward-maximising) run's, paired by seed, with both runs' Jain index
/// of the delivered fractions and longest starvation.
std::string price_of_fairness_markdown(const Aggregates& a, const Plan& plan);

/// REPORT.md's text.
std::string report_markdown(const Aggregates& a, const Plan& plan, const ReportContext& ctx);

}  // namespace dtec::reproduce
