#include "worker/builtin_backend.h"

namespace seaprop::worker {

Result<std::unique_ptr<EngineBackend>> BuiltinBackend::create(const std::string& model, const v1::CaseSpec& spec) {
  v1::CaseSpec effective = spec;
  if (model == "ad") effective.mutable_model()->set_kind(v1::ACTUATOR_DISK);
  else if (model == "blade") effective.mutable_model()->set_kind(v1::BLADE_RESOLVED);
  else return Status::invalid_argument("model: builtin backend runs \"ad\" or \"blade\", got \"" + model + "\"");
  auto sim = Simulation::create(effective);
  if (!sim.is_ok()) return sim.status();
  return std::unique_ptr<EngineBackend>(new BuiltinBackend(std::move(sim).value()));
}

}  // namespace seaprop::worker
