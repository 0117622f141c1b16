#include "dtec/experiment/table_iv.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace dtec::experiment {

const TableIvRow& table_iv_row(const char* algorithm, int users) {
  for (const TableIvRow& r : kTableIv) {
    if (std::string_view(r.algorithm) == algorithm && r.users == users) return r;
  }
  throw std::logic_error(std::string("Table IV has no row ") + algorithm + " at K = " +
                         std::to_string(users));
}

double measured_ms(const nlohmann::json& timings, const TableIvRow& row) {
  if (row.users == kTableIvUsers) return timings.at("update_ms").at(row.algorithm).get<double>();
  return timings.at("fper_cddpg_update_ms_by_users").at(std::to_string(row.users)).get<double>();
}

}  // namespace dtec::experiment
