// WorkerServiceImpl: the thin gRPC layer of WorkerService (see
// worker_service.proto): role and limit checks, then JobQueue for leases and
// the sample store + SampleFanout for ingestion.
#pragma once

#include "seaprop/v1/worker_service.grpc.pb.h"
#include "server/service/commit_pool.h"
#include "server/service/server_state.h"
#include "server/storage/group_commit.h"

namespace seaprop::server {

// PushSamples is a callback method (PushSamplesReactor: reads overlap
// commits); the others are synchronous.
class WorkerServiceImpl final : public v1::WorkerService::WithCallbackMethod_PushSamples<v1::WorkerService::Service> {
 public:
  explicit WorkerServiceImpl(ServerState& state) : state_(state) {}

  grpc::Status AcquireJob(grpc::ServerContext*, const v1::AcquireJobRequest*, v1::AcquireJobResponse*) override;
  grpc::Status Heartbeat(grpc::ServerContext*, const v1::HeartbeatRequest*, v1::HeartbeatResponse*) override;
  grpc::ServerBidiReactor<v1::PushSamplesRequest, v1::PushSamplesResponse>* PushSamples(
      grpc::CallbackServerContext*) override;
  grpc::Status SaveCheckpoint(grpc::ServerContext*, const v1::SaveCheckpointRequest*, v1::SaveCheckpointResponse*) override;
  grpc::Status AppendLog(grpc::ServerContext*, const v1::AppendLogRequest*, v1::AppendLogResponse*) override;
  grpc::Status CompleteJob(grpc::ServerContext*, const v1::CompleteJobRequest*, v1::Run*) override;
  grpc::Status FailJob(grpc::ServerContext*, const v1::FailJobRequest*, v1::Run*) override;

  // PushSamples' batches read and waiting for their commit, all streams.
  int64_t batches_awaiting_commit() const { return batches_awaiting_commit_.load(); }
  const GroupCommit& ingest_group() const { return ingest_group_; }

 private:
  ServerState& state_;
  GroupCommit ingest_group_;  // PushSamples' transactions, shared by concurrent streams
  std::atomic<int64_t> batches_awaiting_commit_{0};
  // Streams committing at once; more wait for a thread (their batches then
  // share the next group's transaction).
  static constexpr int kCommitThreads = 8;
  // PushSamples' commits, off gRPC's callback threads; declared last, so its
  // threads are joined before what they use is destroyed.
  CommitPool commit_pool_{kCommitThreads};
};

// Shape and limit checks of one batch (no storage access).
Status check_batch(const v1::SampleBatch& batch, const Limits& limits);

}  // namespace seaprop::server
