// LeaseReaper: a thread that calls JobQueue::reap_expired() periodically, so
// that runs whose worker vanished go back to the queue (or fail after their
// last attempt). Each expired lease is counted in `metrics` when given.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "server/metrics/server_metrics.h"
#include "server/queue/job_queue.h"

namespace seaprop::server {

class LeaseReaper {
 public:
  LeaseReaper(JobQueue& queue, int interval_ms, ServerMetrics* metrics = nullptr);
  ~LeaseReaper();  // stops and joins
  LeaseReaper(const LeaseReaper&) = delete;
  LeaseReaper& operator=(const LeaseReaper&) = delete;

  void stop();

 private:
  void loop();
  JobQueue& queue_;
  int interval_ms_;
  ServerMetrics* metrics_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace seaprop::server
