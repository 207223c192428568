// A configuration file read into Nodes, after the checks that hold for every file of the
// product: it opens, it is YAML, it is not empty, its top level is a mapping, and no map in it
// (at any depth) gives a key twice. yaml-cpp alone keeps one of two equal keys and drops the
// other without a word; here both lines are named and the file is refused.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "activedoor/config/node.h"
#include "activedoor/config/problems.h"
#include "activedoor/runtime/result.h"

namespace activedoor::config {

class Document {
 public:
  // `what` names the kind of file in "cannot open" ("deployment file").
  static runtime::Expected<Document> Load(const std::string& path, std::string_view what);
  // `name` stands in for the file name in messages.
  static runtime::Expected<Document> Parse(const std::string& text, const std::string& name);

  // The top-level mapping; its Nodes record their problems in problems().
  const Node& root() const { return root_; }
  Problems& problems() const { return root_.problems(); }
  // Every problem recorded so far; Ok when none.
  runtime::Status Finish() const { return problems().status(); }

 private:
  explicit Document(Node root) : root_(std::move(root)) {}
  static runtime::Expected<Document> Check(const YAML::Node& root, const std::string& name);

  Node root_;
};

}  // namespace activedoor::config
