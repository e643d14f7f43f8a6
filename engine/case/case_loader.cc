#include "engine/case/case_loader.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/util/json_util.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "engine/case/field_value.h"
#include "engine/common/file_reader.h"

namespace seaprop {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::OneofDescriptor;

// How a node is shown after ", got ": the text of a scalar, else its kind.
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Undefined: return "nothing";
    case YAML::NodeType::Scalar: break;
  }
  const std::string& text = node.Scalar();
  if (text.empty()) return "''";
  std::string shown = text.substr(0, 60);
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  }
  return text.size() > 60 ? shown + "..." : shown;
}

std::string line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? std::string() : " (line " + std::to_string(mark.line + 1) + ")";
}

// Maps YAML nodes onto a message by reflection, collecting every error.
class NodeMapper {
 public:
  NodeMapper(const CaseLoadLimits& limits, std::vector<FieldError>* errors)
      : limits_(limits), errors_(errors) {}

  void map_message(const YAML::Node& node, Message* msg, const std::string& path, int depth) {
    if (depth > limits_.max_depth) {
      add(path, "", "nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
      return;
    }
    if (node.IsNull()) return;  // `calm:` selects the message with no fields
    if (!node.IsMap()) {
      add(path, describe(node), "must be a mapping of " + msg->GetDescriptor()->name() + " fields");
      return;
    }
    std::set<const FieldDescriptor*> seen;
    std::map<const OneofDescriptor*, std::string> oneof_member;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) {
        add(path, describe(entry.first), "keys must be field names" + line_of(entry.first));
        continue;
      }
      const std::string& key = entry.first.Scalar();
      const FieldDescriptor* field = find_field(*msg->GetDescriptor(), key);
      if (field == nullptr) {
        add(child_path(path, key), "", unknown_field_rule(*msg->GetDescriptor(), key));
        continue;
      }
      const std::string field_path = child_path(path, field->name());
      if (!seen.insert(field).second) {
        add(field_path, "", "is given twice" + line_of(entry.first));
        continue;
      }
      if (const OneofDescriptor* oneof = field->real_containing_oneof()) {
        auto [it, first] = oneof_member.emplace(oneof, field->name());
        if (!first) {
          add(path, it->second + " and " + field->name(), "only one of " + oneof_members(*oneof) + " may be set");
          continue;
        }
      }
      map_field(entry.second, msg, field, field_path, depth);
    }
  }

 private:
  static std::string oneof_members(const OneofDescriptor& oneof) {
    std::string out;
    for (int i = 0; i < oneof.field_count(); ++i) {
      if (i > 0) out += ", ";
      out += oneof.field(i)->name();
    }
    return out;
  }

  void map_field(const YAML::Node& value, Message* msg, const FieldDescriptor* field, const std::string& path,
                 int depth) {
    if (field->is_repeated()) {
      map_repeated(value, msg, field, path);
    } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      map_message(value, msg->GetReflection()->MutableMessage(msg, field), path, depth + 1);
    } else {
      map_scalar(value, msg, field, path);
    }
  }

  void map_scalar(const YAML::Node& value, Message* msg, const FieldDescriptor* field, const std::string& path) {
    if (!value.IsScalar()) {
      add(path, describe(value), "must be " + expected_kind(field));
      return;
    }
    const std::string rule = set_field_from_text(msg, field, value.Scalar());
    if (!rule.empty()) add(path, describe(value), rule);
  }

  void map_repeated(const YAML::Node& value, Message* msg, const FieldDescriptor* field, const std::string& path) {
    if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      add(path, "", "repeated messages are not supported by the loader");  // none in CaseSpec
      return;
    }
    if (!value.IsSequence()) {
      add(path, describe(value), "must be a sequence, each element " + expected_kind(field));
      return;
    }
    if (value.size() > limits_.max_sequence_length) {
      add(path, std::to_string(value.size()) + " elements",
          "must have at most " + std::to_string(limits_.max_sequence_length) + " elements");
      return;
    }
    size_t i = 0;
    for (const YAML::Node& element : value) {  // iterate: value[i] is not O(1) in yaml-cpp
      const std::string element_at = element_path(path, i++);
      if (!element.IsScalar()) {
        add(element_at, describe(element), "must be " + expected_kind(field));
        continue;
      }
      const std::string rule = set_field_from_text(msg, field, element.Scalar());
      if (!rule.empty()) add(element_at, describe(element), rule);
    }
  }

  void add(std::string path, std::string value, std::string rule) {
    errors_->push_back({std::move(path), std::move(value), std::move(rule)});
  }

  const CaseLoadLimits& limits_;
  std::vector<FieldError>* errors_;
};

