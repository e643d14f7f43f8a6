#include "cli/run_openfoam.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/case_input.h"
#include "cli/command_registry.h"
#include "cli/summary_table.h"
#include "engine/io/series_csv.h"
#include "engine/openfoam/openfoam_dictionaries.h"
#include "engine/openfoam/openfoam_runner.h"
#include "engine/openfoam/openfoam_summary.h"

namespace seaprop::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) { g_stop_requested = true; }

// SIGINT/SIGTERM stop the solver cleanly instead of killing seaprop alone;
// restored when the run ends. (Were seaprop killed anyway, the solver gets
// SIGTERM from the kernel: engine/openfoam/openfoam_runner.cc, spawn.)
class StopSignals {
 public:
  StopSignals() {
    g_stop_requested = false;
    previous_int_ = std::signal(SIGINT, request_stop);
    previous_term_ = std::signal(SIGTERM, request_stop);
    // A closed pipe on stdout/stderr (`| head`) must not kill seaprop mid-run.
    previous_pipe_ = std::signal(SIGPIPE, SIG_IGN);
  }
  ~StopSignals() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
    std::signal(SIGPIPE, previous_pipe_);
  }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
  void (*previous_pipe_)(int);
};

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return text;
}

// One status line: a carriage-return line on a terminal; otherwise a line per
// stage and per 10 % of the end time (for logs).
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const OpenFoamProgress& p) {
    if (quiet_) return;
    const int percent = p.end_time_s > 0 ? static_cast<int>(100.0 * p.time_s / p.end_time_s) : 0;
    char line[200];
    if (p.steps == 0)
      std::snprintf(line, sizeof line, "%s ...", p.stage.c_str());
    else
      std::snprintf(line, sizeof line, "%s  t = %.4g / %.4g s (%d %%)  step %lld  %.3g s/step  ETA %s  Co max %.3g",
                    p.stage.c_str(), p.time_s, p.end_time_s, percent, static_cast<long long>(p.steps),
                    p.seconds_per_step, clock_text(p.eta_s).c_str(), p.max_courant);
    if (tty_) {
      std::cerr << "\r\033[K" << line << std::flush;
    } else if (p.stage != stage_ || percent / 10 > decile_) {
      std::cerr << line << "\n";
      decile_ = percent / 10;
    }
    stage_ = p.stage;
  }
  void finish() {
    if (!quiet_ && tty_) std::cerr << "\r\033[K";
  }

 private:
  bool quiet_, tty_;
  std::string stage_;
  int decile_ = -1;
};

// DIR/openfoam: a fresh case directory. One this command wrote before
// (case.foam and Allrun in it) is replaced; anything else is left alone.
Status prepare_case_directory(const fs::path& directory) {
  std::error_code ec;
  if (fs::exists(directory, ec) && !fs::is_empty(directory, ec)) {
    if (!fs::exists(directory / "case.foam") || !fs::exists(directory / "Allrun"))
      return Status::failed_precondition(directory.string() +
                                         " exists and is not a case seaprop wrote; choose another --out");
    fs::remove_all(directory, ec);
    if (ec) return Status::internal("cannot remove the previous case " + directory.string() + ": " + ec.message());
  }
  return Status::ok();
}

Status write_outputs(const fs::path& out, const Series& series, const std::string& summary) {
  std::ofstream csv(out / "series.csv", std::ios::binary);
  write_series_csv_header(csv, series.channels);
  SampleBatch batch{series.channels.size(), {}, series.times_s, series.values};
  for (std::size_t i = 0; i < series.rows(); ++i) batch.steps.push_back(static_cast<std::int64_t>(i));
  write_series_csv_rows(csv, batch);
  std::ofstream(out / "summary.json") << summary << "\n";
  if (!csv) return Status::internal("cannot write " + (out / "series.csv").string());
  return Status::ok();
}

int exit_code_for(const Status& status) {
  switch (status.code()) {
    case StatusCode::kInvalidArgument: return kExitInvalidCase;
    case StatusCode::kUnavailable: return kExitBackendMissing;
    default: return kExitFailure;
  }
}

}  // namespace

int run_openfoam(const OpenFoamRunArguments& arguments) {
  v1::CaseSpec spec;
  if (!load_case_with_overrides("run", arguments.case_path, arguments.assignments, &spec)) return kExitInvalidCase;
  auto fail = [](const Status& status) {
    std::cerr << "seaprop run: " << status.message() << "\n";
    return exit_code_for(status);
  };
  SimulationOptions simulation_options;
  simulation_options.ship_response_context.case_directory = fs::path(arguments.case_path).parent_path();
  auto model = build_case_model(spec, simulation_options);
  if (!model.is_ok()) return fail(model.status());
  auto mesh = parse_mesh_preset(arguments.mesh);
  if (!mesh.is_ok()) return fail(mesh.status());
  auto plan = plan_openfoam_case(**model, {*mesh, arguments.ranks, default_openfoam_plugin_path()});
  if (!plan.is_ok()) return fail(plan.status());
  if (Status s = check_openfoam_installation(*plan); !s.is_ok()) return fail(s);

  const fs::path out(arguments.out_dir), case_dir = out / "openfoam";
  if (Status s = prepare_case_directory(case_dir); !s.is_ok()) return fail(s);
  if (Status s = write_case_files(case_dir, openfoam_case_files(*plan)); !s.is_ok()) return fail(s);
  if (!arguments.quiet)
    std::cerr << "openfoam case " << case_dir.string() << ": " << plan->cell_count() << " cells ("
              << mesh_preset_name(plan->mesh) << "), " << openfoam_solver(*plan) << " on " << plan->ranks
              << " rank(s), dt " << (plan->domain == OpenFoamDomainKind::kWaveTank ? "adjustable from " : "")
              << plan->time_step_s << " s to " << plan->end_time_s << " s\n";

  ProgressPrinter progress(arguments.quiet);
  StopSignals signals;
  OpenFoamRunner runner(case_dir, *plan);
  auto result = runner.run([&](const OpenFoamProgress& p) { progress(p); }, [] { return g_stop_requested.load(); });
  progress.finish();
  if (!result.is_ok()) return fail(result.status());
  if (result->outcome == OpenFoamOutcome::kStopped) {
    std::cerr << "seaprop run: stopped at t = " << (result->series.rows() ? result->series.times_s.back() : 0.0)
              << " s; the case and its logs are in " << case_dir.string() << "\n";
    return kExitInterrupted;
  }
  if (result->outcome == OpenFoamOutcome::kFailed) {
    std::cerr << "seaprop run: " << result->failure;
    return kExitSolverFailed;
  }
  auto summary = openfoam_summary_json(**model, *plan, *result);
  if (!summary.is_ok()) return fail(summary.status());
  if (Status s = write_outputs(out, result->series, *summary); !s.is_ok()) return fail(s);
  if (!arguments.quiet) std::cout << render_summary_table(*summary);
  std::cerr << "wrote " << (out / "summary.json").string() << " and " << (out / "series.csv").string()
            << "; the OpenFOAM case is " << case_dir.string() << " (ParaView: case.foam)\n";
  return kExitOk;
}

}  // namespace seaprop::cli
