#include "engine/propeller/propeller_model.h"

namespace seaprop {
namespace {
struct RegisteredModel {
  PropellerModelRegistry::Factory factory;
  PropellerModelRegistry::DefaultTimeStep default_time_step;
};

std::map<std::string, RegisteredModel>& factories() {
  static std::map<std::string, RegisteredModel> registry;
  return registry;
}
}  // namespace

bool PropellerModelRegistry::add(const std::string& name, Factory factory, DefaultTimeStep default_time_step) {
  factories()[name] = {std::move(factory), std::move(default_time_step)};
  return true;
}

std::optional<ModelTimeStep> PropellerModelRegistry::default_time_step(const std::string& name,
                                                                       const TimeStepInputs& inputs) {
  auto it = factories().find(name);
  if (it == factories().end() || !it->second.default_time_step) return std::nullopt;
  return it->second.default_time_step(inputs);
}

Result<std::unique_ptr<PropellerModel>> PropellerModelRegistry::create(const std::string& name,
                                                                       const PropellerModelContext& context) {
  auto it = factories().find(name);
  if (it == factories().end()) {
    std::string known;
    for (const auto& [n, f] : factories()) known += (known.empty() ? "" : ", ") + n;
    return Status::invalid_argument("model.kind: unknown propeller model '" + name + "' (available: " + known + ")");
  }
  return it->second.factory(context);
}

std::vector<std::string> PropellerModelRegistry::names() {
  std::vector<std::string> out;
  for (const auto& [n, f] : factories()) out.push_back(n);
  return out;
}

}  // namespace seaprop
