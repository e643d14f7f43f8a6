#include "worker/builtin_backend.h"

#include "engine/case/model_names.h"

namespace seaprop::worker {

Result<std::unique_ptr<EngineBackend>> BuiltinBackend::create(const std::string& model, const v1::CaseSpec& spec) {
  const std::optional<v1::ModelKind> kind = model_kind_from_name(model);
  if (!kind) return Status::invalid_argument(model_name_rule("model (builtin backend)", model));
  v1::CaseSpec effective = spec;
  effective.mutable_model()->set_kind(*kind);
  ASSIGN_OR_RETURN(auto sim, Simulation::create(effective));
  return std::unique_ptr<EngineBackend>(new BuiltinBackend(std::move(sim)));
}

}  // namespace seaprop::worker
