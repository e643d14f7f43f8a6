// WorkerServiceImpl: the thin gRPC layer of WorkerService (see
// worker_service.proto): role and limit checks, then JobQueue for leases and
// the sample store + SampleFanout for ingestion.
#pragma once

#include "seaprop/v1/worker_service.grpc.pb.h"
#include "server/service/server_state.h"
#include "server/storage/group_commit.h"

namespace seaprop::server {

class WorkerServiceImpl final : public v1::WorkerService::Service {
 public:
  explicit WorkerServiceImpl(ServerState& state) : state_(state) {}

  grpc::Status AcquireJob(grpc::ServerContext*, const v1::AcquireJobRequest*, v1::AcquireJobResponse*) override;
  grpc::Status Heartbeat(grpc::ServerContext*, const v1::HeartbeatRequest*, v1::HeartbeatResponse*) override;
  grpc::Status PushSamples(grpc::ServerContext*,
                           grpc::ServerReaderWriter<v1::PushSamplesResponse, v1::PushSamplesRequest>*) override;
  grpc::Status SaveCheckpoint(grpc::ServerContext*, const v1::SaveCheckpointRequest*, v1::SaveCheckpointResponse*) override;
  grpc::Status AppendLog(grpc::ServerContext*, const v1::AppendLogRequest*, v1::AppendLogResponse*) override;
  grpc::Status CompleteJob(grpc::ServerContext*, const v1::CompleteJobRequest*, v1::Run*) override;
  grpc::Status FailJob(grpc::ServerContext*, const v1::FailJobRequest*, v1::Run*) override;

 private:
  ServerState& state_;
  GroupCommit ingest_group_;  // PushSamples' transactions, shared by concurrent streams
};

// Shape and limit checks of one batch (no storage access).
Status check_batch(const v1::SampleBatch& batch, const Limits& limits);

}  // namespace seaprop::server
