#pragma once
/// The paper's Table IV (time of one behavioural-model update), written
/// once: which update is timed at how many users, and the paper's number.
/// table_iv_timings() measures these rows, `dtec reproduce` writes them
/// beside ours (table4/table4.csv) and REPORT.md checks the paper's
/// statements about them.
#include <array>

#include <nlohmann/json.hpp>

#include "dtec/policy/names.hpp"

namespace dtec::experiment {

/// One row: an update of `algorithm`'s agent (its registry row's replay) at
/// K = users, as the paper reports it.
struct TableIvRow {
  const char* algorithm;  ///< registry name
  int users;
  double paper_ms;        ///< the paper's time, on an RTX 3060 laptop GPU
};

/// The users at which the paper compares the algorithms.
inline constexpr int kTableIvUsers = 4;

/// The rows in the paper's order: each learner at K = 4, then FPER-CDDPG at
/// K = 2, 8, 16.
inline constexpr std::array<TableIvRow, 6> kTableIv = {{
    {policy::kCddpg, kTableIvUsers, 0.96},
    {policy::kPerCddpg, kTableIvUsers, 6.61},
    {policy::kFperCddpg, kTableIvUsers, 10.28},
    {policy::kFperCddpg, 2, 10.05},
    {policy::kFperCddpg, 8, 11.57},
    {policy::kFperCddpg, 16, 12.21},
}};

/// The row of `algorithm` at `users`; std::logic_error if the table has none.
const TableIvRow& table_iv_row(const char* algorithm, int users);

/// A row's measurement in table_iv_timings()' JSON: update_ms[algorithm] at
/// K = kTableIvUsers, fper_cddpg_update_ms_by_users[K] for FPER-CDDPG's
/// other rows. nlohmann::json::exception if it is missing or not a number.
double measured_ms(const nlohmann::json& timings, const TableIvRow& row);

}  // namespace dtec::experiment
