#include "engine/case/field_value.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace seaprop {
namespace {

using google::protobuf::EnumDescriptor;
using google::protobuf::EnumValueDescriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

enum class NumberKind { kFinite, kNonFinite, kNotANumber };

struct ParsedNumber {
  NumberKind kind = NumberKind::kNotANumber;
  double value = 0.0;
};

// Decimal/exponent text, or one of the YAML/JSON spellings of inf and nan.
ParsedNumber parse_number(std::string_view text) {
  text = trim_whitespace(text);
  std::string_view body = text;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
  const std::string word = lower(body);
  if (word == ".inf" || word == "inf" || word == "infinity" || word == ".nan" || word == "nan") {
    return {NumberKind::kNonFinite, 0.0};
  }
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || end != text.data() + text.size()) return {};
  if (ec == std::errc::result_out_of_range || !std::isfinite(value)) return {NumberKind::kNonFinite, 0.0};
  if (ec != std::errc()) return {};
  return {NumberKind::kFinite, value};
}

// An integer in [lo, hi]; "5.0" and "1e3" are integers, "2.5" is not.
template <typename Int>
std::optional<Int> parse_integer(std::string_view text, std::string* rule) {
  text = trim_whitespace(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  constexpr Int lo = std::numeric_limits<Int>::min();
  constexpr Int hi = std::numeric_limits<Int>::max();
  const std::string range = "must be an integer within " + std::to_string(lo) + ".." + std::to_string(hi);
  Int value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!text.empty() && end == text.data() + text.size()) {
    if (ec == std::errc()) return value;
    *rule = range;  // digits only, but too many of them
    return std::nullopt;
  }
  const ParsedNumber number = parse_number(text);
  if (number.kind == NumberKind::kNotANumber) {
    *rule = "must be an integer";
  } else if (number.kind == NumberKind::kNonFinite || std::floor(number.value) != number.value) {
    *rule = "must be an integer (no fractional part)";
  } else if (number.value < static_cast<double>(lo) || number.value > static_cast<double>(hi) ||
             std::abs(number.value) > 9007199254740992.0) {  // 2^53: exact in a double
    *rule = range;
  } else {
    return static_cast<Int>(number.value);
  }
  return std::nullopt;
}

// Short spellings users asked for (see field_value.h), keyed by enum type.
struct EnumAlias {
  std::string_view enum_type;
  std::string_view alias;
  std::string_view value_name;
};
constexpr std::array<EnumAlias, 9> kEnumAliases{{
    {"seaprop.v1.ModelKind", "ad", "MODEL_KIND_ACTUATOR_DISK"},
    {"seaprop.v1.ModelKind", "blade", "MODEL_KIND_BLADE_RESOLVED"},
    {"seaprop.v1.ModelKind", "csm", "MODEL_KIND_BLADE_RESOLVED"},
    {"seaprop.v1.SurgeMode", "fixed", "SURGE_FIXED"},
    {"seaprop.v1.SurgeMode", "free", "SURGE_FREE"},
    {"seaprop.v1.RotationDirection", "right", "RIGHT_HANDED"},
    {"seaprop.v1.RotationDirection", "left", "LEFT_HANDED"},
    {"seaprop.v1.OutOfRangePolicy", "error", "OUT_OF_RANGE_ERROR"},
    {"seaprop.v1.OutOfRangePolicy", "linear", "OUT_OF_RANGE_LINEAR"},
}};

// The prefix proto style puts on an enum's value names: ModelKind → "MODEL_KIND_".
std::string value_prefix(const EnumDescriptor& type) {
  std::string prefix;
  for (const char ch : type.name()) {
    if (std::isupper(static_cast<unsigned char>(ch)) && !prefix.empty()) prefix += '_';
    prefix += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  }
  return prefix + "_";
}

// True when the enum's values carry its prefix, which case files may leave
// out (kind: ACTUATOR_DISK for MODEL_KIND_ACTUATOR_DISK, as written before
// the values had it).
bool values_prefixed(const EnumDescriptor& type) {
  const std::string prefix = value_prefix(type);
  for (int i = 0; i < type.value_count(); ++i)
    if (!type.value(i)->name().starts_with(prefix)) return false;
  return true;
}

std::string enum_choices(const EnumDescriptor& type) {
  // The *_UNSPECIFIED values are accepted but not advertised.
  std::string names;
  for (int i = 0; i < type.value_count(); ++i) {
    const std::string& name = type.value(i)->name();
    if (name.ends_with("_UNSPECIFIED")) continue;
    if (!names.empty()) names += ", ";
    names += name;
  }
  std::string out = "one of " + names;
  std::string aliases;
  for (const EnumAlias& a : kEnumAliases) {
    if (a.enum_type != type.full_name()) continue;
    if (!aliases.empty()) aliases += ", ";
    aliases += a.alias;
  }
  if (values_prefixed(type)) aliases += (aliases.empty() ? "" : "; ") + ("the " + value_prefix(type) + " prefix may be left out");
  if (!aliases.empty()) out += " (or " + aliases + ")";
  return out;
}

const EnumValueDescriptor* find_enum_value(const EnumDescriptor& type, std::string_view text) {
  text = trim_whitespace(text);
  const std::string wanted = lower(text);
  const std::string prefix = values_prefixed(type) ? lower(value_prefix(type)) : "";
  for (int i = 0; i < type.value_count(); ++i) {
    const std::string name = lower(type.value(i)->name());
    if (name == wanted || (!prefix.empty() && name == prefix + wanted)) return type.value(i);
  }
  for (const EnumAlias& a : kEnumAliases) {
    if (a.enum_type == type.full_name() && a.alias == wanted) {
      return type.FindValueByName(std::string(a.value_name));
    }
  }
  int number = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) {
    return type.FindValueByNumber(number);
  }
  return nullptr;
}

