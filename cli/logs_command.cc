// seaprop logs: the solver log of a run's attempt (openfoam runs), as the
// worker ships it; --follow keeps printing until the run is final.
#if defined(SEAPROP_WITH_CLIENT)
#include <chrono>
#include <iostream>
#include <thread>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"

namespace seaprop::cli {
namespace {

struct LogsArgs {
  RemoteOptions remote;
  std::int64_t run_id = 0;
  int attempt = 0;
  int tail_lines = 0;
  bool follow = false;
};

bool is_final(v1::RunState state) {
  return state == v1::SUCCEEDED || state == v1::FAILED || state == v1::CANCELLED;
}

// The last `lines` lines of `text` (all of it when it has fewer).
std::string last_lines(const std::string& text, int lines) {
  std::size_t start = text.size();
  if (start > 0 && text[start - 1] == '\n') --start;  // the final newline ends the last line
  for (int n = 0; n < lines; ++n) {
    const std::size_t newline = start == 0 ? std::string::npos : text.rfind('\n', start - 1);
    if (newline == std::string::npos) return text;
    start = newline;
  }
  return text.substr(start + 1);
}

void print_logs(LogsArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::GetLogRequest request;
  request.set_run_id(args.run_id);
  request.set_attempt(args.attempt);
  v1::GetLogResponse log;
  if (auto status = client->get_log(request, &log); !status.ok()) return report_failure("logs", status);
  if (log.attempt() == 0 && !args.follow) {
    std::cerr << "seaprop logs: run " << args.run_id << " has no solver log (yet): only openfoam runs have one\n";
    return;
  }
  if (log.offset() > 0 && args.tail_lines == 0)
    std::cerr << "seaprop logs: the first " << log.offset() << " bytes were dropped (the server keeps the last "
              << "limits.log_bytes of each attempt)\n";
  std::cout << (args.tail_lines > 0 ? last_lines(log.text(), args.tail_lines) : log.text()) << std::flush;
  // Follow: the same attempt from where the text ended, once a second.
  request.set_attempt(log.attempt());
  request.set_from_offset(log.next_offset());
  while (args.follow && !(is_final(log.state()) && log.next_offset() >= log.total_bytes())) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    if (auto status = client->get_log(request, &log); !status.ok()) return report_failure("logs", status);
    if (request.attempt() == 0 && log.attempt() > 0) request.set_attempt(log.attempt());
    std::cout << log.text() << std::flush;
    request.set_from_offset(log.next_offset());
  }
}

void add_logs_command(CLI::App& app) {
  auto args = std::make_shared<LogsArgs>();
  auto* logs = app.add_subcommand("logs", "the solver log of a run (openfoam runs; the server keeps the last 1 MiB)");
  logs->add_option("run", args->run_id, "run id")->required();
  logs->add_option("--attempt", args->attempt, "attempt (default: the latest with a log)");
  logs->add_option("--tail", args->tail_lines, "only the last N lines");
  logs->add_flag("-f,--follow", args->follow, "keep printing as the solver writes, until the run ends");
  add_remote_options(*logs, args->remote);
  set_examples(*logs, {"seaprop logs 17 --tail 50",
                       "seaprop logs 17 --follow"});
  logs->callback([args] { print_logs(*args); });
}

const bool registered = CommandRegistry::add("logs", add_logs_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
