// seaprop runs: list the run history with filters.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/run_tables.h"

namespace seaprop::cli {
namespace {

struct RunsArgs {
  RemoteOptions remote;
  std::string which, state, model;
  std::vector<std::string> labels;
  std::int64_t study_id = 0;
  int limit = 50;
};

void list_runs(RunsArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::ListRunsRequest request;
  if (!args.which.empty()) {
    request.set_case_id(resolve_case_id(*client, args.which));
    if (request.case_id() == 0) return;
  }
  if (!args.state.empty()) {
    const auto state = parse_state(args.state);
    if (!state) {
      std::cerr << "seaprop runs: --state: must be queued|running|succeeded|failed|cancelled, got \"" << args.state
                << "\"\n";
      return set_exit_code(kExitUsage);
    }
    request.set_state(*state);
  }
  request.set_model(args.model);
  for (const auto& l : args.labels) request.add_labels(l);
  request.set_study_id(args.study_id);
  request.set_page_size(std::min(args.limit, 100));
  v1::ListRunsResponse all;
  while (all.runs_size() < args.limit) {
    v1::ListRunsResponse page;
    if (auto status = client->list_runs(request, &page); !status.ok()) return report_failure("runs", status);
    for (auto& r : *page.mutable_runs())
      if (all.runs_size() < args.limit) *all.add_runs() = std::move(r);
    if (page.next_page_token().empty()) break;
    request.set_page_token(page.next_page_token());
  }
  if (args.remote.json) return void(std::cout << to_json(all) << "\n");
  for (const auto& run : all.runs()) print_run_line(run);
}

void add_runs_command(CLI::App& app) {
  auto args = std::make_shared<RunsArgs>();
  auto* runs = app.add_subcommand("runs", "list runs, newest first, with filters");
  runs->add_option("--case", args->which, "case id or name");
  runs->add_option("--state", args->state, "queued|running|succeeded|failed|cancelled");
  runs->add_option("--model", args->model, "ad|blade");
  runs->add_option("--label", args->labels, "key=value (repeatable, all must match)");
  runs->add_option("--study", args->study_id, "study id");
  runs->add_option("--limit", args->limit, "at most this many");
  add_remote_options(*runs, args->remote);
  set_examples(*runs, {"seaprop runs --state succeeded --json",
                       "seaprop runs --case dtc-waves-case3 --limit 10"});
  runs->callback([args] { list_runs(*args); });
}

const bool registered = CommandRegistry::add("runs", add_runs_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
