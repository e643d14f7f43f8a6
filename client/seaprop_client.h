// SeapropClient: the C++ client of the seaprop server, used by the CLI and
// the integration tests.
//
// Every call sends the bearer token. Read-only calls (Get*, List*, series,
// summaries, compare) are retried with exponential backoff while the server
// is unavailable, up to RetryPolicy::max_attempts; calls that change state
// (create, submit, cancel) are sent once so that nothing happens twice.
// watch_run() resumes a dropped stream from the step after the last one it
// delivered, so the handler sees every step exactly once.
//
// Thread-compatible: one client per thread, or share it for unary calls.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "client/client_config.h"
#include "seaprop/v1/case_service.grpc.pb.h"
#include "seaprop/v1/run_service.grpc.pb.h"

namespace seaprop::client {

struct RetryPolicy {
  int max_attempts = 6;                                   // per read call; 1 = no retry
  std::chrono::milliseconds initial_backoff{100};
  std::chrono::milliseconds max_backoff{2000};
  int call_timeout_ms = 30000;                            // per attempt; 0 = none
  // watch_run keeps reconnecting for this long after the last message.
  std::chrono::milliseconds watch_reconnect_window{std::chrono::seconds(60)};
};

// What watch_run delivers. A return of false from a callback stops watching
// (watch_run then returns CANCELLED). The messages passed are valid only
// during the call (each is parsed into a reused block): copy what you keep.
struct WatchHandler {
  std::function<bool(const v1::Run& header)> on_header = [](const v1::Run&) { return true; };
  std::function<bool(const v1::SampleBatch& batch)> on_samples = [](const v1::SampleBatch&) { return true; };
  std::function<bool(const v1::RunEvent& event)> on_event = [](const v1::RunEvent&) { return true; };
  // Called when a dropped stream is being re-opened from `from_step`.
  std::function<void(std::int64_t from_step, const grpc::Status& why)> on_reconnect =
      [](std::int64_t, const grpc::Status&) {};
};

class SeapropClient {
 public:
  explicit SeapropClient(ClientConfig config, RetryPolicy retry = {});

  const ClientConfig& config() const { return config_; }

  grpc::Status create_case(const v1::CaseSpec& spec, v1::Case* out);
  grpc::Status update_case(std::int64_t case_id, const v1::CaseSpec& spec, v1::Case* out);
  grpc::Status get_case(const v1::GetCaseRequest& request, v1::Case* out);
  grpc::Status list_cases(const v1::ListCasesRequest& request, v1::ListCasesResponse* out);
  // Content-addressed blobs (hull STL); uploading the same bytes again is a no-op.
  grpc::Status upload_artifact(const std::string& content, const std::string& media_type,
                               v1::UploadArtifactResponse* out);
  grpc::Status get_artifact(const std::string& sha256, v1::GetArtifactResponse* out);

  grpc::Status submit_run(const v1::SubmitRunRequest& request, v1::Run* out);
  grpc::Status submit_study(const v1::SubmitStudyRequest& request, v1::SubmitStudyResponse* out);
  grpc::Status get_run(std::int64_t run_id, v1::Run* out);
  grpc::Status list_runs(const v1::ListRunsRequest& request, v1::ListRunsResponse* out);
  grpc::Status cancel_run(std::int64_t run_id, v1::Run* out);
  grpc::Status get_summary(std::int64_t run_id, v1::GetSummaryResponse* out);
  grpc::Status get_log(const v1::GetLogRequest& request, v1::GetLogResponse* out);
  grpc::Status compare_runs(const v1::CompareRunsRequest& request, v1::CompareRunsResponse* out);
  grpc::Status get_study(std::int64_t study_id, v1::GetStudyResponse* out);

  // One GetSeries call (decimated or one raw page).
  grpc::Status get_series_page(const v1::GetSeriesRequest& request, v1::GetSeriesResponse* out);
  // Every raw row of the selection, following next_step over as many pages
  // as needed; request.max_points must be 0.
  grpc::Status get_series_all(v1::GetSeriesRequest request, v1::GetSeriesResponse* out);

  // Follows a run from `from_step` to its final state; `final_run` gets the
  // final message. Resumes after transient failures (see RetryPolicy).
  grpc::Status watch_run(std::int64_t run_id, std::int64_t from_step, const WatchHandler& handler,
                         v1::Run* final_run);

 private:
  template <typename Request, typename Response, typename Method>
  grpc::Status call(Method method, const Request& request, Response* response, bool idempotent);

  ClientConfig config_;
  RetryPolicy retry_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::CaseService::Stub> cases_;
  std::unique_ptr<v1::RunService::Stub> runs_;
};

}  // namespace seaprop::client
