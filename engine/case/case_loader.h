// Case files: YAML or JSON text mapped 1:1 onto seaprop.v1.CaseSpec.
//
// Keys are the proto field names (lower_snake_case) or their lowerCamelCase
// JSON names; nested messages are YAML mappings, repeated fields are YAML
// sequences, enums are names (case-insensitive, plus the short aliases listed
// in field_value.h, e.g. model.kind: blade). JSON is YAML flow syntax and is
// read by the same parser. An empty mapping or an empty value (`calm:` or
// `calm: {}`) selects a message (e.g. a oneof member) without setting fields.
//
// The loader checks the *shape* of the text: unknown keys (with a nearest-name
// suggestion), duplicate keys, wrong node kinds, numbers that are not finite,
// integers that are fractional or out of range, two members of one oneof, and
// the size limits below. It collects every error instead of stopping at the
// first. Physical rules (ranges, sorted tables, required fields) are checked
// by validate_case() (case_validation.h) on the loaded message.
//
//   v1::CaseSpec spec;
//   std::vector<FieldError> errors;
//   Status s = load_case_file("dtc.yaml", &spec, &errors);
//   if (s.is_ok()) errors = validate_case(spec);
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "engine/case/field_path.h"
#include "engine/common/status.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {

// Guards against absurd input; generous for real cases.
struct CaseLoadLimits {
  size_t max_text_bytes = size_t{1} << 20;  // 1 MiB
  size_t max_sequence_length = 100'000;     // elements of one YAML sequence
  int max_depth = 32;                       // nesting of mappings/sequences
};

// Parses `text` into `*out` (cleared first). On success returns OK and leaves
// `*errors` untouched. On failure returns kInvalidArgument whose message is
// every error joined by lines, and appends the errors to `*errors` (may be
// null). `*out` then holds what could be mapped and must not be used.
Status load_case_text(std::string_view text, v1::CaseSpec* out, std::vector<FieldError>* errors,
                      const CaseLoadLimits& limits = {});

// Reads the file at `path` and loads it as above. A file that cannot be read
// gives kNotFound naming the path.
Status load_case_file(const std::string& path, v1::CaseSpec* out, std::vector<FieldError>* errors,
                      const CaseLoadLimits& limits = {});

// Canonical YAML of `spec`: proto field names, fields in declaration order,
// set fields only, numbers in shortest round-trip form. load_case_text() of
// the result gives back a message equal to `spec`.
std::string case_to_yaml(const v1::CaseSpec& spec);

// Protobuf's JSON mapping with proto field names (uint64 as strings), which
// load_case_text() also reads back exactly.
std::string case_to_json(const v1::CaseSpec& spec);

}  // namespace seaprop
