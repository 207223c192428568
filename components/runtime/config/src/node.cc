#include "activedoor/config/node.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace activedoor::config {
namespace {

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// yaml-cpp marks an empty value (`key:`) at the next token, often on the next line.
int ValueLine(const YAML::Node& value, int key_line) {
  if (value.IsNull() || value.Mark().line < 0) return key_line;
  return value.Mark().line + 1;
}

std::string KeyText(const YAML::Node& key) {
  if (key.IsScalar()) return Shorten(key.Scalar());
  if (key.IsSequence()) return "[" + std::to_string(key.size()) + " entries]";
  return "{...}";
}

// A list entry's name, if it has a plain one to be addressed by.
std::string EntryName(const YAML::Node& entry) {
  if (!entry.IsMap()) return "";
  for (const auto& kv : entry) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != "name") continue;
    if (!kv.second.IsScalar()) return "";
    const std::string& name = kv.second.Scalar();
    const bool plain = !name.empty() && name.size() <= kShownValueLength &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
                       });
    return plain ? name : "";
  }
  return "";
}

}  // namespace

Node::Node(std::shared_ptr<const YAML::Node> node, std::string path, std::string key, int line,
           int key_line, std::shared_ptr<Problems> problems)
    : node_(std::move(node)),
      path_(std::move(path)),
      key_(std::move(key)),
      line_(line),
      key_line_(key_line),
      problems_(std::move(problems)) {}

Node Node::Child(const YAML::Node& key, const YAML::Node& value, const std::string& name) const {
  const int key_line = key.Mark().line + 1;
  return Node(std::make_shared<const YAML::Node>(value), Join(path_, name), name,
              ValueLine(value, key_line), key_line, problems_);
}

Node Node::Absent(const std::string& path, const std::string& key) const {
  return Node(nullptr, path, key, line_, line_, problems_);
}

bool Node::present() const { return node_ != nullptr; }
bool Node::IsMap() const { return node_ && node_->IsMap(); }
bool Node::IsList() const { return node_ && node_->IsSequence(); }
bool Node::IsScalar() const { return node_ && node_->IsScalar(); }
std::string Node::text() const { return IsScalar() ? node_->Scalar() : ""; }

std::string Node::Show() const {
  if (!node_) return "<missing>";
  if (node_->IsNull()) return "<empty>";
  if (node_->IsScalar()) return node_->Scalar();
  if (node_->IsSequence()) return "[" + std::to_string(node_->size()) + " entries]";
  return "{...}";
}

Node Node::operator[](std::string_view key) const {
  const std::string name(key);
  if (IsMap()) {
    for (const auto& kv : *node_) {
      if (kv.first.IsScalar() && kv.first.Scalar() == name) return Child(kv.first, kv.second, name);
    }
  }
  return Absent(Join(path_, name), name);
}

Node Node::Entry(std::size_t i) const {
  const std::string index = "[" + std::to_string(i) + "]";
  if (!IsList() || i >= node_->size()) return Absent(path_ + index, "");
  const YAML::Node entry = (*node_)[i];
  const std::string name = EntryName(entry);
  const std::string path = name.empty() ? path_ + index : Join(path_, name);
  const int line = ValueLine(entry, line_);
  return Node(std::make_shared<const YAML::Node>(entry), path, "", line, line, problems_);
}

std::size_t Node::size() const { return IsMap() || IsList() ? node_->size() : 0; }

std::vector<Node> Node::Children() const {
  std::vector<Node> out;
  if (IsList()) {
    for (std::size_t i = 0; i < node_->size(); ++i) out.push_back(Entry(i));
  } else if (IsMap()) {
    for (const auto& kv : *node_) out.push_back(Child(kv.first, kv.second, KeyText(kv.first)));
  }
  return out;
}

Node Node::Renamed(std::string path) const {
  Node n = *this;
  n.path_ = std::move(path);
  return n;
}

bool Node::Require() const {
  if (!present()) Fail("required");
  return present();
}

