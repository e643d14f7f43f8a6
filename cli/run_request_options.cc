#if defined(SEAPROP_WITH_CLIENT)
#include "cli/run_request_options.h"

#include <iostream>

#include "cli/command_registry.h"
#include "engine/case/model_names.h"

namespace seaprop::cli {

std::optional<v1::ModelKind> parse_model(const std::string& option, const std::string& name) {
  const std::optional<v1::ModelKind> kind = model_kind_from_name(name);
  if (!kind) {
    std::cerr << "seaprop: " << model_name_rule(option, name) << "\n";
    set_exit_code(kExitUsage);
  }
  return kind;
}

bool parse_labels(const std::vector<std::string>& labels, google::protobuf::Map<std::string, std::string>* out) {
  for (const auto& label : labels) {
    const auto eq = label.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "seaprop: --label: must be key=value, got \"" << label << "\"\n";
      set_exit_code(kExitUsage);
      return false;
    }
    (*out)[label.substr(0, eq)] = label.substr(eq + 1);
  }
  return true;
}

void add_run_request_options(CLI::App& command, RunRequestArgs& args) {
  command.add_option("case", args.which, "case id or name")->required();
  command.add_option("--model", args.model, "ad (actuator disk) or blade (blade-resolved)");
  command.add_option("--backend", args.backend, "builtin (the built-in engine) or openfoam (RANS on a worker with OpenFOAM)");
  command.add_option("--mesh", args.mesh, "openfoam: coarse (default), medium or fine");
  command.add_option("--ranks", args.ranks, "openfoam: MPI ranks the run needs (default 1)");
  command.add_option("--set", args.overrides, "override field.path=value (repeatable), e.g. operation.speed_mps=1.6");
  command.add_option("--label", args.labels, "label key=value (repeatable)");
  command.add_option("--priority", args.priority, "-1000..1000, higher runs first");
  command.add_option("--max-attempts", args.max_attempts, "attempts before FAILED (0 = server default)");
  add_remote_options(command, args.remote);
}

v1::BackendChoice backend_choice(const RunRequestArgs& args) {
  v1::BackendChoice choice;
  choice.set_name(args.backend);
  choice.set_mesh(args.mesh);
  choice.set_ranks(args.ranks);
  return choice;
}

std::string backend_text(const v1::BackendChoice& backend) {
  const std::string name = backend.name().empty() ? "builtin" : backend.name();
  if (name == "builtin") return name;
  return name + " (mesh " + backend.mesh() + ", " + std::to_string(backend.ranks()) +
         (backend.ranks() == 1 ? " rank)" : " ranks)");
}

}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
