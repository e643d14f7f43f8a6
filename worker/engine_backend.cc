#include "worker/engine_backend.h"

#include <algorithm>
#include <mutex>

namespace seaprop::worker {
namespace {

struct Registry {
  std::mutex mutex;
  std::vector<EngineBackendRegistry::Entry> entries;
};

Registry& registry() {
  static Registry instance;
  return instance;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

bool EngineBackendRegistry::add(Entry entry) {
  std::lock_guard lock(registry().mutex);
  for (const auto& existing : registry().entries)
    if (existing.name == entry.name) return false;
  registry().entries.push_back(std::move(entry));
  return true;
}

Result<std::unique_ptr<EngineBackend>> EngineBackendRegistry::create_for_model(const std::string& model,
                                                                               const v1::CaseSpec& spec) {
  Factory factory;
  {
    std::lock_guard lock(registry().mutex);
    for (const auto& entry : registry().entries) {
      if (std::find(entry.models.begin(), entry.models.end(), model) != entry.models.end()) {
        factory = entry.factory;
        break;
      }
    }
  }
  if (!factory)
    return Status::not_found("model: no engine backend runs \"" + model + "\" (known: " + join(models()) + ")");
  return factory(model, spec);
}

std::vector<std::string> EngineBackendRegistry::models() {
  std::vector<std::string> out;
  for (const auto& entry : entries()) out.insert(out.end(), entry.models.begin(), entry.models.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<EngineBackendRegistry::Entry> EngineBackendRegistry::entries() {
  std::lock_guard lock(registry().mutex);
  return registry().entries;
}

}  // namespace seaprop::worker
