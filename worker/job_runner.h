// JobRunner: executes one leased run from AcquireJob to its end.
//
// It creates the run's engine backend by model name, restores the lease's
// checkpoint when there is one, and runs three threads until the job ends:
// the EnginePump (engine → batches), the SampleUploader (batches → server,
// durable acks) and a heartbeat (renews the lease, learns of cancellation),
// and a fourth that ships the solver's log (openfoam runs).
// Endings:
//   finished        → CompleteJob(summary, final_steps) → SUCCEEDED
//   cancelled       → FailJob(not retryable); the server ends it CANCELLED
//   engine error    → FailJob(the engine's message) → FAILED; retryable (QUEUED
//                     again while attempts remain) when the error is Unavailable
//   worker shutdown → last batch + checkpoint, FailJob(retryable, "released")
//   lease lost      → nothing more is sent (another attempt owns the run)
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "seaprop/v1/case_service.grpc.pb.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "worker/engine_backend.h"
#include "worker/job_state.h"
#include "worker/worker_config.h"

namespace seaprop::worker {

struct JobOutcome {
  StopReason reason = StopReason::kNone;
  std::string message;
};

class JobRunner {
 public:
  JobRunner(const WorkerConfig& config, const std::string& token, v1::WorkerService::Stub& stub,
            v1::CaseService::Stub& cases, const std::atomic<bool>& shutdown);

  JobOutcome run(const v1::AcquireJobResponse& job);

 private:
  // The job's backend: artifacts fetched, created, restored from the
  // checkpoint (or created afresh when the checkpoint is rejected).
  Result<std::unique_ptr<EngineBackend>> create_backend(const v1::AcquireJobResponse& job);
  // Reports how the attempt ended (complete or fail) and logs it.
  JobOutcome end_attempt(JobState& state, const v1::Lease& lease, EngineBackend& engine);
  void heartbeat_loop(JobState& state, const v1::Lease& lease, const std::atomic<bool>& done);
  // Sets `done` (which also ends the log shipper and the shutdown watch) and joins the heartbeat.
  static void stop_heartbeat(JobState& state, std::atomic<bool>& done, std::thread& heartbeat);
  // Ships the engine's solver log (AppendLog) about once a second until
  // `done`, then what is left (bounded).
  void log_loop(JobState& state, const v1::Lease& lease, const EngineBackend& engine, const std::atomic<bool>& done);
  // One AppendLog of what the log gained since *offset; false when nothing was new or it failed.
  bool ship_log(const v1::Lease& lease, const EngineBackend& engine, std::int64_t* offset);
  void finish(JobState& state, const v1::Lease& lease, const std::string& summary_json, std::int64_t final_steps);
  void fail(const v1::Lease& lease, const std::string& reason, bool retryable);
  template <typename Call>
  grpc::Status call_with_retry(Call call);

  const WorkerConfig& config_;
  const std::string& token_;
  v1::WorkerService::Stub& stub_;
  v1::CaseService::Stub& cases_;
  const std::atomic<bool>& shutdown_;
};

}  // namespace seaprop::worker
