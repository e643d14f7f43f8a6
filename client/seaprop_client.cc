#include "client/seaprop_client.h"

#include <thread>
#include <vector>

#include <google/protobuf/arena.h>

#include "client/backoff.h"
#include "client/grpc_channel.h"

namespace seaprop::client {

SeapropClient::SeapropClient(ClientConfig config, RetryPolicy retry)
    : config_(std::move(config)),
      retry_(retry),
      channel_(make_channel(config_)),
      cases_(v1::CaseService::NewStub(channel_)),
      runs_(v1::RunService::NewStub(channel_)) {}

template <typename Request, typename Response, typename Method>
grpc::Status SeapropClient::call(Method method, const Request& request, Response* response, bool idempotent) {
  Backoff backoff(retry_.initial_backoff, retry_.max_backoff);
  const int attempts = idempotent ? std::max(1, retry_.max_attempts) : 1;
  grpc::Status status;
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    grpc::ClientContext context;
    prepare_context(context, config_.token, retry_.call_timeout_ms);
    status = method(&context, request, response);
    if (status.ok() || !is_transient(status) || attempt == attempts) break;
    std::this_thread::sleep_for(backoff.next());
  }
  return status;
}

#define SEAPROP_BIND(stub, rpc) \
  [this](grpc::ClientContext* c, const auto& req, auto* resp) { return stub->rpc(c, req, resp); }

grpc::Status SeapropClient::create_case(const v1::CaseSpec& spec, v1::Case* out) {
  v1::CreateCaseRequest request;
  *request.mutable_spec() = spec;
  return call(SEAPROP_BIND(cases_, CreateCase), request, out, false);
}

grpc::Status SeapropClient::update_case(std::int64_t case_id, const v1::CaseSpec& spec, v1::Case* out) {
  v1::UpdateCaseRequest request;
  request.set_case_id(case_id);
  *request.mutable_spec() = spec;
  return call(SEAPROP_BIND(cases_, UpdateCase), request, out, false);
}

grpc::Status SeapropClient::upload_artifact(const std::string& content, const std::string& media_type,
                                            v1::UploadArtifactResponse* out) {
  v1::UploadArtifactRequest request;
  request.set_content(content);
  request.set_media_type(media_type);
  return call(SEAPROP_BIND(cases_, UploadArtifact), request, out, true);
}

grpc::Status SeapropClient::get_artifact(const std::string& sha256, v1::GetArtifactResponse* out) {
  v1::GetArtifactRequest request;
  request.set_sha256(sha256);
  return call(SEAPROP_BIND(cases_, GetArtifact), request, out, true);
}

grpc::Status SeapropClient::get_case(const v1::GetCaseRequest& request, v1::Case* out) {
  return call(SEAPROP_BIND(cases_, GetCase), request, out, true);
}

grpc::Status SeapropClient::list_cases(const v1::ListCasesRequest& request, v1::ListCasesResponse* out) {
  return call(SEAPROP_BIND(cases_, ListCases), request, out, true);
}

grpc::Status SeapropClient::submit_run(const v1::SubmitRunRequest& request, v1::Run* out) {
  return call(SEAPROP_BIND(runs_, SubmitRun), request, out, false);
}

grpc::Status SeapropClient::submit_study(const v1::SubmitStudyRequest& request, v1::SubmitStudyResponse* out) {
  return call(SEAPROP_BIND(runs_, SubmitStudy), request, out, false);
}

grpc::Status SeapropClient::get_run(std::int64_t run_id, v1::Run* out) {
  v1::GetRunRequest request;
  request.set_run_id(run_id);
  return call(SEAPROP_BIND(runs_, GetRun), request, out, true);
}

grpc::Status SeapropClient::list_runs(const v1::ListRunsRequest& request, v1::ListRunsResponse* out) {
  return call(SEAPROP_BIND(runs_, ListRuns), request, out, true);
}

grpc::Status SeapropClient::cancel_run(std::int64_t run_id, v1::Run* out) {
  v1::CancelRunRequest request;
  request.set_run_id(run_id);
  return call(SEAPROP_BIND(runs_, CancelRun), request, out, false);
}

grpc::Status SeapropClient::get_summary(std::int64_t run_id, v1::GetSummaryResponse* out) {
  v1::GetSummaryRequest request;
  request.set_run_id(run_id);
  return call(SEAPROP_BIND(runs_, GetSummary), request, out, true);
}

grpc::Status SeapropClient::get_log(const v1::GetLogRequest& request, v1::GetLogResponse* out) {
  return call(SEAPROP_BIND(runs_, GetLog), request, out, true);
}

grpc::Status SeapropClient::compare_runs(const v1::CompareRunsRequest& request, v1::CompareRunsResponse* out) {
  return call(SEAPROP_BIND(runs_, CompareRuns), request, out, true);
}

