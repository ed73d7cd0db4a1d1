#include "render/world_file.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "render/input_error.h"

namespace boomerang::render {

namespace {

std::string ReadText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open " + what);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// A WKT node: KEYWORD[item, item, ...]; an item is a quoted string, a bare word or
// number, or a nested node.
struct WktNode {
  std::string keyword;
  std::vector<std::string> values;  // strings and numbers, in order
  std::vector<std::unique_ptr<WktNode>> children;
};

class WktParser {
 public:
  WktParser(const std::string& text, const std::string& name) : s_(text), name_(name) {}

  std::unique_ptr<WktNode> Parse() {
    auto node = ParseNode();
    SkipSpace();
    if (pos_ != s_.size()) Fail("unexpected text after the end");
    return node;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    int line = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) line += s_[i] == '\n';
    throw InputError(name_, line, "WKT syntax error: " + message);
  }
  void SkipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  std::string Word() {
    SkipSpace();
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                s_[pos_] == '.' || s_[pos_] == '-' || s_[pos_] == '+')) {
      ++pos_;
    }
    if (pos_ == start) Fail("expected a keyword or a number");
    return s_.substr(start, pos_ - start);
  }
  std::unique_ptr<WktNode> ParseNode() {
    auto node = std::make_unique<WktNode>();
    node->keyword = Word();
    SkipSpace();
    if (pos_ >= s_.size() || (s_[pos_] != '[' && s_[pos_] != '(')) Fail("expected '[' after " + node->keyword);
    const char close = s_[pos_] == '[' ? ']' : ')';
    ++pos_;
    while (true) {
      SkipSpace();
      if (pos_ >= s_.size()) Fail("missing '" + std::string(1, close) + "'");
      if (s_[pos_] == '"') {
        const std::size_t end = s_.find('"', pos_ + 1);
        if (end == std::string::npos) Fail("unterminated string");
        node->values.push_back(s_.substr(pos_ + 1, end - pos_ - 1));
        pos_ = end + 1;
      } else {
        const std::size_t save = pos_;
        const std::string word = Word();
        SkipSpace();
        if (pos_ < s_.size() && (s_[pos_] == '[' || s_[pos_] == '(')) {
          pos_ = save;
          node->children.push_back(ParseNode());
        } else {
          node->values.push_back(word);
        }
      }
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == close) {
        ++pos_;
        return node;
      }
      Fail("expected ',' or '" + std::string(1, close) + "'");
    }
  }

  const std::string& s_;
  std::string name_;
  std::size_t pos_ = 0;
};

bool IsGeographic(const std::string& k) {
  return k == "GEOGCS" || k == "GEOGCRS" || k == "GEODCRS" || k == "BASEGEOGCRS" || k == "BASEGEODCRS" || k == "GEOCCS";
}

// The first UNIT/LENGTHUNIT below `node` outside any geographic sub-system.
const WktNode* FindLinearUnit(const WktNode& node) {
  for (const auto& c : node.children) {
    if (c->keyword == "UNIT" || c->keyword == "LENGTHUNIT") return c.get();
  }
  for (const auto& c : node.children) {
    if (IsGeographic(c->keyword)) continue;
    if (const WktNode* u = FindLinearUnit(*c)) return u;
  }
  return nullptr;
}

}  // namespace

WorldFile ParseWorldFile(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  double v[6];
  int count = 0;
  int line_no = 0;
  while (count < 6 && std::getline(in, line)) {
    ++line_no;
    const std::string t = Trim(line);
    if (t.empty()) continue;
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || !std::isfinite(x)) {
      throw InputError(name, line_no, "world file: expected a number, got '" + t + "'");
    }
    v[count++] = x;
  }
  if (count < 6) {
    throw InputError(name, line_no,
                     "world file: expected 6 numbers (A, D, B, E, C, F), found " + std::to_string(count));
  }
  WorldFile w;
  w.a = v[0];
  w.d = v[1];
  w.b = v[2];
  w.e = v[3];
  w.c = v[4];
  w.f = v[5];
  if (std::abs(w.a * w.e - w.b * w.d) < 1e-300) throw InputError(name, 1, "world file: the pixel has zero area");
  return w;
}

WorldFile ReadWorldFile(const std::string& path) { return ParseWorldFile(ReadText(path, "world file"), path); }

LinearUnit ParseWktLinearUnit(const std::string& text, const std::string& name) {
  if (Trim(text).empty()) throw InputError(name, 0, "WKT file is empty");
  const auto root = WktParser(text, name).Parse();
  if (IsGeographic(root->keyword)) {
    throw InputError(name, 1,
                     "geographic (latitude/longitude) coordinates are not supported: "
                     "reproject the orthophoto to a projected coordinate system");
  }
  LinearUnit unit;
  const WktNode* u = FindLinearUnit(*root);
  if (u == nullptr) return unit;
  if (u->values.size() < 2) throw InputError(name, 0, "WKT " + u->keyword + " needs a name and a factor");
  std::size_t used = 0;
  double factor = 0.0;
  try {
    factor = std::stod(u->values[1], &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != u->values[1].size() || !(factor > 0.0) || !std::isfinite(factor)) {
    throw InputError(name, 0, "WKT " + u->keyword + "[\"" + u->values[0] + "\"]: bad factor '" + u->values[1] + "'");
  }
  unit.name = u->values[0];
  unit.metres = factor;
  return unit;
}

LinearUnit ReadWktLinearUnit(const std::string& path) { return ParseWktLinearUnit(ReadText(path, "WKT file"), path); }

}  // namespace boomerang::render
