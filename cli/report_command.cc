// `seaprop report`: the validation report of issue 5 (docs/validation/) from
// fresh in-process runs of every case in docs/validation/cases.md with both
// propeller models.
//
//   seaprop report                      # writes docs/validation/README.md + SVGs
//   seaprop report --out /tmp/v --check # exit 1 if a stated tolerance is exceeded
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/report_files.h"
#include "engine/report/validation_report.h"

namespace seaprop::cli {
namespace {

struct ReportArgs {
  std::string out_dir = "docs/validation";
  std::string examples_dir = "examples";
  int threads = 0;
  bool check = false;
  std::vector<std::string> openfoam_runs;
};

// First line of a shell command's output ("" when it fails).
std::string first_line_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  char buffer[256];
  std::string line = fgets(buffer, sizeof buffer, pipe.get()) ? buffer : "";
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

// The commit of the repository holding the examples, and whether the
// tracked sources that make the runs (engine, examples, proto) differ from it.
std::string describe_commit(const std::string& examples_dir) {
  const std::string git = "git -C '" + examples_dir + "' ";
  const std::string commit = first_line_of(git + "rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return "unknown (not a git checkout)";
  const bool modified =
      !first_line_of(git + "status --porcelain --untracked-files=no -- :/engine :/examples :/proto 2>/dev/null").empty();
  return commit + (modified ? " + uncommitted changes in engine/, examples/ or proto/" : "");
}

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

int run_report(const ReportArgs& args) {
  report::ReportOptions options;
  options.examples_dir = args.examples_dir;
  options.threads = args.threads;
  options.command = "seaprop report";
  if (args.out_dir != "docs/validation") options.command += " --out " + args.out_dir;
  if (args.examples_dir != "examples") options.command += " --examples " + args.examples_dir;
  if (args.check) options.command += " --check";
  for (const auto& dir : args.openfoam_runs) options.command += " --openfoam-run " + dir;
  options.openfoam_runs = args.openfoam_runs;
  options.commit = describe_commit(args.examples_dir);
  std::cerr << "seaprop report: running the validation cases...\n";
  auto r = report::build_validation_report(options);
  if (!r.is_ok()) {
    std::cerr << "seaprop report: " << r.status().message() << "\n";
    return r.status().code() == StatusCode::kInvalidArgument ? kExitInvalidCase : kExitFailure;
  }
  if (Status s = write_report_files(*r, args.out_dir); !s.is_ok()) {
    std::cerr << "seaprop report: " << s.message() << "\n";
    return kExitFailure;
  }
  std::fprintf(stderr, "  %-36s %9s %9s\n", "run", "wall, s", "CPU, s");
  for (std::size_t i = 0; i < r->run_times.size(); ++i)
    std::fprintf(stderr, "  %-36s %9.2f %9.2f\n", r->run_times[i].first.c_str(), r->run_times[i].second,
                 r->run_cpu_times[i]);
  int failed = 0, total = 0;
  for (const auto& c : r->tolerance_checks()) {
    ++total;
    if (c.passed) continue;
    ++failed;
    std::cerr << "FAIL " << c.section << ": " << c.quantity << " (" << report::model_label(c.model) << ") = " << c.value
              << ", reference " << c.reference << "\n";
  }
  std::cerr << "wrote " << args.out_dir << "/README.md and " << r->figures.size() << " SVG figures; " << r->runs
            << " runs in " << format_seconds(r->run_seconds) << " s wall on " << r->threads << " thread(s), "
            << format_seconds(r->run_thread_cpu_seconds) << " s CPU; " << (total - failed) << " of " << total
            << " toleranced checks pass\n";
  return args.check && failed > 0 ? kExitFailure : kExitOk;
}

const bool registered = CommandRegistry::add("report", [](CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Validation report: run every thesis case with both propeller models and "
                                           "write Markdown + SVG (docs/validation/)");
  cmd->add_option("--out", args->out_dir, "output directory")->capture_default_str();
  cmd->add_option("--examples", args->examples_dir, "directory of the example case files")->capture_default_str();
  cmd->add_option("--threads", args->threads, "parallel runs (default: the number of cores)");
  cmd->add_flag("--check", args->check, "exit 1 when a tolerance stated in the report is exceeded");
  cmd->add_option("--openfoam-run", args->openfoam_runs,
                  "an openfoam PROPELLER_BELOW_WAVES run directory (seaprop run --backend openfoam --out DIR): "
                  "its table against the built-in engine becomes a section (repeatable)");
  set_examples(*cmd, {"seaprop report --out /tmp/report --check",
                      "seaprop report"});
  cmd->callback([args] { set_exit_code(run_report(*args)); });
});

}  // namespace
}  // namespace seaprop::cli
