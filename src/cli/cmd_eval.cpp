// `dtec eval --config FILE --slot FILE`: one slot of the model, JSON in and
// out (docs/eval.md). The slot reader is src/cli/slot_input.cpp.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "dtec/cli/cli.hpp"
#include "dtec/cli/slot_input.hpp"
#include "dtec/config/config.hpp"
#include "dtec/model/system.hpp"

namespace dtec::cli {
namespace {

using nlohmann::json;

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

int run_eval(const std::string& config_path, const std::string& slot_path) {
  const Config config = load_config(config_path);
  const model::SystemParams params(config.system);
  const model::SlotOutcome out = evaluate_slot(params, read_slot(slot_path, config.system));
  json result;
  result["users"] = json::array();
  for (const model::UserOutcome& u : out.users) {
    result["users"].push_back({{"rate_bps", u.rate_bps},
                               {"gop_bits", u.gop_bits},
                               {"t_download_s", finite_or_null(u.t_download_s)},
                               {"t_render_s", finite_or_null(u.t_render_s)},
                               {"t_total_s", finite_or_null(u.t_total_s)},
                               {"delivered", u.delivered},
                               {"psnr_db", u.psnr_db},
                               {"qoe", u.qoe}});
  }
  result["qoe_sum"] = out.qoe_sum;
  result["qoe_penalties"] = out.qoe_penalties;
  std::printf("%s\n", result.dump(2).c_str());
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate one slot of the system model (JSON in, JSON out)");
  auto config = std::make_shared<std::string>();
  auto slot = std::make_shared<std::string>();
  cmd->add_option("--config", *config, "configuration file (TOML)")->required()->check(non_empty());
  cmd->add_option("--slot", *slot, "slot description (JSON; docs/eval.md)")
      ->required()
      ->check(non_empty());
  cmd->callback([config, slot] { run_eval(*config, *slot); });
}

}  // namespace dtec::cli
