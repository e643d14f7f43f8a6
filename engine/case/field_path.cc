#include "engine/case/field_path.h"

#include <google/protobuf/descriptor.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace seaprop {

std::string FieldError::to_string() const {
  std::string out = path.empty() ? std::string("(case)") : path;
  out += ": ";
  out += rule;
  if (!value.empty()) {
    out += ", got ";
    out += value;
  }
  return out;
}

std::string join_errors(const std::vector<FieldError>& errors) {
  std::string out;
  for (const FieldError& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.to_string();
  }
  return out;
}

std::string CaseErrors::to_string() const { return join_errors(errors); }

std::string child_path(std::string_view parent, std::string_view child) {
  if (parent.empty()) return std::string(child);
  std::string out(parent);
  out += '.';
  out += child;
  return out;
}

std::string element_path(std::string_view parent, size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Plain decimals read best in messages ("100000", "0.14"); exponents only
  // for the very small and very large.
  const double magnitude = std::abs(value);
  const bool fixed = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  char buf[400];
  auto [end, ec] = fixed ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed)
                         : std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
  if (ec != std::errc()) return "?";
  return std::string(buf, end);
}

const google::protobuf::FieldDescriptor* find_field(const google::protobuf::Descriptor& type,
                                                    std::string_view name) {
  const std::string key(name);
  if (const auto* f = type.FindFieldByName(key)) return f;
  for (int i = 0; i < type.field_count(); ++i) {
    if (type.field(i)->json_name() == key) return type.field(i);
  }
  return nullptr;
}

namespace {

// Levenshtein distance, case-insensitive; names here are short (< 40 chars).
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      const size_t next = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = row[j];
      row[j] = next;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_field_name(const google::protobuf::Descriptor& type, std::string_view name) {
  if (name.size() > 200) return "";
  std::string best;
  size_t best_distance = 0;
  for (int i = 0; i < type.field_count(); ++i) {
    const std::string& candidate = type.field(i)->name();
    const size_t d = edit_distance(name, candidate);
    if (best.empty() || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  // A misspelling changes a few characters, not most of the word.
  const size_t allowed = std::max<size_t>(2, best.size() / 4);
  return best_distance <= allowed ? best : "";
}

std::string unknown_field_rule(const google::protobuf::Descriptor& type, std::string_view name) {
  const std::string suggestion = nearest_field_name(type, name);
  if (suggestion.empty()) return "unknown field";
  return "unknown field; did you mean " + suggestion + "?";
}

}  // namespace seaprop
