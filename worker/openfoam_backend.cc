#include "worker/openfoam_backend.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "engine/openfoam/openfoam_dictionaries.h"
#include "engine/openfoam/openfoam_summary.h"

namespace seaprop::worker {
namespace {

namespace fs = std::filesystem;

// How long advance() waits for a row before returning none, so that the
// worker's pump sees a stop request promptly.
constexpr auto kRowWait = std::chrono::milliseconds(200);

// A fresh directory for this attempt: one left by an earlier process for the
// same run and attempt (a crash) is removed first.
Result<fs::path> attempt_directory(const OpenFoamWorkerSettings& settings, const BackendJob& job) {
  const fs::path directory =
      settings.scratch_directory / ("run-" + std::to_string(job.run_id) + "-attempt-" + std::to_string(job.attempt));
  std::error_code ec;
  fs::remove_all(directory, ec);
  fs::create_directories(directory, ec);
  if (ec) return Status::unavailable("openfoam_scratch_dir: cannot create " + directory.string() + ": " + ec.message());
  return directory;
}

}  // namespace

Result<std::unique_ptr<EngineBackend>> OpenFoamBackend::create(const BackendJob& job,
                                                               const OpenFoamWorkerSettings& settings) {
  if (job.ranks > settings.max_ranks)
    return Status::failed_precondition("backend.ranks: the run needs " + std::to_string(job.ranks) +
                                       " ranks, this worker gives at most " + std::to_string(settings.max_ranks));
  ASSIGN_OR_RETURN(auto model, build_case_model(job.spec));
  ASSIGN_OR_RETURN(const MeshPreset mesh, parse_mesh_preset(job.mesh.empty() ? "coarse" : job.mesh));
  ASSIGN_OR_RETURN(OpenFoamCasePlan plan, plan_openfoam_case(*model, {mesh, std::max(1, job.ranks), settings.plugin_path}));
  RETURN_IF_ERROR(check_openfoam_installation(plan));
  ASSIGN_OR_RETURN(fs::path directory, attempt_directory(settings, job));
  RETURN_IF_ERROR(write_case_files(directory, openfoam_case_files(plan)));
  spdlog::info("event=openfoam_case run={} attempt={} dir={} cells={} mesh={} ranks={} solver={}", job.run_id,
               job.attempt, directory.string(), plan.cell_count(), mesh_preset_name(plan.mesh), plan.ranks,
               openfoam_solver(plan));
  return std::unique_ptr<EngineBackend>(
      new OpenFoamBackend(std::move(model), std::move(plan), std::move(directory), settings));
}

OpenFoamBackend::OpenFoamBackend(std::shared_ptr<const CaseModel> model, OpenFoamCasePlan plan, fs::path directory,
                                 const OpenFoamWorkerSettings& settings)
    : model_(std::move(model)), plan_(std::move(plan)), directory_(std::move(directory)), settings_(settings) {
  channels_ = plugin_output_reader(plan_)->series().channels;
  final_rows_.channels = channels_;
}

OpenFoamBackend::~OpenFoamBackend() {
  stop();
  if (settings_.keep_case_directories) return;
  std::error_code ec;
  fs::remove_all(directory_, ec);
  if (ec) spdlog::warn("event=openfoam_case_not_removed dir={} error=\"{}\"", directory_.string(), ec.message());
}

void OpenFoamBackend::run_solver() {
  OpenFoamRunner runner(directory_, plan_);
  runner.set_mpirun_arguments(settings_.mpirun_arguments);
  if (restart_time_s_) runner.set_restart_time(*restart_time_s_);
  runner.set_row_listener([this](const Series& series) {
    std::lock_guard lock(mutex_);
    take_final_rows(series, false);
  });
  auto result = runner.run([](const OpenFoamProgress&) {}, [this] { return stop_requested_.load(); });
  std::lock_guard lock(mutex_);
  if (result.is_ok()) take_final_rows(result->series, true);
  result_ = std::move(result);
  solver_ended_ = true;
  rows_arrived_.notify_all();
}

void OpenFoamBackend::take_final_rows(const Series& series, bool solver_ended) {
  const std::size_t final_count = solver_ended ? series.rows() : (series.rows() > 0 ? series.rows() - 1 : 0);
  const std::size_t width = channels_.size();
  const std::size_t offset = static_cast<std::size_t>(restart_step_);
  for (std::size_t row = final_rows_.rows() - offset; row < final_count; ++row) {
    final_rows_.times_s.push_back(series.times_s[row]);
    final_rows_.values.insert(final_rows_.values.end(), series.values.begin() + row * width,
                              series.values.begin() + (row + 1) * width);
  }
  if (final_rows_.rows() > handed_out_) rows_arrived_.notify_all();
}

double OpenFoamBackend::time_s() const {
  std::lock_guard lock(mutex_);
  return handed_out_ > 0 ? final_rows_.times_s[handed_out_ - 1] : 0.0;
}

std::int64_t OpenFoamBackend::next_output_step() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::int64_t>(handed_out_);
}

