#include "rig/config/config_node.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace boomerang::rig {

namespace {

std::string FormatError(const std::string& file, int line, const std::string& key, const std::string& message) {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ":" << line;
  os << ": ";
  if (!key.empty()) os << "key '" << key << "': ";
  os << message;
  return os.str();
}

std::string ToText(double v) { return Range::Text(v); }

// YAML requires the keys of a mapping to be unique; yaml-cpp keeps every pair and finds
// the first, so a key appended at the end of a file (a second `duration_s:`, a second
// `control:`) would be silently ignored.
void RejectDuplicateKeys(const YAML::Node& n, const std::string& file) {
  if (n.IsSequence()) {
    for (const YAML::Node& item : n) RejectDuplicateKeys(item, file);
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> first_line;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const int line = it->first.Mark().line + 1;
    const auto [seen, inserted] = first_line.emplace(key, line);
    if (!inserted) {
      throw ConfigError(file, line, key,
                        "given twice in one mapping, at lines " + std::to_string(seen->second) + " and " +
                            std::to_string(line) + " (YAML keys must be unique)");
    }
    RejectDuplicateKeys(it->second, file);
  }
}
}  // namespace

ConfigError::ConfigError(const std::string& file, int line, const std::string& key, const std::string& message)
    : BadInput(FormatError(file, line, key, message)), file_(file), line_(line), key_(key) {}

ConfigNode ConfigNode::LoadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return FromString(buffer.str(), path);
}

ConfigNode ConfigNode::FromString(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(name, root.Mark().line + 1, "", "the top level must be a mapping");
  RejectDuplicateKeys(root, name);
  return ConfigNode(root, name, "");
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()),
      overridden_(std::make_shared<std::set<std::string>>()) {}

bool ConfigNode::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

int ConfigNode::LineOf(const YAML::Node& n) const {
  const int line = n.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

int ConfigNode::line() const { return LineOf(node_); }

std::string ConfigNode::Dotted(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

ConfigError ConfigNode::MakeError(const YAML::Node& n, const std::string& dotted, const std::string& message) const {
  // A value that came from --set has no line in the file: name the override instead.
  if (overridden_->count(dotted)) return ConfigError("--set", 0, dotted, message);
  return ConfigError(file_, LineOf(n), dotted, message);
}

void ConfigNode::Fail(const std::string& key, const std::string& message) const {
  if (!key.empty() && Has(key)) throw MakeError(node_[key], Dotted(key), message);
  throw MakeError(node_, Dotted(key), message);
}

void ConfigNode::ApplyOverride(const std::string& assignment) {
  rig::ApplyOverride(node_, assignment);
  overridden_->insert(assignment.substr(0, assignment.find('=')));
}

YAML::Node ConfigNode::Lookup(const std::string& key) {
  used_->insert(key);
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

void ConfigNode::Skip(const std::string& key) { used_->insert(key); }

double ConfigNode::ReadDouble(const YAML::Node& n, const std::string& key, bool infinite_ok) const {
  if (!n.IsScalar()) throw MakeError(n, Dotted(key), "expected a number");
  double v = 0.0;
  const std::string& text = n.Scalar();
  if (infinite_ok && (text == "inf" || text == "+inf" || text == "-inf")) {
    v = text == "-inf" ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  } else if (!YAML::convert<double>::decode(n, v) || n.Tag() == "!") {
    throw MakeError(n, Dotted(key), "expected a number, got '" + text + "'");
  }
  if (!infinite_ok && !std::isfinite(v)) throw MakeError(n, Dotted(key), "must be finite");
  return v;
}

void ConfigNode::CheckRange(double v, Range range, const YAML::Node& n, const std::string& key) const {
  if (!range.Contains(v)) {
    throw MakeError(n, Dotted(key), "value " + ToText(v) + " out of range: must be " + range.Describe());
  }
}

void ConfigNode::Get(const std::string& key, double& out, Range range) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  const double v = ReadDouble(n, key, range.infinite_ok);
  CheckRange(v, range, n, key);
  out = v;
}

void ConfigNode::Get(const std::string& key, std::int64_t& out, Range range) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    throw MakeError(n, Dotted(key),
                    "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("a collection")) + "'");
  }
  CheckRange(static_cast<double>(v), range, n, key);
  out = v;
}

void ConfigNode::Get(const std::string& key, int& out, Range range) {
  std::int64_t v = out;
  Get(key, v, range);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) Fail(key, "integer too large");
  out = static_cast<int>(v);
}

