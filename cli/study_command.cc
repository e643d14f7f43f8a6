// seaprop study: queue one run per swept value (or model), grouped as a study.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/run_request_options.h"
#include "cli/run_tables.h"

namespace seaprop::cli {
namespace {

void study(RunRequestArgs& args) {
  const auto model = parse_model("--model", args.model);
  if (!model) return;
  std::vector<v1::ModelKind> models;
  for (const auto& name : args.models) {
    const auto swept = parse_model("--models", name);
    if (!swept) return;
    models.push_back(*swept);
  }
  auto client = connect(args.remote);
  if (!client) return;
  v1::SubmitStudyRequest request;
  request.set_case_id(resolve_case_id(*client, args.which));
  if (request.case_id() == 0) return;
  request.set_name(args.name);
  request.set_model(*model);
  for (const auto& o : args.overrides) request.add_overrides(o);
  if (!parse_labels(args.labels, request.mutable_labels())) return;
  request.set_priority(args.priority);
  request.set_max_attempts(args.max_attempts);
  *request.mutable_backend() = backend_choice(args);
  if (!models.empty()) {
    for (const auto m : models) request.mutable_models()->add_models(m);
  } else {
    const auto eq = args.sweep.find('=');
    if (eq == std::string::npos) {
      std::cerr << "seaprop study: --sweep: must be field.path=v1,v2,..., got \"" << args.sweep << "\"\n";
      return set_exit_code(kExitUsage);
    }
    // "mesh": the openfoam backend's mesh preset, the API's backend.mesh.
    const std::string path = args.sweep.substr(0, eq);
    request.mutable_field()->set_field_path(path == "mesh" ? "backend.mesh" : path);
    std::string values = args.sweep.substr(eq + 1);
    for (std::size_t start = 0; start <= values.size();) {
      const auto comma = std::min(values.find(',', start), values.size());
      request.mutable_field()->add_values(values.substr(start, comma - start));
      start = comma + 1;
    }
  }
  v1::SubmitStudyResponse response;
  if (auto status = client->submit_study(request, &response); !status.ok())
    return report_failure("study", status, true);
  if (args.remote.json) return void(std::cout << to_json(response) << "\n");
  // "study N", then one line per run starting with its id (scripts read both).
  std::cout << "study " << response.study().id() << "\n";
  for (int i = 0; i < response.runs_size(); ++i)
    std::cout << response.runs(i).id() << "\t" << response.study().values(i) << "\t" << case_label(response.runs(i))
              << "\t" << state_name(response.runs(i).state()) << "\n";
}

void add_study_command(CLI::App& app) {
  auto args = std::make_shared<RunRequestArgs>();
  auto* study_cmd = app.add_subcommand("study", "queue one run per swept value (or model) and a study grouping them");
  add_run_request_options(*study_cmd, *args);
  study_cmd->add_option("--name", args->name, "study name");
  auto* sweep = study_cmd->add_option("--sweep", args->sweep,
                                      "field.path=v1,v2,... e.g. environment.regular.wavelength_over_lpp=0.187,0.303,0.451; "
                                      "with --backend openfoam also mesh=coarse,medium,fine (a refinement study: GCI in compare --study)");
  auto* models = study_cmd->add_option("--models", args->models, "sweep over models instead, e.g. ad,blade")
                     ->delimiter(',');
  sweep->excludes(models);
  set_examples(*study_cmd, {"seaprop study dtc-waves-case3 --sweep environment.regular.wavelength_over_lpp=0.187,0.303,0.451",
                            "seaprop study dtc-waves-case3 --models ad,blade"});
  study_cmd->callback([args] {
    if (args->sweep.empty() && args->models.empty()) {
      std::cerr << "seaprop study: give --sweep field=v1,v2,... or --models m1,m2\n";
      return set_exit_code(kExitUsage);
    }
    study(*args);
  });
}

const bool registered = CommandRegistry::add("study", add_study_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
