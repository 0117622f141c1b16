#pragma once
// The message of the InputError that `f` throws, or "(no InputError)": for
// tests that compare a whole refusal with the text a user reads.
#include <functional>
#include <string>

#include "dtec/util/error.hpp"

namespace dtec::test {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace dtec::test
