#pragma once
// The YAML side of the parameter lists (rig/base/params.h): binds a mapping into a
// *Params struct by walking the struct's own list, so the key names, units and ranges
// are the ones the module checks itself and the docs print. Errors name the file, the
// line and the dotted key (ConfigError).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rig/base/params.h"
#include "rig/config/config_node.h"

namespace boomerang::rig {

class ParamBinder {
 public:
  // Binds into the keys of `node` (each named key_prefix + key).
  explicit ParamBinder(ConfigNode& node, std::string key_prefix = "")
      : node_(node), key_prefix_(std::move(key_prefix)) {}

  template <class T>
  void Visit(const char* key, T& member, const char* /*unit*/, Range range, double scale = 1.0) {
    const std::string k = Key(key);
    if (scale == 1.0) {
      node_.Get(k, member, range);
      return;
    }
    double v = member / scale;
    node_.Get(k, v, range);
    if (node_.Has(k)) member = v * scale;
  }
  // An optional number: unset unless the mapping gives it.
  void Visit(const char* key, std::optional<double>& member, const char* /*unit*/, Range range) {
    const std::string k = Key(key);
    if (!node_.Has(k)) return;
    double v = 0.0;
    node_.Get(k, v, range);
    member = v;
  }
  void Visit(const char* key, bool& member) { node_.Get(Key(key), member); }
  void Visit(const char* key, std::string& member) { node_.Get(Key(key), member); }
  void Visit(const char* key, std::uint64_t& member) { node_.Get(Key(key), member); }
  void Visit(const char* key, Eigen::Vector2d& member, const char* /*unit*/, Range range) {
    node_.Get(Key(key), member, range);
  }
  void Visit(const char* key, Eigen::Vector3d& member, const char* /*unit*/, Range range,
             VectorShape shape = VectorShape::kXyz) {
    node_.Get(Key(key), member, range, shape);
  }
  void Visit(const char* key, std::vector<double>& member, const char* /*unit*/, Range range) {
    node_.Get(Key(key), member, range);
  }
  void Choice(const char* key, std::string& member, const std::vector<std::string>& choices) {
    node_.GetChoice(Key(key), member, choices);
  }
  void Choices(const char* key, std::vector<std::string>& members, const std::vector<std::string>& choices) {
    node_.GetChoices(Key(key), members, choices);
  }
  template <class E>
  void Enum(const char* key, E& member, const EnumNames<E>& names) {
    std::string current = NameOf(names, member);
    std::vector<std::string> choices;
    for (const auto& entry : names) choices.push_back(entry.first);
    node_.GetChoice(Key(key), current, choices);
    for (const auto& [name, value] : names) {
      if (current == name) member = value;
    }
  }
  template <class P>
  void Section(const char* key, P& sub) {
    ConfigNode child = node_.Child(Key(key));
    Bind(child, sub);
  }
  template <class P>
  void Inline(P& sub, const char* prefix = "") {
    ParamBinder inner(node_, key_prefix_ + prefix);
    sub.Serialize(&inner);
  }
  // A given sequence replaces the default one; each item starts from P's defaults.
  template <class P>
  void Items(const char* key, std::vector<P>& items) {
    if (!node_.Has(Key(key))) return node_.Skip(Key(key));
    items.clear();
    for (ConfigNode& item : node_.Items(Key(key))) {
      P p;
      Bind(item, p);
      items.push_back(std::move(p));
    }
  }
  void Required(const char* key, const char* message) {
    if (!node_.Has(Key(key))) node_.Fail(Key(key), message);
  }
  template <class T>
  void Derived(const char*, T&, const char*, Range, const char*) {}  // set by the rig, not a key
  void Check(bool ok, const char* key, const char* message) {
    if (!ok) node_.Fail(Key(key), message);
  }

  // Binds every key of `node` into `params` and rejects the keys no list names.
  template <class P>
  static void Bind(ConfigNode& node, P& params) {
    ParamBinder binder(node);
    params.Serialize(&binder);
    node.Finish();
  }

 private:
  std::string Key(const char* key) const { return key_prefix_ + key; }

  ConfigNode& node_;
  std::string key_prefix_;
};

// Binds `node` into `params` along their list (ParamBinder::Bind).
template <class P>
void Bind(ConfigNode& node, P& params) {
  ParamBinder::Bind(node, params);
}

}  // namespace boomerang::rig