bool Node::ExpectMap(std::initializer_list<std::string_view> known) const {
  if (!IsMap()) {
    Fail("expected a mapping");
    return false;
  }
  std::vector<std::string> sorted(known.begin(), known.end());
  std::sort(sorted.begin(), sorted.end());
  std::string list;
  for (const std::string& k : sorted) list += (list.empty() ? "" : ", ") + k;
  for (const Node& child : Children()) {
    if (std::find(sorted.begin(), sorted.end(), child.key()) == sorted.end()) {
      child.FailAtKey("unknown key (known: " + list + ")");
    }
  }
  return true;
}

bool Node::ExpectMap() const {
  if (!IsMap()) Fail("expected a mapping");
  return IsMap();
}

bool Node::ExpectList() const {
  if (!IsList()) Fail("expected a list");
  return IsList();
}

std::optional<double> Node::Number(const Quantity& q) const {
  if (!present()) return std::nullopt;
  double v = 0.0;
  bool number = IsScalar() && YAML::convert<double>::decode(*node_, v);
  if (!number && IsScalar()) {
    // yaml-cpp refuses a number beyond the double range (1e309); it is a number, not finite.
    const std::string& s = node_->Scalar();
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod(s.c_str(), &end);
    number = !s.empty() && end == s.c_str() + s.size() && errno == ERANGE;
    if (number) v = parsed * 2.0;  // an overflow gives +-HUGE_VAL: twice that is +-inf
  }
  if (!number) {
    Fail("expected a number");
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    Fail("must be a finite number in " + q.Describe());
    return std::nullopt;
  }
  if (!q.Contains(v)) {
    Fail("must be in " + q.Describe());
    return std::nullopt;
  }
  return v;
}

std::optional<std::vector<double>> Node::Numbers(const Quantity& q, std::size_t min_size,
                                                 std::size_t max_size) const {
  if (!present()) return std::nullopt;
  const std::string count = min_size == max_size
                                ? std::to_string(min_size)
                                : std::to_string(min_size) + ".." + std::to_string(max_size);
  if (!IsList() || size() < min_size || size() > max_size) {
    Fail("expected a list of " + count + " numbers in " + q.Describe());
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (const Node& entry : Children()) {
    const std::optional<double> v = entry.Number(q);
    ok = ok && v.has_value();
    if (v) out.push_back(*v);
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::int64_t> Node::Integer(std::int64_t min, std::int64_t max) const {
  if (!present()) return std::nullopt;
  const std::string s = text();
  std::int64_t v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || error != std::errc() || end != s.data() + s.size() || v < min || v > max) {
    Fail("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> Node::Text() const {
  if (!present()) return std::nullopt;
  if (!IsScalar()) {
    Fail("expected text");
    return std::nullopt;
  }
  return node_->Scalar();
}

std::optional<bool> Node::Flag() const {
  if (!present()) return std::nullopt;
  bool v = false;
  if (!IsScalar() || !YAML::convert<bool>::decode(*node_, v)) {
    Fail("expected true or false");
    return std::nullopt;
  }
  return v;
}

std::optional<std::size_t> Node::OneOf(std::initializer_list<std::string_view> choices) const {
  if (!present()) return std::nullopt;
  const std::string t = text();
  std::size_t i = 0;
  for (std::string_view c : choices) {
    if (IsScalar() && t == c) return i;
    ++i;
  }
  Fail("expected " + Alternatives(choices));
  return std::nullopt;
}

void Node::Fail(const std::string& why) const { Fail(Show(), why); }

void Node::Fail(const std::string& value, const std::string& why) const {
  problems_->Add(line_, path_, value, why);
}

void Node::FailAtKey(const std::string& why) const {
  problems_->Add(key_line_, path_, Show(), why);
}

std::string Alternatives(std::initializer_list<std::string_view> choices) {
  std::string s;
  std::size_t i = 0;
  for (std::string_view c : choices) {
    if (i > 0) s += i + 1 == choices.size() ? " or " : ", ";
    s += c;
    ++i;
  }
  return s;
}

}  // namespace activedoor::config
