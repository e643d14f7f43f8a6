// SampleUploader: sends a job's batches over PushSamples and keeps every
// batch until the server acknowledges it as durable.
//
// When the stream breaks (server restart, network), it reconnects with
// exponential backoff and re-sends the unacknowledged batches in order; the
// server drops rows it already stored, so nothing is lost or duplicated.
// A pending checkpoint is saved once every step before it is durable (the
// server refuses a checkpoint beyond its stored samples). ABORTED means the
// lease is gone (stop at once); INVALID_ARGUMENT, FAILED_PRECONDITION and
// RESOURCE_EXHAUSTED mean the server refuses the data (stop, fail the job),
// except RESOURCE_EXHAUSTED marked storage full (client::is_storage_full):
// the server's disk or storage.max_page_count is full, and the batches are
// kept and re-sent with backoff like after a broken stream.
#pragma once

#include <atomic>
#include <chrono>
#include <vector>

#include "seaprop/v1/worker_service.grpc.pb.h"
#include "worker/job_state.h"
#include "worker/worker_config.h"

namespace seaprop::worker {

class SampleUploader {
 public:
  SampleUploader(const WorkerConfig& config, const std::string& token, v1::WorkerService::Stub& stub,
                 JobState& state, std::int64_t run_id, std::string lease_id, std::vector<v1::Channel> channels);

  // Returns when every batch is durable after the engine is done, when the
  // lease is lost or the server rejects the data, or at `give_up_at` (set
  // once a shutdown is requested).
  void run();
  void set_deadline(std::chrono::steady_clock::time_point give_up_at) { give_up_at_ = give_up_at; }

 private:
  enum class StreamEnd { kAllSent, kBroken, kFatal };
  StreamEnd run_stream();
  // An acknowledgement: durable steps, the acknowledged batches dropped, the
  // run's cancel flag.
  void apply_ack(const v1::PushSamplesResponse& ack);
  // Why a stream that did not send everything ended: kFatal when the lease
  // is gone, the deadline passed or the server refused the samples (stop
  // requested), else kBroken (reconnect and re-send), storage full included.
  StreamEnd classify_broken_stream(const grpc::Status& status, bool storage_full);
  void save_checkpoint_if_ready();
  bool past_deadline() const;

  const WorkerConfig& config_;
  const std::string& token_;
  v1::WorkerService::Stub& stub_;
  JobState& state_;
  std::int64_t run_id_;
  std::string lease_id_;
  std::vector<v1::Channel> channels_;
  std::string last_error_;  // of the last stream, for the reconnect log
  std::atomic<std::chrono::steady_clock::time_point> give_up_at_{std::chrono::steady_clock::time_point::max()};
};

// Maps a gRPC failure of a lease call: true when it means the lease is gone.
bool lease_gone(const grpc::Status& status);

}  // namespace seaprop::worker
