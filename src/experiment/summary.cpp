#include "dtec/experiment/summary.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "dtec/nn/kernels.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/build_info.hpp"
#include "dtec/util/version.hpp"

namespace dtec::experiment {
namespace {

/// The fairness keys of a block of rounds [from, end): each user's means
/// over the block, Jain's index of those means (the block's fairness, not
/// a mean of the rounds' indices), the users starved in any of its rounds
/// and the longest starvation in it.
void add_fairness(nlohmann::json& j, const Config& config, const RunResult& result,
                  std::size_t from) {
  const auto k = static_cast<std::size_t>(config.system.users);
  const std::size_t end = result.rounds.size();
  if (result.users.size() != end * k) {
    throw std::logic_error("summary_json: the users' rows are not the rounds' users");
  }
  const double n = static_cast<double>(end - from);
  std::vector<double> delivered(k), qoe(k), qoe_share(k);
  std::size_t starved = 0;
  for (std::size_t u = 0; u < k; ++u) {
    bool was_starved = false;
    for (std::size_t r = from; r < end; ++r) {
      const UserRoundMetrics& row = result.users[r * k + u];
      delivered[u] += row.delivered_fraction;
      qoe[u] += row.qoe;
      was_starved =
          was_starved || row.longest_starvation_slots >= config.fairness.starvation_slots;
    }
    if (n > 0) {
      delivered[u] /= n;
      qoe[u] /= n;
    }
    qoe_share[u] = jain_qoe_share(qoe[u]);
    starved += was_starved ? 1 : 0;
  }
  int longest = 0;
  for (std::size_t r = from; r < end; ++r) {
    longest = std::max(longest, result.rounds[r].longest_starvation_slots);
  }
  j["per_user_delivered_fraction"] = delivered;
  j["per_user_qoe"] = qoe;
  j["jain_delivered"] = jain_index(delivered);
  j["jain_qoe"] = jain_index(qoe_share);
  j["starved_users"] = starved;
  j["longest_starvation_slots"] = longest;
}

}  // namespace

nlohmann::json summary_json(const Config& config, const RunOptions& options,
                            const RunResult& result) {
  auto means = [&](std::size_t from) {
    nlohmann::json j;
    const auto& r = result.rounds;
    const double n = static_cast<double>(r.size() - from);
    j["rounds"] = r.size() - from;
    for (const MetricColumn& c : metric_columns()) {
      if (!c.in_summary) continue;
      const auto member = std::get<double RoundMetrics::*>(c.member);
      double s = 0;
      for (std::size_t i = from; i < r.size(); ++i) s += r[i].*member;
      j[std::string(c.name)] = n > 0 ? s / n : 0.0;
    }
    add_fairness(j, config, result, from);
    return j;
  };
  const std::size_t n = result.rounds.size();
  nlohmann::json j;
  j["algorithm"] = options.algorithm;
  if (!options.profile.empty()) j["profile"] = options.profile;
  j["rounds"] = options.rounds;
  j["seed"] = options.seed;
  j["users"] = config.system.users;
  j["slots_per_round"] = config.system.slots_per_round;
  j["all_rounds"] = means(0);
  j["last_100_rounds"] = means(n > 100 ? n - 100 : 0);
  j["wall_s"] = result.wall_s;
  j["dtec_version"] = kDtecVersion;
  // The binary that finished the run (a resumed run's run.json names the one
  // that started it).
  j["provenance"] = provenance_json(nn::product_kernels());
  return j;
}

void write_outputs(const Config& config, const RunOptions& options, const RunResult& result) {
  write_file_atomic(options.out_dir / "config.toml", to_toml(config));
  write_file_atomic(options.out_dir / "metrics.csv", metrics_csv(result.rounds));
  write_file_atomic(options.out_dir / "users.csv", users_csv(result.users, config.system.users));
  write_file_atomic(options.out_dir / "summary.json",
                    summary_json(config, options, result).dump(2) + "\n");
}

}  // namespace dtec::experiment
