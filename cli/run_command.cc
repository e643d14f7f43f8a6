// `seaprop run CASE`: runs a case locally with the built-in engine (or, with
// --backend openfoam, with OpenFOAM: cli/run_openfoam.h) and writes
// DIR/summary.json and DIR/series.csv.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/case_input.h"
#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/run_openfoam.h"
#include "cli/summary_table.h"
#include "engine/io/series_csv.h"
#include "engine/openfoam/openfoam_case_plan.h"
#include "engine/simulation/simulation.h"

namespace seaprop::cli {
namespace {

struct RunOptions {
  std::string case_path;
  std::string model;
  std::vector<std::string> overrides;
  std::string out_dir = "out";
  bool quiet = false;
  bool force_field = false;
  std::string backend = "builtin";
  std::string mesh = "coarse";
  int ranks = 1;
};

class CsvFileSink final : public SampleSink {
 public:
  explicit CsvFileSink(std::ofstream& out) : out_(out) {}
  Status write(const SampleBatch& batch) override {
    write_series_csv_rows(out_, batch);
    return out_ ? Status::ok() : Status::internal("series.csv: write failed");
  }
  Status event(const RunEvent& e) override {
    events_.push_back(e);
    return Status::ok();
  }
  std::vector<RunEvent> events_;

 private:
  std::ofstream& out_;
};

// --model as the first assignment, then every --set.
std::vector<std::string> assignments(const RunOptions& options) {
  std::vector<std::string> list = options.overrides;
  if (!options.model.empty()) list.insert(list.begin(), "model.kind=" + options.model);
  return list;
}

// Loads the case, applies --model and --set; prints every error.
bool load_case(const RunOptions& options, v1::CaseSpec* spec) {
  return load_case_with_overrides("run", options.case_path, assignments(options), spec);
}

int run(const RunOptions& options) {
  if (options.backend == "openfoam") {
    if (options.force_field) {
      std::cerr << "seaprop run: --force-field is the built-in engine's; the openfoam case is under "
                << options.out_dir << "/openfoam (open case.foam in ParaView)\n";
      return kExitUsage;
    }
    return run_openfoam({options.case_path, assignments(options), options.out_dir, options.mesh, options.ranks,
                         options.quiet});
  }
  if (options.mesh != "coarse" || options.ranks != 1) {
    std::cerr << "seaprop run: --mesh and --ranks are the openfoam backend's (add --backend openfoam)\n";
    return kExitUsage;
  }
  v1::CaseSpec spec;
  if (!load_case(options, &spec)) return kExitInvalidCase;
  // Relative paths in the case (the motions' hull STL) are from the case file's directory.
  SimulationOptions simulation_options;
  simulation_options.ship_response_context.case_directory = std::filesystem::path(options.case_path).parent_path();
  auto sim = Simulation::create(spec, simulation_options);
  if (!sim.is_ok()) {
    std::cerr << "seaprop run: " << sim.status().message() << "\n";
    return sim.status().code() == StatusCode::kInvalidArgument ? kExitInvalidCase : kExitFailure;
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  std::ofstream series(options.out_dir + "/series.csv", std::ios::binary);
  if (!series) {
    std::cerr << "seaprop run: cannot write " << options.out_dir << "/series.csv\n";
    return kExitFailure;
  }
  Simulation& s = **sim;
  write_series_csv_header(series, s.channels());
  CsvFileSink sink(series);
  const bool progress = !options.quiet && isatty(STDERR_FILENO);
  while (!s.finished()) {
    if (Status status = s.advance(4096, sink); !status.is_ok()) {
      std::cerr << "\nseaprop run: failed at t = " << s.time_s() << " s: " << status.message() << "\n";
      return kExitFailure;
    }
    if (progress) std::cerr << "\r" << static_cast<int>(100.0 * s.time_s() / s.duration_s()) << " %" << std::flush;
  }
  if (progress) std::cerr << "\r      \r";
  auto summary = s.summary_json();
  if (!summary.is_ok()) {
    std::cerr << "seaprop run: " << summary.status().message() << "\n";
    return kExitFailure;
  }
  std::ofstream(options.out_dir + "/summary.json") << *summary << "\n";
  if (options.force_field) std::ofstream(options.out_dir + "/force_field.csv") << s.force_field_csv();
  if (!options.quiet) std::cout << render_summary_table(*summary);
  std::cerr << "wrote " << options.out_dir << "/summary.json and " << options.out_dir << "/series.csv\n";
  return kExitOk;
}

const bool registered = CommandRegistry::add("run", [](CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run a case locally, with the built-in engine or OpenFOAM (no server)");
  cmd->add_option("case", options->case_path, "Case file (YAML or JSON)")->required();
  cmd->add_option("--model", options->model, "Propeller model: ad (actuator disk) or blade (blade-resolved)");
  cmd->add_option("--set", options->overrides, "Override a case field: field.path=value (repeatable)");
  cmd->add_option("--out", options->out_dir, "Output directory for summary.json and series.csv")->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "Print no summary table");
  cmd->add_option("--backend", options->backend, "builtin (the fast engine) or openfoam (RANS CFD of the case)")
      ->check(CLI::IsMember({"builtin", "openfoam"}))
      ->capture_default_str();
  cmd->add_option("--mesh", options->mesh, "openfoam: mesh preset coarse, medium or fine (each 1.5x the cells per direction)")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}))
      ->capture_default_str();
  cmd->add_option("--ranks", options->ranks, "openfoam: MPI ranks (decomposePar + mpirun); 1 = serial")
      ->check(CLI::Range(1, kMaxOpenFoamRanks))
      ->capture_default_str();
  cmd->add_flag("--force-field", options->force_field,
                "Also write DIR/force_field.csv: the propeller's per-cell body forces at the last step");
  set_examples(*cmd, {"seaprop run examples/dtc_calm.yaml --out out/dtc_calm",
                      "seaprop run examples/dtc_waves_case3.yaml --set operation.surge=SURGE_FREE --out out/case3_free",
                      "seaprop run examples/propeller_open_water.yaml --backend openfoam --mesh coarse --out out/ow-cfd"});
  cmd->callback([options] { set_exit_code(run(*options)); });
});

}  // namespace
}  // namespace seaprop::cli
