// Text → protobuf scalar conversion shared by the case loader and --set
// overrides, so that "2.5" for an int field or ".nan" for a double is rejected
// the same way whether it came from a file or from the command line.
//
// Accepted spellings (the contract the user documentation repeats):
// - double/float: decimal or exponent notation, optional leading '+'. Non-
//   finite values (.nan, .inf, -.inf, nan, inf, NaN, Infinity) are rejected.
// - int32/int64/uint32/uint64: integers; an integral value written in
//   floating notation ("5.0", "1e3") is accepted, a fractional one ("2.5") is
//   an error, as is anything outside the type's range (no silent truncation).
// - bool: true / false, case-insensitive.
// - enum: the value name, case-insensitive ("model_kind_blade_resolved"),
//   without the enum's prefix when every value carries it ("blade_resolved",
//   "ACTUATOR_DISK": ModelKind's values gained the MODEL_KIND_ prefix after
//   case files had been written without it), its number, or one of the
//   documented short aliases:
//     ModelKind:          ad → MODEL_KIND_ACTUATOR_DISK, blade | csm → MODEL_KIND_BLADE_RESOLVED
//     SurgeMode:          fixed → SURGE_FIXED, free → SURGE_FREE
//     RotationDirection:  right → RIGHT_HANDED, left → LEFT_HANDED
//     OutOfRangePolicy:   error → OUT_OF_RANGE_ERROR, linear → OUT_OF_RANGE_LINEAR
// - string: the text as is.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace google::protobuf {
class FieldDescriptor;
class Message;
}  // namespace google::protobuf

namespace seaprop {

// Sets the singular non-message `field` of `message` from `text`, or appends
// one element when the field is repeated. Returns "" on success; otherwise the
// rule the text breaks (e.g. "must be an integer") and leaves `message`
// unchanged. `field` must belong to `message` and must not be a message field.
std::string set_field_from_text(google::protobuf::Message* message,
                                const google::protobuf::FieldDescriptor* field, std::string_view text);

// `s` without leading and trailing white space.
std::string_view trim_whitespace(std::string_view s);

// Length of the well-formed UTF-8 sequence at text[i] (RFC 3629 §4: no
// overlong forms, no surrogates, at most U+10FFFF), or 0 when it is not one.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);

// "a number", "an integer", "true or false", "one of A, B", "text": what the
// field expects, for messages about a wrong YAML node kind.
std::string expected_kind(const google::protobuf::FieldDescriptor* field);

}  // namespace seaprop
