// Worker: the seaprop-worker daemon's main loop.
//
// `concurrency` slots each long-poll AcquireJob (advertising the backends it
// offers with their models and ranks, the engine version and the
// concurrency; configure_backends() in worker/engine_backend.h), run the
// leased job with a JobRunner and poll again. While the server is down the
// slots back off exponentially (backoff_initial_ms doubling up to
// backoff_max_ms). request_shutdown() (SIGTERM) stops acquiring, lets the
// running jobs finish their current batch and give their leases back, and
// makes run() return.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "seaprop/v1/case_service.grpc.pb.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "worker/worker_config.h"

namespace seaprop::worker {

class Worker {
 public:
  // `offers`: configure_backends(config).
  Worker(WorkerConfig config, std::vector<v1::BackendOffer> offers);

  // Runs the slots until request_shutdown(); returns the process exit code.
  int run();
  // Safe to call from any thread (not from a signal handler: use
  // shutdown_flag() there and let the caller's watcher call this).
  void request_shutdown();
  std::atomic<bool>& shutdown_flag() { return shutdown_; }

  const WorkerConfig& config() const { return config_; }

 private:
  void slot_loop(int slot);
  bool acquire(v1::AcquireJobResponse* job);

  WorkerConfig config_;
  std::vector<v1::BackendOffer> offers_;
  std::vector<std::string> models_;  // every offered model (the request's models, for older servers)
  std::unique_ptr<v1::WorkerService::Stub> stub_;
  std::unique_ptr<v1::CaseService::Stub> cases_;  // artifacts
  std::atomic<bool> shutdown_{false};
  std::mutex contexts_mutex_;
  std::set<grpc::ClientContext*> acquiring_;  // cancelled on shutdown
};

}  // namespace seaprop::worker
