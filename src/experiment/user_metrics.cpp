#include "dtec/experiment/user_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "csv_rows.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

constexpr std::array<std::string_view, 5> kHeader = {
    "round", "user", "delivered_fraction", "qoe", "longest_starvation_slots"};

}  // namespace

double jain_index(std::span<const double> x) {
  double sum = 0, squares = 0;
  for (const double v : x) {
    if (!(v >= 0) || !std::isfinite(v)) {
      throw std::invalid_argument("jain_index: a negative or non-finite value");
    }
    sum += v;
    squares += v * v;
  }
  if (squares == 0) return 1;  // all zero (or no users): equal shares of nothing
  return sum * sum / (static_cast<double>(x.size()) * squares);
}

UserRoundAccumulator::UserRoundAccumulator(int users, int starvation_slots)
    : starvation_slots_(starvation_slots),
      delivered_(static_cast<std::size_t>(users)),
      longest_(static_cast<std::size_t>(users)),
      qoe_(static_cast<std::size_t>(users)),
      rows_(static_cast<std::size_t>(users)),
      shares_(static_cast<std::size_t>(users)) {}

void UserRoundAccumulator::add(const model::SlotOutcome& physical,
                               const model::DeliveryLedger& ledger) {
  const std::size_t n = rows_.size();
  if (physical.users.size() != n || static_cast<std::size_t>(ledger.users()) != n) {
    throw std::logic_error("UserRoundAccumulator::add: another number of users");
  }
  ++slots_;
  for (std::size_t k = 0; k < n; ++k) {
    delivered_[k] += physical.users[k].delivered ? 1 : 0;
    qoe_[k] += physical.users[k].qoe;
    longest_[k] = std::max(longest_[k], ledger.age_slots(static_cast<int>(k)));
  }
}

void UserRoundAccumulator::finish(RoundMetrics& m) {
  m.starved_users = 0;
  m.longest_starvation_slots = 0;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    UserRoundMetrics& row = rows_[k];
    row.delivered_fraction = slots_ > 0 ? static_cast<double>(delivered_[k]) / slots_ : 0.0;
    row.qoe = slots_ > 0 ? qoe_[k] / slots_ : 0.0;
    row.longest_starvation_slots = longest_[k];
    m.starved_users += longest_[k] >= starvation_slots_ ? 1 : 0;
    m.longest_starvation_slots = std::max(m.longest_starvation_slots, longest_[k]);
    shares_[k] = row.delivered_fraction;
  }
  m.jain_delivered = jain_index(shares_);
  for (std::size_t k = 0; k < rows_.size(); ++k) shares_[k] = jain_qoe_share(rows_[k].qoe);
  m.jain_qoe = jain_index(shares_);
  slots_ = 0;
  std::fill(delivered_.begin(), delivered_.end(), 0);
  std::fill(longest_.begin(), longest_.end(), 0);
  std::fill(qoe_.begin(), qoe_.end(), 0.0);
}

std::string users_csv(std::span<const UserRoundMetrics> rows, int users) {
  if (users <= 0 || rows.size() % static_cast<std::size_t>(users) != 0) {
    throw std::logic_error("users_csv: the rows are not whole rounds of the users");
  }
  std::string out;
  for (const std::string_view h : kHeader) {
    if (!out.empty()) out += ',';
    out += h;
  }
  out += '\n';
  auto it = std::back_inserter(out);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const UserRoundMetrics& u = rows[i];
    fmt::format_to(it, "{},{},{:.6f},{:.6f},{}\n", i / static_cast<std::size_t>(users) + 1,
                   i % static_cast<std::size_t>(users) + 1, u.delivered_fraction, u.qoe,
                   u.longest_starvation_slots);
  }
  return out;
}

std::vector<UserRoundMetrics> parse_users_csv(std::string_view text, std::string_view name,
                                              int users) {
  if (users <= 0) throw std::logic_error("parse_users_csv: no users");
  std::vector<UserRoundMetrics> rows;
  const auto header = [](std::size_t c) { return kHeader[c]; };
  const auto row = [&](int line, const std::array<std::string_view, kHeader.size()>& cells) {
    const std::size_t i = rows.size();
    const auto round = detail::parse_csv_number<std::uint64_t>(cells[0], name, line, kHeader[0]);
    const auto user = detail::parse_csv_number<std::uint64_t>(cells[1], name, line, kHeader[1]);
    const std::size_t k = static_cast<std::size_t>(users);
    if (round != i / k + 1 || user != i % k + 1) {
      throw InputError(fmt::format("{}:{}: expected round {} user {}, got round {} user {}", name,
                                   line, i / k + 1, i % k + 1, cells[0], cells[1]));
    }
    UserRoundMetrics u;
    u.delivered_fraction = detail::parse_csv_number<double>(cells[2], name, line, kHeader[2]);
    u.qoe = detail::parse_csv_number<double>(cells[3], name, line, kHeader[3]);
    u.longest_starvation_slots =
        detail::parse_csv_number<std::int32_t>(cells[4], name, line, kHeader[4]);
    rows.push_back(u);
  };
  if (detail::for_each_csv_row<kHeader.size()>(text, name, "users.csv", header, row) == 0) {
    throw InputError(fmt::format("{}: empty file, expected a users.csv", name));
  }
  if (rows.size() % static_cast<std::size_t>(users) != 0) {
    throw InputError(fmt::format("{}: {} rows, not whole rounds of {} users", name, rows.size(),
                                 users));
  }
  return rows;
}

}  // namespace dtec::experiment
