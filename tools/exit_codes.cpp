#include "tools/exit_codes.h"

#include <exception>
#include <ostream>

#include "rig/base/bad_input.h"

namespace boomerang::tools {

int RunReportingErrors(const std::function<int()>& command, std::ostream& err) {
  try {
    return command();
  } catch (const BadInput& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace boomerang::tools
