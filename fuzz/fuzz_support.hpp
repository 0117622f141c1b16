#pragma once
// What every fuzz target checks (docs/reliability.md). A reader handed
// arbitrary bytes must either accept them or throw InputError, the
// project's bad-input exception (exit code 2 in the program): that is the
// expected outcome. Anything else is a finding: another exception (it would
// reach main as "internal error", exit code 1), a crash, a hang, or an
// AddressSanitizer / UndefinedBehaviorSanitizer report.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "dtec/util/error.hpp"

namespace dtec::fuzz {

inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `body`; InputError (and the exceptions listed by `Also`, outcomes
/// the program reports with their own exit code) end the input quietly, any
/// other exception aborts with its message so that libFuzzer saves the input.
template <class... Also, class Body>
void expect_only_input_errors(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    if ((dynamic_cast<const Also*>(&e) || ...)) return;
    std::fprintf(stderr, "finding: an exception other than InputError: %s\n", e.what());
    std::abort();
  }
}

/// A property of an accepted input that must hold; aborts (a finding) if not.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "finding: %s\n", what);
    std::abort();
  }
}

}  // namespace dtec::fuzz
