#if defined(SEAPROP_WITH_CLIENT)
#include "cli/watch_follow.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/run_request_options.h"
#include "cli/run_tables.h"
#include "cli/watch_view.h"
#include "client/grpc_channel.h"

namespace seaprop::cli {
namespace {

double wall_now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

WatchViewOptions view_options(bool terminal) {
  WatchViewOptions options;
  const char* no_color = std::getenv("NO_COLOR");
  options.color = terminal && (no_color == nullptr || *no_color == '\0');
  const char* lang = std::getenv("LC_ALL");
  if (lang == nullptr || *lang == '\0') lang = std::getenv("LANG");
  options.unicode = lang != nullptr && (std::strstr(lang, "UTF-8") || std::strstr(lang, "utf8"));
  winsize size{};
  if (terminal && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 20) options.width = size.ws_col;
  return options;
}

// The revision the run executes (empty when it cannot be read).
v1::Case run_case(client::SeapropClient& client, const v1::Run& run) {
  v1::GetCaseRequest request;
  request.set_case_id(run.case_id());
  request.set_revision(run.case_revision());
  v1::Case found;
  if (!client.get_case(request, &found).ok()) found.Clear();
  return found;
}

// Simulated duration of the run: the case revision's, or a numerics.duration_s override.
double run_duration_s(const v1::Case& case_revision, const v1::Run& run) {
  for (const auto& o : run.overrides())
    if (o.starts_with("numerics.duration_s=")) return std::atof(o.c_str() + std::strlen("numerics.duration_s="));
  return case_revision.spec().numerics().duration_s();
}

// "dtc-waves-case3 r2" (the view prefixes "case "): the run's case name,
// else (a server without Run.case_name) the revision read with GetCase.
std::string watched_case_label(const v1::Case& case_revision, v1::Run run) {
  if (run.case_name().empty()) run.set_case_name(case_revision.name());
  return seaprop::cli::case_label(run);
}

}  // namespace

void follow_run(client::SeapropClient& client, std::int64_t run_id, const FollowOptions& options) {
  const bool terminal = !options.force_plain && isatty(STDOUT_FILENO);
  WatchView view(view_options(terminal));
  double last_draw = 0;
  auto draw = [&](bool force) {
    const double now = wall_now_s();
    if (!force && now - last_draw < (terminal ? 0.1 : 1.0)) return;
    last_draw = now;
    if (terminal) std::cout << "\033[H\033[J" << view.render_frame(now) << std::flush;
    else std::cout << view.plain_line(now) << std::flush;
  };
  client::WatchHandler handler;
  bool have_header = false;
  handler.on_header = [&](const v1::Run& run) {
    if (!have_header) {
      const v1::Case case_revision = run_case(client, run);
      view.set_run(run.id(), watched_case_label(case_revision, run),
                   run.model() + (run.backend().name().empty() || run.backend().name() == "builtin"
                                      ? ""
                                      : " on " + backend_text(run.backend())));
      view.set_duration(run_duration_s(case_revision, run));
      if (run.stored_steps() > 0) view.set_history_end(run.last_time_s());
      std::vector<std::string> names, units;
      for (const auto& channel : run.channels()) {
        names.push_back(channel.name());
        units.push_back(channel.unit());
      }
      view.set_channels(names, units);
      have_header = true;
    }
    view.set_state(state_name(run.state()), run.attempt());
    draw(true);
    return true;
  };
  handler.on_samples = [&](const v1::SampleBatch& batch) {
    view.set_state("RUNNING", std::max(1, batch.attempt()));
    view.add_samples(batch.first_step(), {batch.times_s().begin(), batch.times_s().end()},
                     {batch.values().begin(), batch.values().end()}, wall_now_s());
    draw(false);
    return true;
  };
  handler.on_event = [&](const v1::RunEvent& event) {
    if (!terminal) std::cout << "event=" << event.kind() << " attempt=" << event.attempt() << " message=\""
                             << event.message() << "\"\n" << std::flush;
    return true;
  };
  handler.on_reconnect = [&](std::int64_t from_step, const grpc::Status& why) {
    std::cerr << "seaprop watch: connection lost (" << client::describe(why) << "), resuming from step " << from_step
              << "\n";
  };
  v1::Run final_run;
  const grpc::Status status = client.watch_run(run_id, options.from_step, handler, &final_run);
  if (!status.ok()) return report_failure("watch " + std::to_string(run_id), status);
  view.set_state(state_name(final_run.state()), final_run.attempt(), final_run.error());
  draw(true);
  std::cerr << "run " << run_id << " " << state_name(final_run.state())
            << (final_run.error().empty() ? "" : ": " + final_run.error()) << "\n";
  set_exit_code(final_run.state() == v1::SUCCEEDED ? kExitOk : kExitFailure);
}

}  // namespace seaprop::cli
#endif