std::string set_double(Message* m, const FieldDescriptor* f, std::string_view text) {
  const ParsedNumber n = parse_number(text);
  if (n.kind == NumberKind::kNotANumber) return "must be a number";
  if (n.kind == NumberKind::kNonFinite) return "must be a finite number";
  const Reflection* r = m->GetReflection();
  if (f->cpp_type() == FieldDescriptor::CPPTYPE_FLOAT) {
    if (std::abs(n.value) > std::numeric_limits<float>::max()) return "must be a finite number";
    const auto v = static_cast<float>(n.value);
    f->is_repeated() ? r->AddFloat(m, f, v) : r->SetFloat(m, f, v);
  } else {
    f->is_repeated() ? r->AddDouble(m, f, n.value) : r->SetDouble(m, f, n.value);
  }
  return "";
}

template <typename Int, typename Setter, typename Adder>
std::string set_integer(Message* m, const FieldDescriptor* f, std::string_view text, Setter set, Adder add) {
  std::string rule;
  const std::optional<Int> v = parse_integer<Int>(text, &rule);
  if (!v) return rule;
  const Reflection* r = m->GetReflection();
  f->is_repeated() ? (r->*add)(m, f, *v) : (r->*set)(m, f, *v);
  return "";
}

std::string set_bool(Message* m, const FieldDescriptor* f, std::string_view text) {
  const std::string word = lower(trim_whitespace(text));
  if (word != "true" && word != "false") return "must be true or false";
  const Reflection* r = m->GetReflection();
  f->is_repeated() ? r->AddBool(m, f, word == "true") : r->SetBool(m, f, word == "true");
  return "";
}

std::string set_enum(Message* m, const FieldDescriptor* f, std::string_view text) {
  const EnumValueDescriptor* v = find_enum_value(*f->enum_type(), text);
  if (v == nullptr) return "must be " + enum_choices(*f->enum_type());
  const Reflection* r = m->GetReflection();
  f->is_repeated() ? r->AddEnum(m, f, v) : r->SetEnum(m, f, v);
  return "";
}

// A proto3 string must be UTF-8: a message holding other bytes serializes
// to bytes that do not parse (found by fuzz/case_overrides_fuzzer.cc with
// `name=` and two 0xff bytes; a case file's text is checked whole).
std::string set_string(Message* m, const FieldDescriptor* f, std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) return "must be UTF-8 text (byte " + std::to_string(i) + " is not)";
    i += length;
  }
  const Reflection* r = m->GetReflection();
  f->is_repeated() ? r->AddString(m, f, std::string(text)) : r->SetString(m, f, std::string(text));
  return "";
}

}  // namespace

std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) {
    return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0;
  };
  const unsigned char b0 = byte(0);
  const auto continuation = [&](std::size_t k, unsigned char lo = 0x80, unsigned char hi = 0xbf) {
    return byte(k) >= lo && byte(k) <= hi;
  };
  if (b0 < 0x80) return 1;
  if (b0 >= 0xc2 && b0 <= 0xdf) return continuation(1) ? 2 : 0;
  if (b0 >= 0xe0 && b0 <= 0xef) {
    const unsigned char lo = b0 == 0xe0 ? 0xa0 : 0x80, hi = b0 == 0xed ? 0x9f : 0xbf;
    return continuation(1, lo, hi) && continuation(2) ? 3 : 0;
  }
  if (b0 >= 0xf0 && b0 <= 0xf4) {
    const unsigned char lo = b0 == 0xf0 ? 0x90 : 0x80, hi = b0 == 0xf4 ? 0x8f : 0xbf;
    return continuation(1, lo, hi) && continuation(2) && continuation(3) ? 4 : 0;
  }
  return 0;
}

std::string_view trim_whitespace(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string set_field_from_text(Message* m, const FieldDescriptor* f, std::string_view text) {
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      return set_double(m, f, text);
    case FieldDescriptor::CPPTYPE_INT32:
      return set_integer<int32_t>(m, f, text, &Reflection::SetInt32, &Reflection::AddInt32);
    case FieldDescriptor::CPPTYPE_INT64:
      return set_integer<int64_t>(m, f, text, &Reflection::SetInt64, &Reflection::AddInt64);
    case FieldDescriptor::CPPTYPE_UINT32:
      return set_integer<uint32_t>(m, f, text, &Reflection::SetUInt32, &Reflection::AddUInt32);
    case FieldDescriptor::CPPTYPE_UINT64:
      return set_integer<uint64_t>(m, f, text, &Reflection::SetUInt64, &Reflection::AddUInt64);
    case FieldDescriptor::CPPTYPE_BOOL:
      return set_bool(m, f, text);
    case FieldDescriptor::CPPTYPE_ENUM:
      return set_enum(m, f, text);
    case FieldDescriptor::CPPTYPE_STRING:
      return set_string(m, f, text);
    case FieldDescriptor::CPPTYPE_MESSAGE:
      break;
  }
  return "is a message, not a value";
}

std::string expected_kind(const FieldDescriptor* f) {
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      return "a number";
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64:
      return "an integer";
    case FieldDescriptor::CPPTYPE_BOOL:
      return "true or false";
    case FieldDescriptor::CPPTYPE_ENUM:
      return enum_choices(*f->enum_type());
    case FieldDescriptor::CPPTYPE_STRING:
      return "text";
    case FieldDescriptor::CPPTYPE_MESSAGE:
      break;
  }
  return "a mapping of " + f->message_type()->name() + " fields";
}

}  // namespace seaprop