FieldError not_text_error(std::string_view text, size_t i, const char* what) {
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[i]));
  return {"", std::string("byte ") + byte + " at offset " + std::to_string(i),
          std::string("case file must be text (YAML or JSON in UTF-8); this is ") + what};
}

// Rejects what must not reach the YAML parser: oversize or binary text. A
// file of binary bytes is named as such (yaml-cpp would read many of them as
// UTF-16 or as nothing and report an empty case).
bool check_text(std::string_view text, const CaseLoadLimits& limits, std::vector<FieldError>* errors) {
  if (text.size() > limits.max_text_bytes) {
    errors->push_back({"", std::to_string(text.size()) + " bytes",
                       "case text must be at most " + std::to_string(limits.max_text_bytes) + " bytes"});
    return false;
  }
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      errors->push_back(not_text_error(text, i, "binary data (a control byte)"));
      return false;
    }
    const size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      errors->push_back(not_text_error(text, i, "binary data or another encoding (not UTF-8)"));
      return false;
    }
    i += length;
  }
  return true;
}

// Depth and size of the whole node tree, aliases expanded, before mapping:
// bounds the mapper's work even for alias bombs and deep garbage.
bool check_tree(const YAML::Node& root, const CaseLoadLimits& limits, std::vector<FieldError>* errors) {
  const size_t node_budget = 4 * limits.max_text_bytes;
  size_t visited = 0;
  std::vector<std::pair<YAML::Node, int>> stack{{root, 0}};
  while (!stack.empty()) {
    auto [node, depth] = stack.back();
    stack.pop_back();
    if (++visited > node_budget) {
      errors->push_back({"", "", "case expands to more than " + std::to_string(node_budget) + " YAML nodes"});
      return false;
    }
    if (depth > limits.max_depth) {
      errors->push_back({"", "", "nesting must be at most " + std::to_string(limits.max_depth) + " levels" +
                                     line_of(node)});
      return false;
    }
    if (node.IsSequence()) {
      for (const auto& child : node) stack.emplace_back(child, depth + 1);
    } else if (node.IsMap()) {
      for (const auto& entry : node) stack.emplace_back(entry.second, depth + 1);
    }
  }
  return true;
}

// Where the documents of a YAML stream start; nothing else is kept.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The number of documents in `text`, counted up to two. yaml-cpp 0.7 (Debian
// 12) does not consume a token it cannot start a node with (a ',' outside a
// flow collection): it reports an empty document there again and again, and
// YAML::LoadAll() loops forever, collecting them (found by
// fuzz/case_loader_fuzzer.cc; fixed upstream by jbeder/yaml-cpp#1319). A
// second document that starts where the previous one did is that token: a
// syntax error at its place.
int count_documents(const std::string& text, std::vector<FieldError>* errors) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (starts.marks.size() < 3 && parser.HandleNextDocument(starts)) {
    const std::vector<YAML::Mark>& m = starts.marks;
    if (m.size() >= 2 && m[m.size() - 1].pos == m[m.size() - 2].pos) {
      errors->push_back({"", "", "YAML syntax error at line " + std::to_string(m.back().line + 1) + ", column " +
                                     std::to_string(m.back().column + 1) + ": unexpected character"});
      return -1;
    }
  }
  return static_cast<int>(starts.marks.size());
}

// Parses exactly one YAML document; syntax errors carry their line.
bool parse_document(std::string_view text, YAML::Node* root, std::vector<FieldError>* errors) {
  try {
    const std::string copy(text);
    const int documents = count_documents(copy, errors);
    if (documents < 0) return false;
    if (documents > 1) {
      errors->push_back({"", "more than one document", "a case file holds one YAML document"});
      return false;
    }
    *root = YAML::Load(copy);
  } catch (const YAML::DeepRecursion& e) {
    errors->push_back({"", "", "nesting is deeper than the YAML parser allows (" + std::to_string(e.depth()) +
                                   " levels at line " + std::to_string(e.mark.line + 1) + ")"});
    return false;
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.is_null() ? std::string()
                                               : " at line " + std::to_string(e.mark.line + 1) + ", column " +
                                                     std::to_string(e.mark.column + 1);
    errors->push_back({"", "", "YAML syntax error" + where + ": " + e.msg});
    return false;
  }
  if (root->IsNull() || !root->IsDefined()) {
    errors->push_back({"", "", "case file is empty"});
    return false;
  }
  if (!root->IsMap()) {
    errors->push_back({"", describe(*root), "case must be a mapping of CaseSpec fields"});
    return false;
  }
  return true;
}

