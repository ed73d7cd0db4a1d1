#include "render/input_error.h"

namespace boomerang::render {

namespace {
std::string Format(const std::string& file, int line, const std::string& message) {
  if (file.empty()) return message;
  return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& message)
    : BadInput(Format(file, line, message)), file_(file), line_(line) {}

}  // namespace boomerang::render
