// Field errors and field paths of a CaseSpec.
//
// A FieldError says which field of a case is wrong, what it held and which
// rule it breaks; the loader, the validator and the override parser all report
// through it so that the CLI, the server and the worker print the same text:
//
//   propeller.diameter_m: must be > 0, got -0.14
//
// Paths use the proto field names joined by '.', with "[i]" after a repeated
// field's name for element i ("hull.resistance.table.speed_mps[3]"). The empty
// path denotes the case (document) as a whole and prints as "(case)".
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace google::protobuf {
class Descriptor;
class FieldDescriptor;
}  // namespace google::protobuf

namespace seaprop {

struct FieldError {
  std::string path;   // proto field path, "" for the whole case
  std::string value;  // the offending value as written/held; "" when there is none
  std::string rule;   // the rule broken, e.g. "must be > 0"

  // "path: rule, got value" (", got value" omitted when value is empty).
  std::string to_string() const;
  bool operator==(const FieldError&) const = default;
};

// All errors of one case, in the order they were found.
struct CaseErrors {
  std::vector<FieldError> errors;

  bool empty() const { return errors.empty(); }
  // One FieldError::to_string() per line, no trailing newline.
  std::string to_string() const;
};

// Joins every error's to_string() with '\n'.
std::string join_errors(const std::vector<FieldError>& errors);

// "parent.child" (or "child" when parent is empty).
std::string child_path(std::string_view parent, std::string_view child);
// "parent[index]".
std::string element_path(std::string_view parent, size_t index);

// Shortest text that reads back to the same double ("-0.14", "1e-06", "nan").
std::string format_number(double value);

// The field of `type` named `name` by its proto name or its lowerCamelCase
// JSON name; nullptr when there is none.
const google::protobuf::FieldDescriptor* find_field(const google::protobuf::Descriptor& type,
                                                    std::string_view name);

// The field name of `type` closest to `name` (edit distance, case-insensitive)
// when it is close enough to be a plausible misspelling; "" otherwise.
std::string nearest_field_name(const google::protobuf::Descriptor& type, std::string_view name);

// "unknown field" plus "; did you mean X?" when a close name exists.
std::string unknown_field_rule(const google::protobuf::Descriptor& type, std::string_view name);

}  // namespace seaprop
