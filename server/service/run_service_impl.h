// RunServiceImpl: the thin gRPC layer of RunService (see run_service.proto).
// Submission logic is in run_submission.h, the queue in JobQueue, live
// delivery in SampleFanout, series queries in query_series().
#pragma once

#include "seaprop/v1/run_service.grpc.pb.h"
#include "server/service/server_state.h"

namespace seaprop::server {

class RunServiceImpl final : public v1::RunService::Service {
 public:
  explicit RunServiceImpl(ServerState& state) : state_(state) {}

  grpc::Status SubmitRun(grpc::ServerContext*, const v1::SubmitRunRequest*, v1::Run*) override;
  grpc::Status SubmitStudy(grpc::ServerContext*, const v1::SubmitStudyRequest*, v1::SubmitStudyResponse*) override;
  grpc::Status GetRun(grpc::ServerContext*, const v1::GetRunRequest*, v1::Run*) override;
  grpc::Status ListRuns(grpc::ServerContext*, const v1::ListRunsRequest*, v1::ListRunsResponse*) override;
  grpc::Status CancelRun(grpc::ServerContext*, const v1::CancelRunRequest*, v1::Run*) override;
  grpc::Status WatchRun(grpc::ServerContext*, const v1::WatchRunRequest*,
                        grpc::ServerWriter<v1::WatchRunResponse>*) override;
  grpc::Status GetSeries(grpc::ServerContext*, const v1::GetSeriesRequest*, v1::GetSeriesResponse*) override;
  grpc::Status GetSummary(grpc::ServerContext*, const v1::GetSummaryRequest*, v1::GetSummaryResponse*) override;
  grpc::Status GetLog(grpc::ServerContext*, const v1::GetLogRequest*, v1::GetLogResponse*) override;
  grpc::Status CompareRuns(grpc::ServerContext*, const v1::CompareRunsRequest*, v1::CompareRunsResponse*) override;
  grpc::Status GetStudy(grpc::ServerContext*, const v1::GetStudyRequest*, v1::GetStudyResponse*) override;

 private:
  Result<RunRecord> load(int64_t run_id);
  ServerState& state_;
};

}  // namespace seaprop::server