std::int64_t OpenFoamBackend::total_output_steps() const {
  std::lock_guard lock(mutex_);
  if (solver_ended_) return static_cast<std::int64_t>(final_rows_.rows());
  return static_cast<std::int64_t>(std::ceil(plan_.end_time_s / plan_.time_step_s - 1e-9));
}

bool OpenFoamBackend::finished() const {
  std::lock_guard lock(mutex_);
  return solver_ended_ && handed_out_ == final_rows_.rows() && result_->is_ok() &&
         (*result_)->outcome == OpenFoamOutcome::kCompleted;
}

Status OpenFoamBackend::advance(std::size_t max_samples, SampleSink& sink) {
  // The solver starts with the first call: a backend created and dropped
  // (a rejected checkpoint) never ran anything.
  if (!solver_thread_.joinable() && !stop_requested_) solver_thread_ = std::thread([this] { run_solver(); });
  SampleBatch batch;
  {
    std::unique_lock lock(mutex_);
    rows_arrived_.wait_for(lock, kRowWait, [&] { return solver_ended_ || final_rows_.rows() > handed_out_; });
    const std::size_t count = std::min(max_samples, final_rows_.rows() - handed_out_);
    if (count == 0) {
      if (!solver_ended_) return Status::ok();
      if (!result_->is_ok()) return result_->status();
      if ((*result_)->outcome == OpenFoamOutcome::kFailed)  // Unavailable: retried while attempts remain
        return (*result_)->may_pass_on_retry ? Status::unavailable((*result_)->failure)
                                             : Status::internal((*result_)->failure);
      if ((*result_)->outcome == OpenFoamOutcome::kStopped)
        return Status::aborted("openfoam: the solver was stopped at t = " +
                               std::to_string(final_rows_.rows() ? final_rows_.times_s.back() : 0.0) + " s");
      return Status::ok();  // completed: finished() is true now
    }
    const std::size_t width = channels_.size();
    batch.channel_count = width;
    for (std::size_t row = handed_out_; row < handed_out_ + count; ++row) {
      batch.steps.push_back(static_cast<std::int64_t>(row));
      batch.times_s.push_back(final_rows_.times_s[row]);
    }
    batch.values.assign(final_rows_.values.begin() + handed_out_ * width,
                        final_rows_.values.begin() + (handed_out_ + count) * width);
    handed_out_ += count;
  }
  return sink.write(batch);
}

bool OpenFoamBackend::stop() {
  stop_requested_ = true;
  if (solver_thread_.joinable()) solver_thread_.join();
  std::lock_guard lock(mutex_);
  return final_rows_.rows() > handed_out_;
}

Result<std::string> OpenFoamBackend::summary_json() const {
  std::lock_guard lock(mutex_);
  if (!solver_ended_ || !result_->is_ok()) return Status::failed_precondition("openfoam: the solver has not completed");
  OpenFoamRunResult whole = **result_;
  whole.series = final_rows_;  // with the samples of the attempts before a restart
  return openfoam_summary_json(*model_, plan_, whole);
}

std::string OpenFoamBackend::log_since(std::int64_t offset, std::size_t max_bytes) const {
  std::ifstream in(directory_ / ("log." + std::string(openfoam_solver(plan_))), std::ios::binary);
  if (!in || !in.seekg(offset)) return "";
  std::string text(max_bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(max_bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

void register_openfoam_backend(const OpenFoamWorkerSettings& settings) {
  EngineBackendRegistry::set({"openfoam", {"ad"},
                              [settings](const BackendJob& job) { return OpenFoamBackend::create(job, settings); },
                              settings.max_ranks});
}

}  // namespace seaprop::worker
