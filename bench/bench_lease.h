// A benchmark's stand-in for seaprop-worker's lease handling: take the one
// queued run (AcquireJob) and keep its lease alive (Heartbeat) while this
// process pushes samples itself. Shared by worker_service_bench and
// worker_web_latency_bench; a failed call ends the benchmark (exit 1).
#pragma once

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include "client/grpc_channel.h"
#include "engine/common/version.h"
#include "seaprop/v1/worker_service.grpc.pb.h"

namespace seaprop::bench {

struct Lease {
  std::int64_t run_id = 0;
  std::string lease_id;
};

[[noreturn]] inline void lease_call_failed(const std::string& what, const grpc::Status& status) {
  std::fprintf(stderr, "bench: %s failed: %s\n", what.c_str(), status.error_message().c_str());
  std::exit(1);
}

// Leases the next run of model "ad", waiting up to 5 s for one.
inline Lease acquire(v1::WorkerService::Stub& stub, const std::string& token) {
  constexpr int kWaitMs = 5000;
  grpc::ClientContext context;
  client::prepare_context(context, token, kWaitMs + 5000);  // the long-poll, then the reply
  v1::AcquireJobRequest request;
  request.set_worker_id("bench-pusher");
  request.add_models("ad");
  request.set_physics_version(seaprop::kPhysicsVersion);
  request.set_wait_ms(kWaitMs);
  v1::AcquireJobResponse job;
  const grpc::Status status = stub.AcquireJob(&context, request, &job);
  if (!status.ok()) lease_call_failed("AcquireJob", status);
  if (!job.has_job()) lease_call_failed("AcquireJob", grpc::Status(grpc::StatusCode::NOT_FOUND, "no job offered"));
  return {job.lease().run_id(), job.lease().lease_id()};
}

// Renews the lease every `period` until destroyed, as seaprop-worker does.
// Destroy it before CompleteJob: a heartbeat sent after the run's commit is
// ABORTED ("... state SUCCEEDED"), and seaprop-worker stops heartbeating first too.
class LeaseKeeper {
 public:
  LeaseKeeper(v1::WorkerService::Stub& stub, const std::string& token, const Lease& lease,
              std::chrono::milliseconds period)
      : thread_([&stub, token, lease, period, this] {
          std::unique_lock lock(mutex_);
          while (!stop_cv_.wait_for(lock, period, [this] { return stopped_; })) {
            grpc::ClientContext context;
            client::prepare_context(context, token, 5000);
            v1::HeartbeatRequest request;
            request.set_run_id(lease.run_id);
            request.set_lease_id(lease.lease_id);
            v1::HeartbeatResponse response;
            const grpc::Status status = stub.Heartbeat(&context, request, &response);
            if (!status.ok()) lease_call_failed("Heartbeat", status);
          }
        }) {}
  ~LeaseKeeper() {
    {
      std::lock_guard lock(mutex_);
      stopped_ = true;
    }
    stop_cv_.notify_all();
    thread_.join();
  }
  LeaseKeeper(const LeaseKeeper&) = delete;
  LeaseKeeper& operator=(const LeaseKeeper&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable stop_cv_;
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace seaprop::bench
