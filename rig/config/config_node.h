#pragma once
// Strict YAML reading for *Params structs. Only rig/ includes this: physics, render and
// nav never see YAML. Every error names the file, the line and the dotted key, and is
// thrown as ConfigError (the CLI turns it into exit code 2).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rig/base/bad_input.h"
#include "rig/base/params.h"

namespace boomerang::rig {

class ConfigError : public BadInput {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// A YAML mapping being bound into a struct. Keys are read with Get(); Finish() then
// rejects every key that nobody read. Missing keys keep the struct's in-class default.
class ConfigNode {
 public:
  // Loads and parses a file; a missing file, a syntax error or a key given twice in one
  // mapping (YAML requires unique keys; yaml-cpp would keep the first) is a ConfigError.
  static ConfigNode LoadFile(const std::string& path);
  static ConfigNode FromString(const std::string& text, const std::string& name);

  ConfigNode(YAML::Node node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  int line() const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }

  // Optional scalar keys; the value is range-checked when a range is given.
  void Get(const std::string& key, double& out, Range range = {});
  void Get(const std::string& key, int& out, Range range = {});
  void Get(const std::string& key, std::int64_t& out, Range range = {});
  void Get(const std::string& key, std::uint64_t& out);
  void Get(const std::string& key, bool& out);
  void Get(const std::string& key, std::string& out);
  // A string that must be one of `choices`; a list of such strings.
  void GetChoice(const std::string& key, std::string& out, const std::vector<std::string>& choices);
  void GetChoices(const std::string& key, std::vector<std::string>& out, const std::vector<std::string>& choices);
  // [x, y, z] (or [x, y], z = 0, where the shape allows it); [x, y]
  void Get(const std::string& key, Eigen::Vector3d& out, Range range = {}, VectorShape shape = VectorShape::kXyz);
  void Get(const std::string& key, Eigen::Vector2d& out, Range range = {});
  void Get(const std::string& key, std::vector<double>& out, Range range = {});

  // A nested mapping; absent keys give an empty mapping so defaults stay.
  ConfigNode Child(const std::string& key);
  // Items of a sequence of mappings.
  std::vector<ConfigNode> Items(const std::string& key);
  // Marks a key as read without binding it (a section handled elsewhere).
  void Skip(const std::string& key);

  // Throws for the first key that was never read.
  void Finish() const;

  // Applies a --set override to this (root) node; errors about that key then name the
  // override rather than a line of the file.
  void ApplyOverride(const std::string& assignment);

  // Throws a ConfigError at this node (or at `key` below it).
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node Lookup(const std::string& key);
  ConfigError MakeError(const YAML::Node& n, const std::string& dotted, const std::string& message) const;
  ConfigNode Derived(YAML::Node node, std::string path) const;
  std::string Dotted(const std::string& key) const;
  int LineOf(const YAML::Node& n) const;
  double ReadDouble(const YAML::Node& n, const std::string& key, bool infinite_ok = false) const;
  void CheckRange(double v, Range range, const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<std::set<std::string>> overridden_;  // dotted keys set by --set
};

// Applies a "dotted.key=value" override to a YAML tree (the CLI's --set). The value is
// parsed as YAML, so numbers, booleans and [lists] work. Unknown keys are caught later
// by Finish(), like any other.
void ApplyOverride(YAML::Node root, const std::string& assignment);

}  // namespace boomerang::rig
