#pragma once
// `boomerang params`: the scenario keys, from the parameter lists in the code.
//   boomerang params                     docs/parameters.md: every key, its unit, range and default
//   boomerang params SCENARIO [--set k=v] every key with the value the scenario resolves it to
#include <iosfwd>
#include <string>
#include <vector>

namespace boomerang::tools {

struct ParamsOptions {
  std::string scenario;  // empty: the defaults, as Markdown
  std::vector<std::string> overrides;
};

int RunParams(const ParamsOptions& options, std::ostream& out);

}  // namespace boomerang::tools
