// seaprop cancel: cancel a queued or running run.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"

namespace seaprop::cli {
namespace {

struct CancelArgs {
  RemoteOptions remote;
  std::int64_t run_id = 0;
};

void add_cancel_command(CLI::App& app) {
  auto args = std::make_shared<CancelArgs>();
  auto* cancel = app.add_subcommand("cancel", "cancel a run (queued: at once; running: its worker stops within 1 s)");
  cancel->add_option("run", args->run_id, "run id")->required();
  add_remote_options(*cancel, args->remote);
  set_examples(*cancel, {"seaprop cancel 17"});
  cancel->callback([args] {
    auto client = connect(args->remote);
    if (!client) return;
    v1::Run run;
    if (auto status = client->cancel_run(args->run_id, &run); !status.ok())
      return report_failure("cancel", status);
    if (args->remote.json) std::cout << to_json(run) << "\n";
    else std::cout << run.id() << "\t" << state_name(run.state()) << (run.cancel_requested() ? "\tcancel requested" : "")
                   << "\n";
  });
}

const bool registered = CommandRegistry::add("cancel", add_cancel_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
