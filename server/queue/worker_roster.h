// WorkerRoster: the workers seen lately and what they offered, so that a
// QUEUED run nobody can take says what it waits for ("a worker with backend
// openfoam (model ad) and >= 4 ranks: none of the 2 workers seen in the last
// 60 s has it") instead of looking merely slow.
//
// A worker is seen when it asks for a job (AcquireJob, with its offer) and
// while it holds one (Heartbeat, which keeps its last offer fresh: a worker
// busy with a day-long CFD run still counts). In memory only: after a server
// restart the roster fills again within one long poll. Bounded: at most
// kMaxWorkers entries, the longest unseen dropped first. Thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "server/queue/job_queue.h"

namespace seaprop::server {

class WorkerRoster {
 public:
  using Clock = std::function<int64_t()>;  // Unix ms
  static constexpr std::size_t kMaxWorkers = 10000;
  static constexpr int64_t kDefaultWindowMs = 60000;

  explicit WorkerRoster(int64_t window_ms = kDefaultWindowMs, Clock clock = now_ms);

  // AcquireJob: the worker and its offer, seen now.
  void saw(const WorkerOffer& offer);
  // Heartbeat: the worker holding a lease, seen now (its last offer kept).
  void touch(const std::string& worker_id);

  // For a QUEUED run: "" when a worker seen within the window can run it,
  // else what it waits for. Other states: "".
  std::string waiting_for(const RunRecord& run) const;

 private:
  struct Seen {
    WorkerOffer offer;
    int64_t at_ms = 0;
  };
  void drop_oldest_over_limit();

  int64_t window_ms_;
  Clock clock_;
  mutable std::mutex mutex_;
  std::map<std::string, Seen> workers_;
};

// "a worker with backend openfoam (model ad) and >= 4 ranks" (ranks shown above 1).
std::string describe_needed_worker(const RunBackend& backend, const std::string& model);

}  // namespace seaprop::server
