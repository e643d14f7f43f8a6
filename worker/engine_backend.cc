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

void EngineBackendRegistry::set(Entry entry) {
  std::lock_guard lock(registry().mutex);
  for (auto& existing : registry().entries)
    if (existing.name == entry.name) {
      existing = std::move(entry);
      return;
    }
  registry().entries.push_back(std::move(entry));
}

Result<std::unique_ptr<EngineBackend>> EngineBackendRegistry::create(const BackendJob& job) {
  Factory factory, stand_in;
  std::string known;
  {
    std::lock_guard lock(registry().mutex);
    for (const auto& entry : registry().entries) {
      known += (known.empty() ? "" : "; ") + entry.name + " (" + join(entry.models) + ")";
      if (std::find(entry.models.begin(), entry.models.end(), job.model) == entry.models.end()) continue;
      if (entry.name == job.backend && !factory) factory = entry.factory;
      if (!stand_in) stand_in = entry.factory;
    }
  }
  if (!factory && job.backend == "builtin") factory = stand_in;
  if (!factory)
    return Status::not_found("backend: this worker has no backend \"" + job.backend + "\" running model \"" +
                             job.model + "\" (it has: " + known + ")");
  return factory(job);
}

Result<std::unique_ptr<EngineBackend>> EngineBackendRegistry::create_for_model(const std::string& model,
                                                                               const v1::CaseSpec& spec) {
  BackendJob job;
  job.model = model;
  job.spec = spec;
  return create(job);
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
