// What `seaprop submit` and `seaprop study` share: the run request's options
// (case, model, overrides, labels, priority, attempts) and their parsing.
#pragma once

#if defined(SEAPROP_WITH_CLIENT)

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "cli/remote_common.h"

namespace seaprop::cli {

struct RunRequestArgs {
  RemoteOptions remote;
  std::string which, model = "ad", name, sweep;
  std::string backend = "builtin", mesh;  // mesh: openfoam only ("" = the server's default, coarse)
  int ranks = 0;                          // openfoam: MPI ranks (0 = 1)
  std::vector<std::string> overrides, labels, models;
  int priority = 0, max_attempts = 0;
  bool watch = false, plain = false;
};

// Adds the case argument and --model, --backend, --mesh, --ranks, --set,
// --label, --priority, --max-attempts and the remote options.
void add_run_request_options(CLI::App& command, RunRequestArgs& args);

// The request's backend choice from --backend, --mesh and --ranks (the
// server checks them and names the field it refuses).
v1::BackendChoice backend_choice(const RunRequestArgs& args);

// "openfoam (mesh coarse, 2 ranks)", "builtin": a run's backend for people.
std::string backend_text(const v1::BackendChoice& backend);

// "ad" or "blade" (the names of engine/case/model_names.h) as the API's
// ModelKind; nullopt after printing the rule for `option` (exit code 2).
std::optional<v1::ModelKind> parse_model(const std::string& option, const std::string& name);

// key=value labels into `out`; false after printing the error (exit code 2).
bool parse_labels(const std::vector<std::string>& labels, google::protobuf::Map<std::string, std::string>* out);

}  // namespace seaprop::cli

#endif  // SEAPROP_WITH_CLIENT
