#pragma once
// The docs side of the parameter lists (rig/base/params.h): walks a *Params struct's list
// and collects one row per key (dotted key, unit, range, value), the rules across keys
// and the derived fields, for `boomerang params` and docs/parameters.md. The values are
// those of the struct walked: its defaults, or a scenario's resolved values.
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rig/base/params.h"

namespace boomerang::rig {

struct ParamRow {
  std::string key;    // dotted, below the table's section
  std::string unit;   // "" for none
  std::string range;  // what the value may be
  std::string value;
  Range limits;  // a number's (or each element's) range, in the YAML's unit
};

struct ParamRule {
  std::string key;
  std::string rule;
};

struct ParamDerivedRow {
  std::string key;
  std::string unit;
  std::string range;
  std::string value;
  std::string from;  // where the rig takes it from
};

// A struct with `static constexpr const char* kParamBlock = "PID block";` is documented
// once in a table of its own; where it appears, its row reads "a PID block".
template <class P, class = void>
struct IsParamBlock : std::false_type {};
template <class P>
struct IsParamBlock<P, std::void_t<decltype(P::kParamBlock)>> : std::true_type {};

struct ParamTable {
  std::string section;  // the dotted YAML path of the mapping ("sensors.imu")
  std::vector<ParamRow> rows;
  std::vector<ParamRule> rules;
  std::vector<ParamDerivedRow> derived;
  std::vector<ParamTable> blocks;  // the tables of the blocks this one uses (kParamBlock)
};

// Number text that reads back as the same double (the shortest that does).
inline std::string ExactText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

class ParamTableArchive {
 public:
  // expand_blocks: list a block's keys where it appears (a resolved scenario) instead of
  // once in a table of its own (the docs).
  explicit ParamTableArchive(ParamTable* table, bool expand_blocks = false, std::string key_prefix = "")
      : table_(table), expand_blocks_(expand_blocks), key_prefix_(std::move(key_prefix)) {}

  template <class T>
  void Visit(const char* key, T& member, const char* unit, Range range, double scale = 1.0) {
    Row(key, unit, range.Describe(), Number(member, scale), range);
  }
  void Visit(const char* key, std::optional<double>& member, const char* unit, Range range) {
    Row(key, unit, range.Describe() + " (optional)", member ? Number(*member, 1.0) : "(unset)", range);
  }
  void Visit(const char* key, bool& member) { Row(key, "", "true or false", member ? "true" : "false"); }
  void Visit(const char* key, std::string& member) { Row(key, "", "text", member.empty() ? "\"\"" : member); }
  void Visit(const char* key, std::uint64_t& member) { Row(key, "", "integer >= 0", std::to_string(member)); }
  void Visit(const char* key, Eigen::Vector2d& member, const char* unit, Range range) {
    Row(key, unit, "[x, y]" + Each(range), List(member), range);
  }
  void Visit(const char* key, Eigen::Vector3d& member, const char* unit, Range range,
             VectorShape shape = VectorShape::kXyz) {
    const std::string form = shape == VectorShape::kXyOrXyz ? "[x, y] or [x, y, z]" : "[x, y, z]";
    Row(key, unit, form + Each(range), List(member), range);
  }
  void Visit(const char* key, std::vector<double>& member, const char* unit, Range range) {
    Row(key, unit, "a list" + Each(range), List(member), range);
  }
  void Choices(const char* key, std::vector<std::string>& members, const std::vector<std::string>& choices) {
    std::string list, value;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    for (const std::string& m : members) value += (value.empty() ? "" : ", ") + m;
    Row(key, "", "a list of: " + list, "[" + value + "]");
  }
  void Choice(const char* key, std::string& member, const std::vector<std::string>& choices) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    Row(key, "", "one of: " + list, member);
  }
  template <class E>
  void Enum(const char* key, E& member, const EnumNames<E>& names) {
    std::string list;
    for (const auto& entry : names) list += std::string(list.empty() ? "" : ", ") + entry.first;
    Row(key, "", "one of: " + list, NameOf(names, member));
  }
  template <class P>
  void Section(const char* key, P& sub) {
    if constexpr (IsParamBlock<P>::value) {
      if (!expand_blocks_) {
        Row(key, "", std::string("a ") + P::kParamBlock, "(below)");
        AddBlock<P>();
        return;
      }
    }
    ParamTableArchive inner(table_, expand_blocks_, key_prefix_ + key + ".");
    sub.Serialize(&inner);
  }
  template <class P>
  void Inline(P& sub, const char* prefix = "") {
    ParamTableArchive inner(table_, expand_blocks_, key_prefix_ + prefix);
    sub.Serialize(&inner);
  }
  // The docs list an item's keys once (key[].name); a resolved scenario every item's.
  template <class P>
  void Items(const char* key, std::vector<P>& items) {
    Row(key, "", "a list of mappings (the keys below)", std::to_string(items.size()) + " given");
    if (!expand_blocks_) {
      P item;
      ParamTableArchive inner(table_, false, key_prefix_ + key + "[].");
      item.Serialize(&inner);
      return;
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      ParamTableArchive inner(table_, true, key_prefix_ + key + "[" + std::to_string(i) + "].");
      items[i].Serialize(&inner);
    }
  }
  void Required(const char* key, const char*) {
    for (ParamRow& row : table_->rows) {
      if (row.key == key_prefix_ + key) row.range += " (required)";
    }
  }
  template <class T>
  void Derived(const char* key, T& member, const char* unit, Range range, const char* from) {
    const std::string what = std::is_same_v<T, bool> ? "true or false" : range.Describe();
    table_->derived.push_back({key_prefix_ + key, unit, what, Text(member), from});
  }
  void Check(bool, const char* key, const char* message) { table_->rules.push_back({key_prefix_ + key, message}); }

 private:
  template <class T>
  static std::string Number(const T& v, double scale) {
    if constexpr (std::is_same_v<T, bool>) {
      return v ? "true" : "false";
    } else if constexpr (std::is_integral_v<T>) {
      return std::to_string(v);
    } else {
      return ExactText(v / scale);
    }
  }
  static std::string Each(const Range& range) {
    const std::string r = range.Describe();
    return r == "any" ? "" : ", each " + r;
  }
  template <class T>
  static std::string Text(const T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      return Number(v, 1.0);
    } else {
      return List(v);
    }
  }
  template <class V>
  static std::string List(const V& v) {
    std::string s = "[";
    for (int i = 0; i < static_cast<int>(v.size()); ++i) s += (i ? ", " : "") + ExactText(v[i]);
    return s + "]";
  }
  template <class P>
  void AddBlock() {
    for (const ParamTable& b : table_->blocks) {
      if (b.section == P::kParamBlock) return;
    }
    ParamTable block;
    block.section = P::kParamBlock;
    P defaults;
    ParamTableArchive inner(&block);
    defaults.Serialize(&inner);
    table_->blocks.push_back(std::move(block));
  }
  void Row(const char* key, const char* unit, std::string range, std::string value, Range limits = {}) {
    table_->rows.push_back({key_prefix_ + key, unit, std::move(range), std::move(value), limits});
  }

  ParamTable* table_;
  bool expand_blocks_ = false;
  std::string key_prefix_;
};

// The table of one section, from the struct `params` (its list and its values).
template <class P>
ParamTable MakeParamTable(const std::string& section, P& params, bool expand_blocks = false) {
  ParamTable table;
  table.section = section;
  ParamTableArchive archive(&table, expand_blocks);
  params.Serialize(&archive);
  return table;
}

}  // namespace boomerang::rig
