#include "activedoor/sim/param_reader.h"

#include <cstdlib>
#include <sstream>

namespace activedoor::sim {
namespace {

std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream s(key);
  while (std::getline(s, part, '.')) parts.push_back(part);
  return parts;
}

std::string Parent(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string Join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// Messages name the field as the caller does ("detent.angle[3]"), not the node's own path.
void Record(const config::Node& at, const std::string& key, const std::string& value,
            const std::string& why) {
  at.problems().Add(at.line(), key, value, why);
}

}  // namespace

runtime::Expected<ParamReader> ParamReader::Open(const std::string& path) {
  auto doc = config::Document::Load(path, "parameter file");
  if (!doc) return runtime::Error{doc.message()};
  return ParamReader(std::move(*doc));
}

runtime::Expected<ParamReader> ParamReader::Parse(const std::string& text,
                                                  const std::string& name) {
  auto doc = config::Document::Parse(text, name);
  if (!doc) return runtime::Error{doc.message()};
  return ParamReader(std::move(*doc));
}

config::Node ParamReader::Find(const std::string& key) const {
  config::Node node = doc_.root();
  for (const std::string& part : SplitKey(key)) {
    // "name[i]" addresses entry i of a list (used by messages about single entries).
    const auto open = part.find('[');
    if (open == std::string::npos || part.back() != ']') {
      node = node[part];
      continue;
    }
    node = node[part.substr(0, open)];
    if (node.IsMap() && node["value"].IsList()) node = node["value"];
    node = node.Entry(static_cast<std::size_t>(std::strtoul(part.c_str() + open + 1, nullptr, 10)));
  }
  return node;
}

void ParamReader::Know(const std::string& key, bool leaf) {
  std::string prefix;
  for (const std::string& part : SplitKey(key)) {
    prefix = Join(prefix, part);
    known_.emplace(prefix, false);
  }
  if (leaf) known_[key] = true;
}

bool ParamReader::Has(const std::string& key) const { return Find(key).present(); }

void ParamReader::Fail(const std::string& key, const std::string& value, const std::string& why) {
  Record(Find(key), key, value, why);
}

std::optional<config::Node> ParamReader::ValueNode(const std::string& key,
                                                   const config::Quantity& q) {
  Know(key, true);
  const std::string expected = "{value, unit: " + std::string(q.unit) + ", source}";
  const config::Node node = Find(key);
  if (!node.present()) {
    Record(node, key, "<missing>", "required parameter (expected " + expected + ")");
    return std::nullopt;
  }
  if (!node.IsMap() || !node["value"].present()) {
    Record(node, key, node.Show(), "expected a map " + expected);
    return std::nullopt;
  }
  node.ExpectMap({"value", "unit", "source"});
  const config::Node value = node["value"].Renamed(key);
  const config::Node unit = node["unit"];
  const std::string got = unit.IsScalar() ? unit.text() : "<missing>";
  if (got != q.unit) {
    Record(node, key, value.Show(),
           "unit must be '" + std::string(q.unit) + "', got '" + got + "'");
    return std::nullopt;
  }
  const config::Node source = node["source"];
  if (!source.IsScalar() || source.text().empty()) {
    Record(node, key, value.Show(), "every parameter needs a non-empty 'source'");
    return std::nullopt;
  }
  return value;
}

double ParamReader::Scalar(const std::string& key, const config::Quantity& q) {
  const std::optional<config::Node> value = ValueNode(key, q);
  if (!value) return 0.0;
  return value->Number(q).value_or(0.0);
}

double ParamReader::ScalarOr(const std::string& key, const config::Quantity& q, double fallback) {
  if (!Has(key)) {
    Know(key, true);
    return fallback;
  }
  return Scalar(key, q);
}

std::vector<double> ParamReader::Vector(const std::string& key, const config::Quantity& q,
                                        std::size_t min_size) {
  const std::optional<config::Node> value = ValueNode(key, q);
  if (!value) return {};
  if (!value->IsList()) {
    Record(*value, key, value->Show(), "expected a list of numbers");
    return {};
  }
  if (value->size() < min_size) {
    Record(*value, key, value->Show(), "needs at least " + std::to_string(min_size) + " entries");
    return {};
  }
  std::vector<double> out;
  for (const config::Node& entry : value->Children()) {
    const std::optional<double> v = entry.Number(q);
    if (!v) return {};
    out.push_back(*v);
  }
  return out;
}

std::string ParamReader::Text(const std::string& key, const std::string& fallback) {
  Know(key, true);
  return Find(key).Text().value_or(fallback);
}

bool ParamReader::Flag(const std::string& key, bool fallback) {
  Know(key, true);
  return Find(key).Flag().value_or(fallback);
}

void ParamReader::Skip(const std::string& key) { Know(key, true); }

void ParamReader::CheckUnknown(const config::Node& map, const std::string& prefix) {
  for (const config::Node& child : map.Children()) {
    const std::string key = Join(prefix, child.key());
    const auto it = known_.find(key);
    if (it == known_.end()) {
      std::string list;
      for (const auto& [k, leaf] : known_) {
        if (Parent(k) != prefix) continue;
        list += (list.empty() ? "" : ", ") + (prefix.empty() ? k : k.substr(prefix.size() + 1));
      }
      child.FailAtKey("unknown key (known: " + list + ")");
    } else if (!it->second && child.IsMap()) {
      CheckUnknown(child, key);
    }
  }
}

runtime::Status ParamReader::Finish() {
  if (!unknown_checked_) {
    CheckUnknown(doc_.root(), "");
    unknown_checked_ = true;
  }
  return doc_.Finish();
}

}  // namespace activedoor::sim
