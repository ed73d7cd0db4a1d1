#pragma once
// The command line's exit codes, decided in one place: 0 the command ran, 2 bad input (a
// BadInput from anywhere: a broken file, an unknown key, a value out of range, a wrong
// option; the message names the file, the line and the key), 1 anything else.
#include <functional>
#include <iosfwd>

namespace boomerang::tools {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// Runs `command` and returns its exit code; an exception it throws is written to `err`
// ("error: ...") and mapped to kExitBadInput (BadInput) or kExitFailure (anything else).
int RunReportingErrors(const std::function<int()>& command, std::ostream& err);

}  // namespace boomerang::tools
