#include "dtec/experiment/summary.hpp"

#include <string>
#include <variant>

#include "dtec/nn/kernels.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/build_info.hpp"
#include "dtec/util/version.hpp"

namespace dtec::experiment {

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
  write_file_atomic(options.out_dir / "summary.json",
                    summary_json(config, options, result).dump(2) + "\n");
}

}  // namespace dtec::experiment
