// EnginePump: drives an EngineBackend on its own thread and turns its output
// into PushSamples requests in JobState::outbox.
//
// A batch is closed when it has config.batch_samples rows or its oldest row
// is config.batch_max_ms old, whichever comes first. The engine advances in
// small chunks so that a stop request (cancel, shutdown, lost lease) is seen
// within one chunk; on stop it flushes the rows it has. Checkpoints are taken
// at batch boundaries every checkpoint_interval_s of wall time (or
// checkpoint_samples samples), and once more when stopping for a shutdown, so
// that the next attempt resumes where this one stopped. When the uploader
// falls behind (max_in_flight_batches), the engine waits: memory stays bounded.
#pragma once

#include <thread>

#include "worker/engine_backend.h"
#include "worker/job_state.h"
#include "worker/worker_config.h"

namespace seaprop::worker {

class EnginePump {
 public:
  EnginePump(const WorkerConfig& config, EngineBackend& backend, JobState& state, std::int64_t run_id,
             std::string lease_id, int attempt);
  ~EnginePump();

  void start();
  void join();

 private:
  class BatchBuilder;
  void run();
  bool wait_for_room();
  void close_batch(BatchBuilder& builder);
  void maybe_checkpoint(bool force);
  void throttle(std::int64_t produced);

  const WorkerConfig& config_;
  EngineBackend& backend_;
  JobState& state_;
  std::int64_t run_id_;
  std::string lease_id_;
  int attempt_;
  std::thread thread_;
  std::chrono::steady_clock::time_point started_, last_checkpoint_;
  std::int64_t last_checkpoint_step_ = 0;
};

}  // namespace seaprop::worker
