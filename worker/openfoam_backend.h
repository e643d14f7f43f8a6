// OpenFoamBackend: the openfoam backend (docs/openfoam_backend.md) behind the
// EngineBackend interface: the run's case planned and written to a scratch
// directory, meshed and solved by OpenFOAM (engine/openfoam/openfoam_runner.h)
// on its own thread, and each solver time step the plugin writes handed to
// the worker as one sample, numbered from 0, while the solver runs.
//
// A row is handed out once a later row exists (or the solver ended): the
// plugin rewrites the last step when it is solved again (a PIMPLE outer
// corrector), so only then is it final. stop() has the solver write its
// current time and end (controlDict stopAt writeNow), then ends its process
// group after a bounded wait. A solver that fails or diverges makes advance()
// return the failure with the log's last lines (the run ends FAILED).
//
// Checkpoints are the solver's own restart state: checkpoint() packs the
// latest complete written time (engine/openfoam/openfoam_case_state.h) once
// per new write, and checkpoint_step() is the number of samples up to that
// time. restore() unpacks it into the fresh case, takes the earlier samples
// from the plugin's files in it, and the solver restarts at that time
// without meshing again; its steps continue the numbering. An archive over
// settings.checkpoint_max_bytes goes to settings.checkpoint_directory (a
// directory every worker reads) and the checkpoint names the file; with no
// such directory there is no checkpoint and a takeover starts over at step 0
// (the worker log says so).
#pragma once

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/openfoam/openfoam_case_plan.h"
#include "engine/openfoam/openfoam_case_state.h"
#include "engine/openfoam/openfoam_runner.h"
#include "worker/engine_backend.h"

namespace seaprop::worker {

// The worker's OpenFOAM settings (worker_config.h: openfoam_*).
struct OpenFoamWorkerSettings {
  int max_ranks = 1;                        // ranks one run may use
  std::vector<std::string> mpirun_arguments;  // after mpirun -np N
  std::filesystem::path scratch_directory;  // case directories: run-<id>-attempt-<n>
  bool keep_case_directories = false;       // else removed when the attempt ends
  std::string plugin_path;                  // the actuatorDiskPropeller library
  std::int64_t checkpoint_max_bytes = 15 << 20;  // inline in the server's checkpoint (limits.checkpoint_bytes)
  std::filesystem::path checkpoint_directory;    // shared; larger archives go here ("" = none)
};

class OpenFoamBackend final : public EngineBackend {
 public:
  static Result<std::unique_ptr<EngineBackend>> create(const BackendJob& job, const OpenFoamWorkerSettings& settings);
  ~OpenFoamBackend() override;

  const std::vector<ChannelInfo>& channels() const override { return channels_; }
  double duration_s() const override { return plan_.end_time_s; }
  double time_s() const override;
  std::int64_t next_output_step() const override;
  // The solver's step count is known only at its end (an adjustable time
  // step); until then, the end time over the initial step.
  std::int64_t total_output_steps() const override;
  bool finished() const override;
  Status advance(std::size_t max_samples, SampleSink& sink) override;
  bool stop() override;
  std::string checkpoint() const override;
  std::int64_t checkpoint_step() const override;
  Status restore(std::string_view blob) override;
  Result<std::string> summary_json() const override;
  std::string log_since(std::int64_t offset, std::size_t max_bytes) const override;  // the solver's log

  const std::filesystem::path& case_directory() const { return directory_; }

 private:
  OpenFoamBackend(std::shared_ptr<const CaseModel> model, OpenFoamCasePlan plan, std::filesystem::path directory,
                  const OpenFoamWorkerSettings& settings);
  void run_solver();
  // Takes the rows of `series` that are final into final_rows_ (under mutex_);
  // row i of `series` is step restart_step_ + i.
  void take_final_rows(const Series& series, bool solver_ended);
  // The checkpoint's archive inline, or in checkpoint_directory named by the blob.
  Result<std::string> checkpoint_blob(const WrittenTime& time, std::int64_t step, std::string archive) const;
  // restore(): the samples up to `time_s` from the plugin's files of the unpacked case.
  Status take_restored_rows(double time_s, std::int64_t step);

  std::shared_ptr<const CaseModel> model_;
  OpenFoamCasePlan plan_;
  std::filesystem::path directory_;
  OpenFoamWorkerSettings settings_;
  std::vector<ChannelInfo> channels_;

  mutable std::mutex mutex_;
  std::condition_variable rows_arrived_;
  Series final_rows_;           // rows that will not change, in step order
  std::size_t handed_out_ = 0;  // rows of final_rows_ given to advance()'s sink
  bool solver_ended_ = false;
  std::optional<Result<OpenFoamRunResult>> result_;
  std::optional<double> restart_time_s_;  // set by restore()
  std::int64_t restart_step_ = 0;
  mutable std::string checkpointed_time_;  // the written time of the last checkpoint given
  mutable std::int64_t checkpointed_step_ = 0;
  mutable bool warned_too_large_ = false;
  std::atomic<bool> stop_requested_{false};
  std::thread solver_thread_;  // started by the first advance()
};

// Registers the openfoam backend with these settings (replacing an earlier
// registration): runs of model "ad" on up to settings.max_ranks ranks.
void register_openfoam_backend(const OpenFoamWorkerSettings& settings);

}  // namespace seaprop::worker
