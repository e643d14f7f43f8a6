// seaprop watch: follow a run live.
#if defined(SEAPROP_WITH_CLIENT)
#include "cli/command_help.h"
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

void add_watch_command(CLI::App& app) {
  auto args = std::make_shared<WatchArgs>();
  auto* watch = app.add_subcommand("watch", "follow a run live: state, progress, ETA, latest values, charts");
  watch->add_option("run", args->run_id, "run id")->required();
  watch->add_option("--from-step", args->follow.from_step, "first step to show (default 0)");
  watch->add_flag("--plain", args->follow.force_plain, "line output even on a terminal");
  add_remote_options(*watch, args->remote, false);
  set_examples(*watch, {"seaprop watch 17",
                        "seaprop watch 17 --plain --from-step 1000"});
  watch->callback([args] {
    if (auto client = connect(args->remote)) follow_run(*client, args->run_id, args->follow);
  });

}

const bool registered = CommandRegistry::add("watch", add_watch_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
