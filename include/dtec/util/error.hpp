#pragma once
/// Error kinds. A user's bad input is an InputError (exit code 2, one
/// message naming the file, line or key); a run that valid input could not
/// finish is a RunFailure (exit code 3); anything else that escapes to main
/// is a bug (exit code 1).
#include <stdexcept>
#include <string>

namespace dtec {

/// Bad input from a user: a file, a key, a value or a command-line argument.
/// The message already names where the problem is and what was expected.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A run that stopped although its input was valid: training diverged (a
/// loss, gradient, weight, priority or action became NaN or infinite). Not
/// bad input, since no file, line or key is wrong that the reader could have
/// named; not a bug either, since large learning rates genuinely diverge.
/// The message names the round and what became non-finite.
class RunFailure : public std::runtime_error {
public:
  explicit RunFailure(const std::string& message) : std::runtime_error(message) {}
};

/// Exit codes shared by every command: 0 success, 1 internal error, 2 bad
/// input, 3 a run that failed (docs/reliability.md), so that a sweep can
/// tell "this setting diverged" from "fix the input" and "report a bug".
enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitRunFailed = 3 };

}  // namespace dtec
