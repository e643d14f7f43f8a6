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

// A study's field sweep over this path sets each run's backend mesh preset
// (coarse, medium, fine) instead of a case field.
inline constexpr const char* kMeshSweepField = "backend.mesh";

// The name a run's record carries and the workers are offered: "ad" for
// MODEL_KIND_ACTUATOR_DISK (and UNSPECIFIED), "blade" for BLADE_RESOLVED.
std::string run_model_name(v1::ModelKind model);

// The resolved, validated spec (serialized) for a revision and overrides.
Result<std::string> resolve_spec(const std::string& revision_spec, v1::ModelKind model,
                                 const std::vector<std::string>& overrides);

// resolve_spec, then resolve_backend on the resolved spec, into `run`
// (resolved_spec, backend).
Status resolve_run(const std::string& revision_spec, v1::ModelKind model, const v1::BackendChoice& choice,
                   NewRun& run);

// The run's backend from a submission's choice: name "" = "builtin"; the
// built-in engine takes no mesh and one rank; openfoam takes a mesh preset
// (default coarse), 1..kMaxOpenFoamRanks ranks (0 = 1), the actuator disk
// only, and a case whose openfoam.domain is set. INVALID_ARGUMENT names the
// field (`field` is its prefix, e.g. "backend") and the rule.
Result<RunBackend> resolve_backend(const v1::BackendChoice& choice, v1::ModelKind model, const v1::CaseSpec& spec,
                                   const std::string& field = "backend");

// Checks labels, overrides, priority and attempts against the limits.
Status check_run_options(const google::protobuf::Map<std::string, std::string>& labels,
                         const google::protobuf::RepeatedPtrField<std::string>& overrides, int priority,
                         int max_attempts, const Limits& limits);

}  // namespace seaprop::server
