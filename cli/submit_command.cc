// seaprop submit / seaprop study: queue a run or a sweep of runs of a case.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/watch_follow.h"

namespace seaprop::cli {
namespace {

struct SubmitArgs {
  RemoteOptions remote;
  std::string which, model = "ad", name, sweep;
  std::vector<std::string> overrides, labels, models;
  int priority = 0, max_attempts = 0;
  bool watch = false, plain = false;
};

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

void add_common(CLI::App& command, SubmitArgs& args) {
  command.add_option("case", args.which, "case id or name")->required();
  command.add_option("--model", args.model, "ad (actuator disk) or blade (blade-resolved)");
  command.add_option("--set", args.overrides, "override field.path=value (repeatable), e.g. operation.speed_mps=1.6");
  command.add_option("--label", args.labels, "label key=value (repeatable)");
  command.add_option("--priority", args.priority, "-1000..1000, higher runs first");
  command.add_option("--max-attempts", args.max_attempts, "attempts before FAILED (0 = server default)");
  add_remote_options(command, args.remote);
}

void submit(SubmitArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::SubmitRunRequest request;
  request.set_case_id(resolve_case_id(*client, args.which));
  if (request.case_id() == 0) return;
  request.set_model(args.model);
  for (const auto& o : args.overrides) request.add_overrides(o);
  if (!parse_labels(args.labels, request.mutable_labels())) return;
  request.set_priority(args.priority);
  request.set_max_attempts(args.max_attempts);
  v1::Run run;
  if (auto status = client->submit_run(request, &run); !status.ok()) return report_failure("submit", status, true);
  if (args.remote.json) std::cout << to_json(run) << "\n";
  else std::cout << run.id() << "\n";
  std::cerr << "run " << run.id() << " queued (case " << run.case_id() << " revision " << run.case_revision() << ", "
            << run.model() << ")\n";
  if (args.watch) follow_run(*client, run.id(), {0, args.plain});
}

void study(SubmitArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::SubmitStudyRequest request;
  request.set_case_id(resolve_case_id(*client, args.which));
  if (request.case_id() == 0) return;
  request.set_name(args.name);
  request.set_model(args.model);
  for (const auto& o : args.overrides) request.add_overrides(o);
  if (!parse_labels(args.labels, request.mutable_labels())) return;
  request.set_priority(args.priority);
  request.set_max_attempts(args.max_attempts);
  if (!args.models.empty()) {
    for (const auto& m : args.models) request.mutable_models()->add_models(m);
  } else {
    const auto eq = args.sweep.find('=');
    if (eq == std::string::npos) {
      std::cerr << "seaprop study: --sweep: must be field.path=v1,v2,..., got \"" << args.sweep << "\"\n";
      return set_exit_code(kExitUsage);
    }
    request.mutable_field()->set_field_path(args.sweep.substr(0, eq));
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
  std::cout << "study " << response.study().id() << "\n";
  for (int i = 0; i < response.runs_size(); ++i)
    std::cout << response.runs(i).id() << "\t" << response.study().values(i) << "\n";
}

void add_submit_commands(CLI::App& app) {
  auto args = std::make_shared<SubmitArgs>();
  auto* submit_cmd = app.add_subcommand("submit", "queue a run of a case on the server (prints the run id)");
  add_common(*submit_cmd, *args);
  submit_cmd->add_flag("--watch", args->watch, "then watch it live to the end");
  submit_cmd->add_flag("--plain", args->plain, "with --watch: line output even on a terminal");
  submit_cmd->callback([args] { submit(*args); });

  auto study_args = std::make_shared<SubmitArgs>();
  auto* study_cmd = app.add_subcommand("study", "queue one run per swept value (or model) and a study grouping them");
  add_common(*study_cmd, *study_args);
  study_cmd->add_option("--name", study_args->name, "study name");
  auto* sweep = study_cmd->add_option("--sweep", study_args->sweep,
                                      "field.path=v1,v2,... e.g. environment.regular.wavelength_over_lpp=0.187,0.303,0.451");
  auto* models = study_cmd->add_option("--models", study_args->models, "sweep over models instead, e.g. ad,blade")
                     ->delimiter(',');
  sweep->excludes(models);
  study_cmd->callback([study_args] {
    if (study_args->sweep.empty() && study_args->models.empty()) {
      std::cerr << "seaprop study: give --sweep field=v1,v2,... or --models m1,m2\n";
      return set_exit_code(kExitUsage);
    }
    study(*study_args);
  });
}

const bool registered = CommandRegistry::add("submit", add_submit_commands);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
