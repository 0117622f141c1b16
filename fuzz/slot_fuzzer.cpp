// The slot JSON reader of `dtec eval` (cli::parse_slot), for the paper's
// system, and the model on every slot it accepts, as eval runs it: the
// reader's checks must keep the equations away from undefined behaviour.
#include "dtec/cli/slot_input.hpp"
#include "dtec/config/config.hpp"
#include "dtec/model/system.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const dtec::Config config = dtec::default_config();
  static const dtec::model::SystemParams params(config.system);
  dtec::fuzz::expect_only_input_errors([&] {
    const dtec::cli::SlotInput slot =
        dtec::cli::parse_slot(dtec::fuzz::as_text(data, size), "fuzz.json", config.system);
    const dtec::model::SlotOutcome out = dtec::cli::evaluate_slot(params, slot);
    dtec::fuzz::require(out.qoe_penalties >= 0 && out.qoe_penalties <= config.system.users,
                        "qoe_penalties outside [0, K]");
  });
  return 0;
}
