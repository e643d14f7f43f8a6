#include "server/service/run_submission.h"

#include "engine/case/case_overrides.h"
#include "engine/case/case_validation.h"
#include "engine/case/model_names.h"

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
