// One value of a configuration file: where it is (its dotted key and source line) and what it
// holds, with checked reads that record a problem instead of throwing.
//
// A Node is a cheap handle into a Document. Looking up a key that is not there gives a node
// that is not present() and carries the line of the map it was looked up in, so a "required"
// problem points at that map. Checked reads return nothing for an absent node and record
// nothing (the caller knows whether the key is required); for a present node that does not fit
// they record "file:line: key: value: why" and return nothing, and the caller carries on, so all
// problems of a file come out at once.
//
// Keys are dotted paths: `door.initial.angle`. An entry of a list is `list[i]`, or `list.<name>`
// when it is a map with a plain `name` (letters, digits, '_', '-'), as deployment components
// and scenario obstacles are: `components.swing.parameters.amplitude`.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "activedoor/config/problems.h"
#include "activedoor/config/quantity.h"

namespace YAML {
class Node;
}

namespace activedoor::config {

class Node {
 public:
  bool present() const;
  const std::string& path() const { return path_; }
  // The last key of the path: the map key naming this node ("" for the root and list entries).
  const std::string& key() const { return key_; }
  // Line of the value (of the key when the value is empty; of the enclosing map when absent).
  int line() const { return line_; }
  // Line of the key naming this node; line() for the root and for list entries.
  int key_line() const { return key_line_; }

  bool IsMap() const;
  bool IsList() const;
  bool IsScalar() const;
  // A scalar's text; "" for anything else.
  std::string text() const;
  // The value as a message shows it: "<missing>", "<empty>", the text, "[3 entries]", "{...}".
  std::string Show() const;

  // The value at `key` of a map (the first one: a document has no duplicate keys).
  Node operator[](std::string_view key) const;
  // Entry `i` of a list.
  Node Entry(std::size_t i) const;
  // Number of entries of a list or a map, 0 otherwise.
  std::size_t size() const;
  // A map's values in file order, key() naming each; a list's entries.
  std::vector<Node> Children() const;
  // The same value addressed as `path` in messages (a reader whose files wrap values, as
  // {value, unit, source} does, names the field rather than its wrapper).
  Node Renamed(std::string path) const;

  // Checked reads (see the file comment).
  // Present, or records "<missing>: required".
  bool Require() const;
  // A map whose keys are all in `known`; an unknown key is recorded with the known ones.
  // An absent node is recorded too ("expected a mapping"): check present() for optional maps.
  bool ExpectMap(std::initializer_list<std::string_view> known) const;
  // A map with keys of the file's choosing (names of profiles, parameters, topics).
  bool ExpectMap() const;
  // A list (present, or recorded like ExpectMap).
  bool ExpectList() const;
  // A finite number inside `q`.
  std::optional<double> Number(const Quantity& q) const;
  // A list of min_size..max_size finite numbers, each inside `q`; entries are named `key[i]`.
  std::optional<std::vector<double>> Numbers(const Quantity& q, std::size_t min_size,
                                             std::size_t max_size) const;
  // An integer in [min, max] (written as one: no fraction, no exponent).
  std::optional<std::int64_t> Integer(std::int64_t min, std::int64_t max) const;
  std::optional<std::string> Text() const;
  std::optional<bool> Flag() const;
  // The index of the text among `choices`.
  std::optional<std::size_t> OneOf(std::initializer_list<std::string_view> choices) const;

  // Records a problem at this node: its line and key, its value shown (or `value`).
  void Fail(const std::string& why) const;
  void Fail(const std::string& value, const std::string& why) const;
  // The same at the line of the key naming this node (unknown and duplicate keys).
  void FailAtKey(const std::string& why) const;

  Problems& problems() const { return *problems_; }

 private:
  friend class Document;
  Node(std::shared_ptr<const YAML::Node> node, std::string path, std::string key, int line,
       int key_line, std::shared_ptr<Problems> problems);
  Node Child(const YAML::Node& key, const YAML::Node& value, const std::string& name) const;
  Node Absent(const std::string& path, const std::string& key) const;

  std::shared_ptr<const YAML::Node> node_;  // null when absent
  std::string path_;
  std::string key_;
  int line_ = 1;
  int key_line_ = 1;
  std::shared_ptr<Problems> problems_;
};

// "a", "a or b", "a, b or c".
std::string Alternatives(std::initializer_list<std::string_view> choices);

}  // namespace activedoor::config
