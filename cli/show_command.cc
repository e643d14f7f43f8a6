// seaprop show: a run, its labels and overrides, and its summary table.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/run_tables.h"
#include "cli/summary_table.h"

namespace seaprop::cli {
namespace {

struct ShowArgs {
  RemoteOptions remote;
  std::int64_t run_id = 0;
};

void show_run(ShowArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::Run run;
  if (auto status = client->get_run(args.run_id, &run); !status.ok()) return report_failure("show", status);
  v1::GetSummaryResponse summary;
  if (run.has_summary())
    if (auto status = client->get_summary(args.run_id, &summary); !status.ok()) return report_failure("show", status);
  if (args.remote.json) {
    std::cout << "{\"run\":" << to_json(run)
              << ",\"summary\":" << (summary.summary_json().empty() ? "null" : summary.summary_json()) << "}\n";
    return;
  }
  print_run_line(run);
  if (!run.error().empty()) std::cout << "error: " << run.error() << "\n";
  if (!run.engine_version().empty()) std::cout << "engine " << run.engine_version() << "\n";
  for (const auto& [key, value] : run.labels()) std::cout << "label " << key << "=" << value << "\n";
  for (const auto& o : run.overrides()) std::cout << "override " << o << "\n";
  // The same table `seaprop run` prints; `--json` gives the raw summary.
  if (!summary.summary_json().empty()) std::cout << "\n" << render_summary_table(summary.summary_json());
}

void add_show_command(CLI::App& app) {
  auto args = std::make_shared<ShowArgs>();
  auto* show = app.add_subcommand("show", "a run and its summary");
  show->add_option("run", args->run_id, "run id")->required();
  add_remote_options(*show, args->remote);
  set_examples(*show, {"seaprop show 17",
                       "seaprop show 17 --json"});
  show->callback([args] { show_run(*args); });
}

const bool registered = CommandRegistry::add("show", add_show_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
