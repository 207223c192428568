// Reader for parameter files in which every number carries its unit and where it comes from:
//
//   inertia: {value: 14.38, unit: kg*m^2, source: "Tab. B.3"}
//   detent:
//     angle: {value: [0.0, 0.15, ...], unit: rad, source: "assumption, shaped after Fig. 4.14"}
//
// Keys are addressed by dotted paths ("detent.angle"). Each number is read against a
// config::Quantity: its unit must match the file's character for character, and its value must
// lie in the quantity's physical range (param_bounds.h); `source` must be present and non-empty.
// The keys read are the file's schema: a key the loader never asked for (a typo, a field of
// another model) is refused at Finish() with the known keys of its map. The file itself passes
// the checks of config::Document (no duplicate key, not empty). Problems are collected, not
// thrown: each reads "file:line: key: value: why", and Finish() returns them all at once so a
// user fixes a file in one go.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/config/document.h"
#include "activedoor/config/quantity.h"
#include "activedoor/runtime/result.h"

namespace activedoor::sim {

class ParamReader {
 public:
  static runtime::Expected<ParamReader> Open(const std::string& path);
  // `name` stands in for the file name in messages.
  static runtime::Expected<ParamReader> Parse(const std::string& text, const std::string& name);

  // Whether the file has `key` (a probe: it does not make the key part of the schema).
  bool Has(const std::string& key) const;
  // A required number; returns 0 and records an error when missing or invalid.
  double Scalar(const std::string& key, const config::Quantity& q);
  // An optional number: `fallback` when the key is absent.
  double ScalarOr(const std::string& key, const config::Quantity& q, double fallback);
  // A list of at least `min_size` numbers, each inside `q`.
  std::vector<double> Vector(const std::string& key, const config::Quantity& q,
                             std::size_t min_size = 1);
  // Plain (unit-less) entries: `key: text` or `key: true`.
  std::string Text(const std::string& key, const std::string& fallback);
  bool Flag(const std::string& key, bool fallback);
  // The part at `key` belongs to the schema but is not read (a disabled part's tables may stay
  // in the file).
  void Skip(const std::string& key);

  // Records a problem found by a cross-field check of the caller.
  void Fail(const std::string& key, const std::string& value, const std::string& why);
  bool ok() const { return doc_.problems().ok(); }
  // Every problem, unknown keys included; Ok when none.
  runtime::Status Finish();
  const std::string& file() const { return doc_.problems().file(); }

 private:
  explicit ParamReader(config::Document doc) : doc_(std::move(doc)) {}
  // The node at `key` (a dotted path, "name[i]" for an entry of a list's value); a missing
  // node carries the line of its deepest existing parent.
  config::Node Find(const std::string& key) const;
  // Makes `key` and its parents part of the schema; `leaf`: not walked into for unknown keys.
  void Know(const std::string& key, bool leaf);
  // The `value` of the {value, unit, source} map at `key`, if it is one with the unit `q` has.
  std::optional<config::Node> ValueNode(const std::string& key, const config::Quantity& q);
  void CheckUnknown(const config::Node& map, const std::string& prefix);

  config::Document doc_;
  std::map<std::string, bool> known_;  // key -> leaf
  bool unknown_checked_ = false;
};

}  // namespace activedoor::sim
