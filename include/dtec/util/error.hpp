#pragma once
/// Error kinds. A user's bad input is an InputError (exit code 2, one
/// message naming the file, line or key); anything else that escapes to
/// main is a bug (exit code 1).
#include <stdexcept>
#include <string>

namespace dtec {

/// Bad input from a user: a file, a key, a value or a command-line argument.
/// The message already names where the problem is and what was expected.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Exit codes shared by every command (SPEC section 7).
enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2 };

}  // namespace dtec