void ConfigNode::Get(const std::string& key, std::uint64_t& out) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  unsigned long long v = 0;
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-' || !YAML::convert<unsigned long long>::decode(n, v)) {
    throw MakeError(n, Dotted(key), "expected a non-negative integer");
  }
  out = v;
}

void ConfigNode::Get(const std::string& key, bool& out) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    throw MakeError(n, Dotted(key), "expected true or false");
  }
  out = v;
}

void ConfigNode::Get(const std::string& key, std::string& out) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  if (!n.IsScalar()) throw MakeError(n, Dotted(key), "expected a string");
  out = n.Scalar();
}

void ConfigNode::GetChoice(const std::string& key, std::string& out, const std::vector<std::string>& choices) {
  std::string v = out;
  Get(key, v);
  for (const auto& c : choices) {
    if (c == v) {
      out = v;
      return;
    }
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail(key, "'" + v + "' is not one of: " + list);
}

void ConfigNode::GetChoices(const std::string& key, std::vector<std::string>& out,
                            const std::vector<std::string>& choices) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) throw MakeError(n, Dotted(key), "expected a list");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) throw MakeError(n[i], Dotted(key), "expected a list of names");
    const std::string& item = n[i].Scalar();
    if (std::find(choices.begin(), choices.end(), item) == choices.end()) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      throw MakeError(n[i], Dotted(key), "'" + item + "' is not one of: " + list);
    }
    v.push_back(item);
  }
  out = std::move(v);
}

void ConfigNode::Get(const std::string& key, std::vector<double>& out, Range range) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) throw MakeError(n, Dotted(key), "expected a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = ReadDouble(n[i], key);
    CheckRange(x, range, n[i], key);
    v.push_back(x);
  }
  out = std::move(v);
}

void ConfigNode::Get(const std::string& key, Eigen::Vector3d& out, Range range, VectorShape shape) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  const bool xy_ok = shape == VectorShape::kXyOrXyz;
  if (!n.IsSequence() || !(n.size() == 3 || (xy_ok && n.size() == 2))) {
    throw MakeError(n, Dotted(key), xy_ok ? "expected [x, y] or [x, y, z]" : "expected [x, y, z]");
  }
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < static_cast<int>(n.size()); ++i) {
    v[i] = ReadDouble(n[i], key);
    CheckRange(v[i], range, n[i], key);
  }
  out = v;
}

void ConfigNode::Get(const std::string& key, Eigen::Vector2d& out, Range range) {
  const YAML::Node n = Lookup(key);
  if (!n.IsDefined()) return;
  if (!n.IsSequence() || n.size() != 2) throw MakeError(n, Dotted(key), "expected [x, y]");
  for (int i = 0; i < 2; ++i) {
    const double x = ReadDouble(n[i], key);
    CheckRange(x, range, n[i], key);
    out[i] = x;
  }
}

ConfigNode ConfigNode::Child(const std::string& key) {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) {
    YAML::Node empty(YAML::NodeType::Map);
    return Derived(empty, Dotted(key));
  }
  if (!n.IsMap()) throw MakeError(n, Dotted(key), "expected a mapping");
  return Derived(n, Dotted(key));
}

std::vector<ConfigNode> ConfigNode::Items(const std::string& key) {
  std::vector<ConfigNode> items;
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return items;
  if (!n.IsSequence()) throw MakeError(n, Dotted(key), "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = Dotted(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw MakeError(n[i], item_path, "expected a mapping");
    items.push_back(Derived(n[i], item_path));
  }
  return items;
}

ConfigNode ConfigNode::Derived(YAML::Node node, std::string path) const {
  ConfigNode child(std::move(node), file_, std::move(path));
  child.overridden_ = overridden_;
  return child;
}

void ConfigNode::Finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (used_->count(key) == 0) {
      throw MakeError(it->first, Dotted(key), "unknown key");
    }
  }
}

void ApplyOverride(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set", 0, assignment, "expected dotted.key=value");
  }
  const std::string dotted = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set", 0, dotted, "value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto dot = dotted.find('.', start);
    parts.push_back(dotted.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // Walk with explicit node copies: yaml-cpp nodes are handles, assignment rebinds.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsMap() && !next.IsNull()) {
      throw ConfigError("--set", 0, dotted, "'" + parts[i] + "' is not a mapping");
    }
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
}

}  // namespace boomerang::rig
