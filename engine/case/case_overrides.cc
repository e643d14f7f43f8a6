#include "engine/case/case_overrides.h"

#include <google/protobuf/descriptor.h>

#include <string>

#include "engine/case/field_path.h"
#include "engine/case/field_value.h"

namespace seaprop {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

Status field_error(std::string path, std::string_view value, std::string rule) {
  return Status::invalid_argument(FieldError{std::move(path), std::string(value), std::move(rule)}.to_string());
}

// Sets the last field of the path on `msg` from `value`.
Status assign(Message* msg, const FieldDescriptor* f, const std::string& path, std::string_view value) {
  const auto* r = msg->GetReflection();
  if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
    if (f->is_repeated() || (!value.empty() && value != "{}")) {
      return field_error(path, value, "is a message; only '{}' (select it) can be assigned");
    }
    r->MutableMessage(msg, f);
    return Status::ok();
  }
  r->ClearField(msg, f);
  if (value.empty()) return Status::ok();
  if (!f->is_repeated()) {
    const std::string rule = set_field_from_text(msg, f, value);
    return rule.empty() ? Status::ok() : field_error(path, value, rule);
  }
  size_t index = 0;
  for (size_t start = 0; start <= value.size(); ++index) {
    const size_t comma = std::min(value.find(',', start), value.size());
    const std::string_view item = trim_whitespace(value.substr(start, comma - start));
    const std::string rule = set_field_from_text(msg, f, item);
    if (!rule.empty()) return field_error(element_path(path, index), item, rule);
    start = comma + 1;
  }
  return Status::ok();
}

}  // namespace

Status apply_override(v1::CaseSpec* spec, std::string_view assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    return Status::invalid_argument("override '" + std::string(assignment) + "': expected field.path=value");
  }
  const std::string_view key = trim_whitespace(assignment.substr(0, eq));
  const std::string_view value = trim_whitespace(assignment.substr(eq + 1));
  v1::CaseSpec updated = *spec;
  Message* msg = &updated;
  std::string path;
  for (size_t start = 0;;) {
    const size_t dot = std::min(key.find('.', start), key.size());
    const std::string_view name = key.substr(start, dot - start);
    const FieldDescriptor* f = find_field(*msg->GetDescriptor(), name);
    if (f == nullptr) {
      if (name.empty()) return field_error(std::string(key), "", "empty field name in override path");
      return field_error(child_path(path, name), "", unknown_field_rule(*msg->GetDescriptor(), name));
    }
    path = child_path(path, f->name());
    if (dot == key.size()) {
      RETURN_IF_ERROR(assign(msg, f, path, value));
      break;
    }
    if (f->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE || f->is_repeated()) {
      return field_error(path, "", "is not a message, so it has no field '" + std::string(key.substr(dot + 1)) + "'");
    }
    msg = msg->GetReflection()->MutableMessage(msg, f);
    start = dot + 1;
  }
  spec->Swap(&updated);
  return Status::ok();
}

}  // namespace seaprop
