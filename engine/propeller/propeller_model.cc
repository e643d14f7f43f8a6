#include "engine/propeller/propeller_model.h"

namespace seaprop {
namespace {
std::map<std::string, PropellerModelRegistry::Factory>& factories() {
  static std::map<std::string, PropellerModelRegistry::Factory> registry;
  return registry;
}
}  // namespace

bool PropellerModelRegistry::add(const std::string& name, Factory factory) {
  factories()[name] = std::move(factory);
  return true;
}

Result<std::unique_ptr<PropellerModel>> PropellerModelRegistry::create(const std::string& name,
                                                                       const PropellerModelContext& context) {
  auto it = factories().find(name);
  if (it == factories().end()) {
    std::string known;
    for (const auto& [n, f] : factories()) known += (known.empty() ? "" : ", ") + n;
    return Status::invalid_argument("model.kind: unknown propeller model '" + name + "' (available: " + known + ")");
  }
  return it->second(context);
}

std::vector<std::string> PropellerModelRegistry::names() {
  std::vector<std::string> out;
  for (const auto& [n, f] : factories()) out.push_back(n);
  return out;
}

}  // namespace seaprop
