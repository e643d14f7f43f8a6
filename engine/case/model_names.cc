#include "engine/case/model_names.h"

namespace seaprop {

std::optional<v1::ModelKind> model_kind_from_name(std::string_view name) {
  if (name == kModelNames[0]) return v1::MODEL_KIND_ACTUATOR_DISK;
  if (name == kModelNames[1]) return v1::MODEL_KIND_BLADE_RESOLVED;
  return std::nullopt;
}

std::string_view model_name(v1::ModelKind kind) { return kind == v1::MODEL_KIND_BLADE_RESOLVED ? kModelNames[1] : kModelNames[0]; }

std::string model_name_rule(std::string_view field, std::string_view got) {
  std::string text = std::string(field) + ": must be";
  for (std::size_t i = 0; i < kModelNames.size(); ++i)
    text += std::string(i == 0 ? " \"" : " or \"") + std::string(kModelNames[i]) + "\"";
  return text + ", got \"" + std::string(got) + "\"";
}

}  // namespace seaprop
