#include "topic_fields.h"

#include <yaml-cpp/yaml.h>

#include "activedoor/msg/field_text.h"

namespace activedoor::tools {
namespace {

// A node as one line of YAML, for messages ("[1, 2]", "{x: 1}").
std::string FlowText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter emitter;
  emitter.SetSeqFormat(YAML::Flow);
  emitter.SetMapFormat(YAML::Flow);
  emitter << node;
  return emitter.c_str();
}

runtime::Error FieldError(const std::string& path, const std::string& value,
                          const std::string& why) {
  return runtime::Error{"field '" + path + "' = '" + value + "': " + why};
}

class FieldSetter {
 public:
  FieldSetter(const runtime::TopicType& type, void* sample, std::set<std::string>* set)
      : type_(type), sample_(sample), set_(set) {}

  runtime::Status Set(const std::string& path, const YAML::Node& node) {
    if (node.IsMap()) {
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) {
          return FieldError(path, FlowText(node), "a key is not a field name");
        }
        runtime::Status s = Set(Join(path, kv.first.Scalar()), kv.second);
        if (!s) return s;
      }
      return {};
    }
    if (node.IsSequence()) {
      // The length first, so a list is the whole sequence and a bound is named as such.
      if (auto s = SetText(path + ".length", std::to_string(node.size()), path, FlowText(node));
          !s) {
        return s;
      }
      for (std::size_t i = 0; i < node.size(); ++i) {
        runtime::Status s = Set(path + "[" + std::to_string(i) + "]", node[i]);
        if (!s) return s;
      }
      return {};
    }
    if (node.IsScalar()) return SetText(path, node.Scalar(), path, node.Scalar());
    return FieldError(path, "", "no value (an empty string is \"\")");
  }

 private:
  // `door` alone is the header's key.
  static std::string Join(const std::string& path, const std::string& key) {
    if (path.empty()) return key == "door" ? "header.door" : key;
    return path + "." + key;
  }

  runtime::Status SetText(const std::string& path, const std::string& text,
                          const std::string& shown_path, const std::string& shown_value) {
    std::string why;
    if (!msg::SetField(type_.name, sample_, path, text, &why)) {
      return FieldError(shown_path, shown_value, why);
    }
    if (set_ != nullptr) set_->insert(path);
    return {};
  }

  const runtime::TopicType& type_;
  void* sample_;
  std::set<std::string>* set_;
};

runtime::Status ApplyAll(const runtime::TopicType& type, void* sample,
                         const std::vector<std::string>& words, std::set<std::string>* set) {
  FieldSetter setter(type, sample, set);
  for (const std::string& word : words) {
    const std::size_t first = word.find_first_not_of(" \t");
    const bool mapping = first != std::string::npos && word[first] == '{';
    const std::size_t equals = word.find('=');
    if (!mapping && (equals == std::string::npos || equals == 0)) {
      return runtime::Error{"fields '" + word +
                            "': neither a YAML mapping '{field: value, ...}' nor field=value"};
    }
    const std::string path = mapping ? "" : word.substr(0, equals);
    const std::string value = mapping ? word : word.substr(equals + 1);
    YAML::Node node;
    try {
      node = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      if (mapping) return runtime::Error{"fields '" + word + "': not YAML: " + e.msg};
      return FieldError(path, value, "not a YAML value: " + e.msg);
    }
    if (mapping && !node.IsMap()) {
      return runtime::Error{"fields '" + word + "': not a YAML mapping {field: value, ...}"};
    }
    // A pair's path is used as given, except a lone `door`.
    runtime::Status s = setter.Set(path == "door" ? "header.door" : path, node);
    if (!s) return s;
  }
  return {};
}

}  // namespace

runtime::Status ApplyFields(const runtime::TopicType& type, void* sample,
                            const std::vector<std::string>& words, std::set<std::string>* set) {
  // On a copy: a bad word leaves the sample as it was, not half set.
  void* scratch = type.create();
  type.copy(sample, scratch);
  std::set<std::string> scratch_set;
  runtime::Status s = ApplyAll(type, scratch, words, &scratch_set);
  if (s) {
    type.copy(scratch, sample);
    if (set != nullptr) set->insert(scratch_set.begin(), scratch_set.end());
  }
  type.destroy(scratch);
  return s;
}

}  // namespace activedoor::tools
