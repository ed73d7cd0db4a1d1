#pragma once
// Everything a user can get wrong (a file, a key, a value, an option) is a BadInput, or
// derives from one: the command line maps it to exit code 2, anything else to 1, in one
// place (tools/exit_codes.h). The message says what is wrong and where: the file, the line
// and the key when there is one.
#include <stdexcept>
#include <string>

namespace boomerang {

class BadInput : public std::runtime_error {
 public:
  explicit BadInput(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace boomerang
