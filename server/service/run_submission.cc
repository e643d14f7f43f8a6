#include "server/service/run_submission.h"

#include "engine/case/case_overrides.h"
#include "engine/case/case_validation.h"
#include "engine/case/model_names.h"
#include "engine/openfoam/openfoam_case_plan.h"

namespace seaprop::server {

Status check_model(v1::ModelKind model, const std::string& field) {
  if (v1::ModelKind_IsValid(model)) return Status::ok();
  return Status::invalid_argument(field + ": must be MODEL_KIND_ACTUATOR_DISK or MODEL_KIND_BLADE_RESOLVED, got " +
                                  std::to_string(static_cast<int>(model)));
}

std::string run_model_name(v1::ModelKind model) { return std::string(model_name(model)); }

Result<std::string> resolve_spec(const std::string& revision_spec, v1::ModelKind model,
                                 const std::vector<std::string>& overrides) {
  RETURN_IF_ERROR(check_model(model));
  v1::CaseSpec spec;
  if (!spec.ParseFromString(revision_spec)) return Status::data_loss("stored case revision does not parse");
  for (const std::string& o : overrides) {
    Status s = apply_override(&spec, o);
    if (!s.is_ok()) return Status::invalid_argument("overrides: " + s.message());
  }
  spec.mutable_model()->set_kind(model == v1::MODEL_KIND_UNSPECIFIED ? v1::MODEL_KIND_ACTUATOR_DISK : model);
  std::vector<FieldError> errors = validate_case(spec);
  if (!errors.empty()) return Status::invalid_argument(join_errors(errors));
  return spec.SerializeAsString();
}

Result<RunBackend> resolve_backend(const v1::BackendChoice& choice, v1::ModelKind model, const v1::CaseSpec& spec,
                                   const std::string& field) {
  RunBackend backend{choice.name().empty() ? "builtin" : choice.name(), choice.mesh(), std::max(1, choice.ranks())};
  if (choice.ranks() < 0)
    return Status::invalid_argument(field + ".ranks: must be >= 0 (0 = 1), got " + std::to_string(choice.ranks()));
  if (backend.name == "builtin") {
    if (!choice.mesh().empty())
      return Status::invalid_argument(field + ".mesh: the builtin backend has no mesh; set it only with backend openfoam");
    if (choice.ranks() > 1)
      return Status::invalid_argument(field + ".ranks: the builtin backend runs on one rank, got " +
                                      std::to_string(choice.ranks()));
    return backend;
  }
  if (backend.name != "openfoam")
    return Status::invalid_argument(field + ".name: must be builtin or openfoam, got '" + choice.name() + "'");
  if (backend.mesh.empty()) backend.mesh = "coarse";
  if (!parse_mesh_preset(backend.mesh).is_ok())
    return Status::invalid_argument(field + ".mesh: must be coarse, medium or fine, got '" + backend.mesh + "'");
  if (backend.ranks > kMaxOpenFoamRanks)
    return Status::invalid_argument(field + ".ranks: must be 1.." + std::to_string(kMaxOpenFoamRanks) + ", got " +
                                    std::to_string(choice.ranks()));
  if (model == v1::MODEL_KIND_BLADE_RESOLVED)
    return Status::invalid_argument(field + ".name: the openfoam backend runs the actuator disk only "
                                    "(model MODEL_KIND_ACTUATOR_DISK), not the blade-resolved model");
  if (spec.openfoam().domain() == v1::OPENFOAM_DOMAIN_UNSPECIFIED)
    return Status::invalid_argument("openfoam.domain: required by the openfoam backend (PROPELLER_OPEN_WATER, "
                                    "WAVE_TANK or PROPELLER_BELOW_WAVES; docs/openfoam_backend.md)");
  return backend;
}

Status resolve_run(const std::string& revision_spec, v1::ModelKind model, const v1::BackendChoice& choice,
                   NewRun& run) {
  ASSIGN_OR_RETURN(run.resolved_spec, resolve_spec(revision_spec, model, run.overrides));
  v1::CaseSpec spec;
  spec.ParseFromString(run.resolved_spec);
  ASSIGN_OR_RETURN(run.backend, resolve_backend(choice, model, spec));
  return Status::ok();
}

Status check_run_options(const google::protobuf::Map<std::string, std::string>& labels,
                         const google::protobuf::RepeatedPtrField<std::string>& overrides, int priority,
                         int max_attempts, const Limits& limits) {
  if (static_cast<int>(labels.size()) > limits.labels) {
    return Status::resource_exhausted("limits.labels: " + std::to_string(labels.size()) + " labels, limit " +
                                      std::to_string(limits.labels));
  }
  for (const auto& [k, v] : labels) {
    const bool key_ok = !k.empty() && k.size() <= 64 && k.find_first_not_of(
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") == std::string::npos;
    if (!key_ok) return Status::invalid_argument("labels: key must match [A-Za-z0-9_.-]{1,64}, got '" + k + "'");
    if (v.size() > 256) return Status::invalid_argument("labels." + k + ": value must be <= 256 characters");
  }
  if (overrides.size() > limits.overrides) {
    return Status::resource_exhausted("limits.overrides: " + std::to_string(overrides.size()) + " overrides, limit " +
                                      std::to_string(limits.overrides));
  }
  for (const auto& o : overrides) {
    if (o.size() > 1024) return Status::invalid_argument("overrides: each must be <= 1024 characters");
  }
  if (priority < -1000 || priority > 1000) {
    return Status::invalid_argument("priority: must be -1000..1000, got " + std::to_string(priority));
  }
  if (max_attempts < 0 || max_attempts > 20) {
    return Status::invalid_argument("max_attempts: must be 0..20, got " + std::to_string(max_attempts));
  }
  return Status::ok();
}

}  // namespace seaprop::server
