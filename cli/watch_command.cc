// seaprop watch / seaprop cancel.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/watch_follow.h"

namespace seaprop::cli {
namespace {

struct WatchArgs {
  RemoteOptions remote;
  std::int64_t run_id = 0;
  FollowOptions follow;
};

void add_watch_commands(CLI::App& app) {
  auto args = std::make_shared<WatchArgs>();
  auto* watch = app.add_subcommand("watch", "follow a run live: state, progress, ETA, latest values, charts");
  watch->add_option("run", args->run_id, "run id")->required();
  watch->add_option("--from-step", args->follow.from_step, "first step to show (default 0)");
  watch->add_flag("--plain", args->follow.force_plain, "line output even on a terminal");
  add_remote_options(*watch, args->remote, false);
  watch->callback([args] {
    if (auto client = connect(args->remote)) follow_run(*client, args->run_id, args->follow);
  });

  auto cancel_args = std::make_shared<WatchArgs>();
  auto* cancel = app.add_subcommand("cancel", "cancel a run (queued: at once; running: its worker stops within 1 s)");
  cancel->add_option("run", cancel_args->run_id, "run id")->required();
  add_remote_options(*cancel, cancel_args->remote);
  cancel->callback([cancel_args] {
    auto client = connect(cancel_args->remote);
    if (!client) return;
    v1::Run run;
    if (auto status = client->cancel_run(cancel_args->run_id, &run); !status.ok())
      return report_failure("cancel", status);
    if (cancel_args->remote.json) std::cout << to_json(run) << "\n";
    else std::cout << run.id() << "\t" << state_name(run.state()) << (run.cancel_requested() ? "\tcancel requested" : "")
                   << "\n";
  });
}

const bool registered = CommandRegistry::add("watch", add_watch_commands);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
