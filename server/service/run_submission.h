// Resolving a submission into stored runs: the case revision's spec with the
// overrides applied by the engine's apply_override(), model.kind set from
// the run's model, validated by validate_case(). Nothing is stored when any
// run of a submission is invalid.
#pragma once

#include "seaprop/v1/run_service.pb.h"
#include "server/config/server_config.h"
#include "server/storage/database.h"
#include "server/storage/records.h"

namespace seaprop::server {

// INVALID_ARGUMENT unless `model` is a ModelKind value this server knows
// (a newer client may send one it does not). `field` names the request field.
Status check_model(v1::ModelKind model, const std::string& field = "model");

// The name a run's record carries and the workers are offered: "ad" for
// MODEL_KIND_ACTUATOR_DISK (and UNSPECIFIED), "blade" for BLADE_RESOLVED.
std::string run_model_name(v1::ModelKind model);

// The resolved, validated spec (serialized) for a revision and overrides.
Result<std::string> resolve_spec(const std::string& revision_spec, v1::ModelKind model,
                                 const std::vector<std::string>& overrides);

// Checks labels, overrides, priority and attempts against the limits.
Status check_run_options(const google::protobuf::Map<std::string, std::string>& labels,
                         const google::protobuf::RepeatedPtrField<std::string>& overrides, int priority,
                         int max_attempts, const Limits& limits);

}  // namespace seaprop::server
