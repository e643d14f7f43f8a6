// JobState: what the threads of one running job share (engine pump, sample
// uploader, heartbeat, job runner). One mutex, one condition variable; every
// change of a field is followed by cv.notify_all().
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "engine/common/status.h"
#include "seaprop/v1/worker_service.pb.h"

namespace seaprop::worker {

// Why the engine stopped producing samples.
enum class StopReason { kNone, kFinished, kCancelled, kShutdown, kEngineError, kLeaseLost, kServerRejected };

const char* stop_reason_name(StopReason reason);

struct PendingCheckpoint {
  std::int64_t step = 0;  // first step a resumed engine produces
  std::string blob;
};

struct JobState {
  std::mutex mutex;
  std::condition_variable cv;

  // Engine → uploader. Batches are ready-to-send requests; the uploader moves
  // them to `unacked` when written and drops them when acknowledged.
  std::deque<std::shared_ptr<v1::PushSamplesRequest>> outbox;
  std::deque<std::shared_ptr<v1::PushSamplesRequest>> unacked;
  std::int64_t durable_steps = 0;              // from the server's acks
  std::optional<PendingCheckpoint> checkpoint; // saved once durable_steps >= step

  bool engine_done = false;    // the pump has flushed its last batch
  StopReason stop = StopReason::kNone;
  Status error;                // for kEngineError / kServerRejected
  bool cancel_requested = false;
  bool lease_lost = false;
  double sim_time_s = 0;       // progress for heartbeats

  // Asks the engine to stop (first reason wins).
  void request_stop(StopReason reason, Status why = Status::ok()) {
    if (stop == StopReason::kNone) {
      stop = reason;
      error = std::move(why);
    }
    cv.notify_all();
  }
  std::size_t in_flight() const { return outbox.size() + unacked.size(); }
};

}  // namespace seaprop::worker