grpc::Status SeapropClient::get_study(std::int64_t study_id, v1::GetStudyResponse* out) {
  v1::GetStudyRequest request;
  request.set_study_id(study_id);
  return call(SEAPROP_BIND(runs_, GetStudy), request, out, true);
}

grpc::Status SeapropClient::get_series_page(const v1::GetSeriesRequest& request, v1::GetSeriesResponse* out) {
  return call(SEAPROP_BIND(runs_, GetSeries), request, out, true);
}

#undef SEAPROP_BIND

grpc::Status SeapropClient::get_series_all(v1::GetSeriesRequest request, v1::GetSeriesResponse* out) {
  if (request.max_points() != 0)
    return grpc::Status(grpc::INVALID_ARGUMENT, "max_points: get_series_all reads raw rows, must be 0");
  out->Clear();
  bool first = true;
  while (true) {
    v1::GetSeriesResponse page;
    grpc::Status status = get_series_page(request, &page);
    if (!status.ok()) return status;
    if (first) {
      *out->mutable_channels() = page.channels();
      out->set_first_step(page.first_step());
      first = false;
    }
    out->mutable_times_s()->Add(page.times_s().begin(), page.times_s().end());
    out->mutable_values()->Add(page.values().begin(), page.values().end());
    out->set_source_rows(page.source_rows());
    if (page.next_step() < 0 || page.times_s_size() == 0) break;
    request.set_from_step(page.next_step());
  }
  out->set_next_step(-1);
  return grpc::Status::OK;
}

namespace {

// Bytes of the block each WatchRun message is parsed into: a samples message
// of the server's 1024 rows at 20 channels is 172 KB, and parsing grows its
// values field in doubling steps (about twice that again). Parsed onto the
// heap instead, a 1e6-sample catch-up faulted in fresh pages for most of its
// ~1000 messages (a fifth of the client's CPU, with glibc's default trim
// threshold); the block is touched once and reused.
constexpr size_t kWatchMessageBlockBytes = 1 << 20;

}  // namespace

grpc::Status SeapropClient::watch_run(std::int64_t run_id, std::int64_t from_step, const WatchHandler& handler,
                                      v1::Run* final_run) {
  Backoff backoff(retry_.initial_backoff, retry_.max_backoff);
  auto last_progress = std::chrono::steady_clock::now();
  std::int64_t next_step = from_step;
  std::vector<char> block(kWatchMessageBlockBytes);
  while (true) {
    grpc::ClientContext context;
    prepare_context(context, config_.token, 0);
    v1::WatchRunRequest request;
    request.set_run_id(run_id);
    request.set_from_step(next_step);
    auto reader = runs_->WatchRun(&context, request);
    bool got_final = false;
    for (;;) {
      google::protobuf::ArenaOptions options;
      options.initial_block = block.data();
      options.initial_block_size = block.size();
      google::protobuf::Arena arena(options);  // larger messages spill into heap blocks
      auto* message = google::protobuf::Arena::CreateMessage<v1::WatchRunResponse>(&arena);
      if (!reader->Read(message)) break;
      last_progress = std::chrono::steady_clock::now();
      backoff.reset();
      bool keep_going = true;
      if (message->has_header()) keep_going = handler.on_header(message->header());
      else if (message->has_event()) keep_going = handler.on_event(message->event());
      else if (message->has_final()) {
        if (final_run) *final_run = message->final();
        got_final = true;
      } else if (message->has_samples()) {
        const auto& batch = message->samples();
        // A resumed stream starts at next_step; skip anything older defensively.
        if (batch.first_step() + batch.times_s_size() <= next_step) continue;
        keep_going = handler.on_samples(batch);
        next_step = batch.first_step() + batch.times_s_size();
      }
      if (!keep_going) {
        context.TryCancel();
        reader->Finish();
        return grpc::Status(grpc::CANCELLED, "watch stopped by the caller");
      }
    }
    grpc::Status status = reader->Finish();
    if (status.ok() && got_final) return status;
    if (status.ok()) status = grpc::Status(grpc::UNAVAILABLE, "stream ended before the final state");
    // CANCELLED here is the server's doing (gRPC cancels calls still open at
    // its shutdown deadline; our own cancel returned above): watch again.
    const bool server_cancelled = status.error_code() == grpc::CANCELLED;
    if ((!is_transient(status) && !server_cancelled) ||
        std::chrono::steady_clock::now() - last_progress > retry_.watch_reconnect_window)
      return status;
    handler.on_reconnect(next_step, status);
    std::this_thread::sleep_for(backoff.next());
  }
}

}  // namespace seaprop::client
