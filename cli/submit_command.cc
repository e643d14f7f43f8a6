// seaprop submit: queue a run of a case.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/run_tables.h"
#include "cli/run_request_options.h"
#include "cli/watch_follow.h"

namespace seaprop::cli {
namespace {

void submit(RunRequestArgs& args) {
  const auto model = parse_model("--model", args.model);
  if (!model) return;
  auto client = connect(args.remote);
  if (!client) return;
  v1::SubmitRunRequest request;
  request.set_case_id(resolve_case_id(*client, args.which));
  if (request.case_id() == 0) return;
  request.set_model(*model);
  for (const auto& o : args.overrides) request.add_overrides(o);
  if (!parse_labels(args.labels, request.mutable_labels())) return;
  request.set_priority(args.priority);
  request.set_max_attempts(args.max_attempts);
  *request.mutable_backend() = backend_choice(args);
  v1::Run run;
  if (auto status = client->submit_run(request, &run); !status.ok()) return report_failure("submit", status, true);
  if (args.remote.json) std::cout << to_json(run) << "\n";
  else std::cout << run.id() << "\n";
  std::cerr << "run " << run.id() << " queued (" << case_label(run) << ", " << run.model() << ", "
            << backend_text(run.backend()) << ")\n";
  if (!run.waiting_for().empty()) std::cerr << "waiting for " << run.waiting_for() << "\n";
  if (args.watch) follow_run(*client, run.id(), {0, args.plain});
}

void add_submit_command(CLI::App& app) {
  auto args = std::make_shared<RunRequestArgs>();
  auto* submit_cmd = app.add_subcommand("submit", "queue a run of a case on the server (prints the run id)");
  add_run_request_options(*submit_cmd, *args);
  submit_cmd->add_flag("--watch", args->watch, "then watch it live to the end");
  submit_cmd->add_flag("--plain", args->plain, "with --watch: line output even on a terminal");
  set_examples(*submit_cmd, {"seaprop submit dtc-waves-case3 --watch",
                             "seaprop submit dtc-propeller-open-water --backend openfoam --mesh coarse --ranks 2"});
  submit_cmd->callback([args] { submit(*args); });
}

const bool registered = CommandRegistry::add("submit", add_submit_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
