#include "activedoor/config/document.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <sstream>

namespace activedoor::config {
namespace {

// Every map at any depth: a key must be plain text and given once.
void CheckKeys(const Node& node, const YAML::Node& yaml) {
  if (yaml.IsMap()) {
    std::map<std::string, int> first_line;
    const std::vector<Node> children = node.Children();
    std::size_t i = 0;
    for (const auto& kv : yaml) {
      const Node& child = children[i++];
      if (!kv.first.IsScalar()) {
        child.FailAtKey("a key must be plain text");
      } else if (const auto [it, added] = first_line.emplace(kv.first.Scalar(), child.key_line());
                 !added) {
        child.FailAtKey("duplicate key (first at line " + std::to_string(it->second) + ")");
      }
      CheckKeys(child, kv.second);
    }
  } else if (yaml.IsSequence()) {
    for (std::size_t i = 0; i < yaml.size(); ++i) CheckKeys(node.Entry(i), yaml[i]);
  }
}

}  // namespace

runtime::Expected<Document> Document::Load(const std::string& path, std::string_view what) {
  std::ifstream in(path);
  if (!in) return runtime::Error{path + ": cannot open " + std::string(what)};
  std::stringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path);
}

runtime::Expected<Document> Document::Parse(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return runtime::Error{name + ":" + std::to_string(e.mark.line + 1) +
                          ": invalid YAML: " + e.msg};
  }
  return Check(root, name);
}

runtime::Expected<Document> Document::Check(const YAML::Node& root, const std::string& name) {
  // A file of nothing but comments parses as null, with no mark.
  if (!root.IsDefined() || root.IsNull()) {
    return runtime::Error{name + ":1: empty file: expected a mapping"};
  }
  const int line = root.Mark().line < 0 ? 1 : root.Mark().line + 1;
  auto problems = std::make_shared<Problems>(name);
  Node top(std::make_shared<const YAML::Node>(root), "", "", line, line, problems);
  if (!root.IsMap()) {
    problems->Add(line, "top level", top.Show(), "expected a mapping");
    return runtime::Error{problems->status().message()};
  }
  CheckKeys(top, root);
  if (!problems->ok()) return runtime::Error{problems->status().message()};
  return Document(std::move(top));
}

}  // namespace activedoor::config
