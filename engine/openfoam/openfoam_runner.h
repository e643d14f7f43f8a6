// Running a written OpenFOAM case: blockMesh, decomposePar and the solver
// (mpirun when the plan has ranks > 1) as child processes in their own
// process group, each with its log in the case directory, while the plugin's
// per-step file is read into samples as the solver appends it.
//
// Failures are reported, never left running: a program missing before the
// start (OpenFOAM, mpirun, the plugin) is Unavailable; a tool or the solver
// exiting non-zero, a floating-point exception or a Courant number that blows
// up (above kCourantBlowUp × the plan's bound) ends the run as kFailed with
// the log's last lines; a stop request asks the solver to write and stop
// (controlDict stopAt writeNow, re-read at run time), then terminates the
// process group after a bounded wait.
//
// Usage:
//   RETURN_IF_ERROR(check_openfoam_installation(plan));
//   OpenFoamRunner runner(case_dir, plan);
//   auto result = runner.run(on_progress, [] { return stop_flag.load(); });
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/openfoam/disk_output.h"
#include "engine/openfoam/openfoam_case_plan.h"
#include "engine/summary/series.h"

namespace seaprop {

inline constexpr double kCourantBlowUp = 50.0;
inline constexpr int kFailureLogLines = 20;

struct OpenFoamProgress {
  std::string stage;             // "blockMesh", "decomposePar", the solver's name
  double time_s = 0;             // solver time reached
  double end_time_s = 0;
  std::int64_t steps = 0;        // solver steps written by the plugin
  double seconds_per_step = 0;   // wall time per step, mean since the solver started
  double eta_s = 0;              // wall time left at that rate
  double max_courant = 0;        // the solver's last reported maximum
};

enum class OpenFoamOutcome { kCompleted, kStopped, kFailed };

struct OpenFoamRunResult {
  OpenFoamOutcome outcome = OpenFoamOutcome::kCompleted;
  std::string failure;        // kFailed: what happened, with the log's last lines
  // kFailed by a signal that was not a floating-point exception (a crash, an
  // OOM kill, a node lost under mpirun): another attempt need not fail so;
  // a divergence, an exit code or an early end would.
  bool may_pass_on_retry = false;
  Series series;              // every step the plugin wrote (also after a failure or stop)
  Series wave_gauges;         // PROPELLER_BELOW_WAVES: the waveGauges file, read at the end
  double solver_wall_s = 0;
  std::int64_t solver_steps = 0;
};

// The plugin library to load: $SEAPROP_OPENFOAM_PLUGIN, else the one this
// build made (its path compiled in), else the installed one.
std::string default_openfoam_plugin_path();

// Unavailable naming what is missing: the OpenFOAM programs the plan runs
// (with how to install them), mpirun for ranks > 1, the plugin file.
Status check_openfoam_installation(const OpenFoamCasePlan& plan);
// The same for every domain the backend runs (a worker's start-up check):
// blockMesh, setFields, pimpleFoam, interFoam, and for max_ranks > 1
// decomposePar and mpirun; the plugin.
Status check_openfoam_backend(int max_ranks, const std::string& plugin_path);

class OpenFoamRunner {
 public:
  OpenFoamRunner(std::filesystem::path case_directory, const OpenFoamCasePlan& plan);

  // Runs the case to its end time; on_progress about once a second while the
  // solver runs; stop_requested polled as often.
  Result<OpenFoamRunResult> run(const std::function<void(const OpenFoamProgress&)>& on_progress,
                                const std::function<bool()>& stop_requested);

  // Called from run()'s thread with every row read so far each time the
  // plugin's file gained rows (within one poll, 0.2 s, of their being
  // written), and once more after the solver ended. The last row may still be
  // replaced (a step written twice keeps its last row) until a later one
  // exists or run() returned.
  void set_row_listener(std::function<void(const Series&)> on_rows) { on_rows_ = std::move(on_rows); }
  // The case holds a restart state at `time_s` (engine/openfoam/openfoam_case_state.h):
  // run() skips the mesh tools and decomposePar, the solver starts there
  // (startFrom latestTime), and only the plugin's file begun there is read
  // into the series (the earlier files hold the rows before it).
  void set_restart_time(double time_s) { restart_time_s_ = time_s; }
  // Arguments put after `mpirun -np N` (hosts, bindings), from the worker's settings.
  void set_mpirun_arguments(std::vector<std::string> arguments) { mpirun_arguments_ = std::move(arguments); }

 private:
  Result<OpenFoamRunResult> run_solver(const std::function<void(const OpenFoamProgress&)>& on_progress,
                                       const std::function<bool()>& stop_requested);
  Status read_wave_gauges(const std::vector<double>& gauge_x_m, Series& gauges) const;
  // False for a plugin file an earlier solver began (before the restart time).
  bool written_by_this_solver(const std::filesystem::path& file) const;
  void update_progress(OpenFoamProgress& progress, const Series& series, double wall_s) const;
  // kFailed with `failure` (or an end before the end time) and the log's last lines; else unchanged.
  void set_failure(OpenFoamRunResult& result, std::string failure, const std::filesystem::path& log) const;

  std::filesystem::path directory_;
  const OpenFoamCasePlan& plan_;
  std::function<void(const Series&)> on_rows_;
  std::vector<std::string> mpirun_arguments_;
  std::optional<double> restart_time_s_;
};

// The tools run before the solver (and decomposePar): blockMesh, and
// setFields for the wave tank's initial water.
std::vector<std::string> preparation_tools(const OpenFoamCasePlan& plan);

// The plugin file(s) of a case directory, sorted by start time:
// postProcessing/propeller/<start>/actuatorDiskPropeller.dat, or for the
// wave tank postProcessing/waveGauges/<start>/waveGauges.dat (below waves:
// the disk's; its gauges are read at the end into wave_gauges).
std::vector<std::filesystem::path> plugin_output_files(const std::filesystem::path& case_directory,
                                                       const OpenFoamCasePlan& plan);
// The same by kind: the wave gauges' files (tank), else the disk's.
std::vector<std::filesystem::path> plugin_output_files(const std::filesystem::path& case_directory, bool tank);

// The reader of the plan's per-step file (the disk's, or the tank's wave
// gauges'); its series() has the channels before any row is read.
std::unique_ptr<PluginOutputReader> plugin_output_reader(const OpenFoamCasePlan& plan);

// The last `lines` lines of a text file ("" when unreadable).
std::string last_lines(const std::filesystem::path& file, int lines);

}  // namespace seaprop
