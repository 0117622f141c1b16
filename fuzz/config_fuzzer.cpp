// The configuration reader (parse_config, what load_config calls on a
// file's text). An accepted configuration must also write back (to_toml) as
// text that reads to the same configuration: config.toml in every run
// directory is read again by --resume.
#include <string>

#include "dtec/config/config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  dtec::fuzz::expect_only_input_errors([&] {
    const dtec::Config config = dtec::parse_config(dtec::fuzz::as_text(data, size), "fuzz.toml");
    const std::string resolved = dtec::to_toml(config);
    dtec::Config back;
    try {
      back = dtec::parse_config(resolved, "resolved.toml");
    } catch (const dtec::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      dtec::fuzz::require(false, "the resolved configuration of an accepted file does not read back");
    }
    dtec::fuzz::require(dtec::to_toml(back) == resolved, "the resolved configuration does not round-trip");
  });
  return 0;
}
