#pragma once
// Bad input to the renderer (a missing or unreadable image, a world file that does not
// parse, an impossible image size). The CLI maps it to exit code 2. what() names the
// file, and the line where there is one.
#include <stdexcept>
#include <string>

#include "rig/base/bad_input.h"

namespace boomerang::render {

class InputError : public BadInput {
 public:
  InputError(const std::string& file, int line, const std::string& message);
  explicit InputError(const std::string& message) : InputError("", 0, message) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace boomerang::render