Status failure(const std::vector<FieldError>& found, std::vector<FieldError>* errors) {
  if (errors != nullptr) errors->insert(errors->end(), found.begin(), found.end());
  return Status::invalid_argument(join_errors(found));
}

void emit_message(YAML::Emitter& out, const Message& msg);

void emit_value(YAML::Emitter& out, const Message& msg, const FieldDescriptor* f, int index) {
  const auto* r = msg.GetReflection();
  const bool rep = index >= 0;
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      out << format_number(rep ? r->GetRepeatedDouble(msg, f, index) : r->GetDouble(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_FLOAT:
      out << format_number(rep ? r->GetRepeatedFloat(msg, f, index) : r->GetFloat(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_INT32:
      out << std::to_string(rep ? r->GetRepeatedInt32(msg, f, index) : r->GetInt32(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_INT64:
      out << std::to_string(rep ? r->GetRepeatedInt64(msg, f, index) : r->GetInt64(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_UINT32:
      out << std::to_string(rep ? r->GetRepeatedUInt32(msg, f, index) : r->GetUInt32(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_UINT64:
      out << std::to_string(rep ? r->GetRepeatedUInt64(msg, f, index) : r->GetUInt64(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_BOOL:
      out << ((rep ? r->GetRepeatedBool(msg, f, index) : r->GetBool(msg, f)) ? "true" : "false");
      break;
    case FieldDescriptor::CPPTYPE_ENUM:
      out << (rep ? r->GetRepeatedEnum(msg, f, index) : r->GetEnum(msg, f))->name();
      break;
    case FieldDescriptor::CPPTYPE_STRING:
      out << YAML::DoubleQuoted << (rep ? r->GetRepeatedString(msg, f, index) : r->GetString(msg, f));
      break;
    case FieldDescriptor::CPPTYPE_MESSAGE:
      emit_message(out, rep ? r->GetRepeatedMessage(msg, f, index) : r->GetMessage(msg, f));
      break;
  }
}

void emit_message(YAML::Emitter& out, const Message& msg) {
  std::vector<const FieldDescriptor*> fields;
  msg.GetReflection()->ListFields(msg, &fields);
  out << YAML::BeginMap;
  for (const FieldDescriptor* f : fields) {
    out << YAML::Key << f->name() << YAML::Value;
    if (!f->is_repeated()) {
      emit_value(out, msg, f, -1);
      continue;
    }
    out << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < msg.GetReflection()->FieldSize(msg, f); ++i) emit_value(out, msg, f, i);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

}  // namespace

Status load_case_text(std::string_view text, v1::CaseSpec* out, std::vector<FieldError>* errors,
                      const CaseLoadLimits& limits) {
  out->Clear();
  std::vector<FieldError> found;
  YAML::Node root;
  if (!check_text(text, limits, &found) || !parse_document(text, &root, &found) ||
      !check_tree(root, limits, &found)) {
    return failure(found, errors);
  }
  NodeMapper(limits, &found).map_message(root, out, "", 0);
  if (!found.empty()) return failure(found, errors);
  return Status::ok();
}

Status load_case_file(const std::string& path, v1::CaseSpec* out, std::vector<FieldError>* errors,
                      const CaseLoadLimits& limits) {
  Result<std::string> text = read_file(path, limits.max_text_bytes);
  if (!text.is_ok()) {
    const bool oversized = text.status().code() == StatusCode::kResourceExhausted;
    const FieldError e = oversized ? FieldError{"", "more than " + std::to_string(limits.max_text_bytes) + " bytes",
                                                "case file must be at most " + std::to_string(limits.max_text_bytes) +
                                                    " bytes"}
                                   : FieldError{"", path, "case file cannot be opened"};
    if (errors != nullptr) errors->push_back(e);
    return oversized ? Status::invalid_argument(e.to_string()) : Status::not_found(e.to_string());
  }
  return load_case_text(*text, out, errors, limits);
}

std::string case_to_yaml(const v1::CaseSpec& spec) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  emit_message(out, spec);
  return std::string(out.c_str()) + "\n";
}

std::string case_to_json(const v1::CaseSpec& spec) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.add_whitespace = true;
  std::string json;
  // Cannot fail for a valid message of a generated type.
  (void)google::protobuf::util::MessageToJsonString(spec, &json, options);
  return json;
}

}  // namespace seaprop
