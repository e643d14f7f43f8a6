#include "server/service/server_state.h"

#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"

namespace seaprop::server {

Result<SampleRows> DatabaseSampleSource::read(int64_t run_id, int64_t from_step, int64_t max_rows) {
  SampleRows rows;
  Status s = db_.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, read_samples(c, run_id, from_step, max_rows));
    rows = std::move(r);
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return rows;
}

Result<bool> DatabaseSampleSource::is_final(int64_t run_id) {
  bool final = false;
  Status s = db_.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, load_run(c, run_id));
    final = server::is_final(r.state);
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return final;
}

grpc::Status to_grpc(const Status& s) {
  using grpc::StatusCode;
  StatusCode code = StatusCode::UNKNOWN;
  switch (s.code()) {
    case seaprop::StatusCode::kOk: return grpc::Status::OK;
    case seaprop::StatusCode::kInvalidArgument: code = StatusCode::INVALID_ARGUMENT; break;
    case seaprop::StatusCode::kOutOfRange: code = StatusCode::OUT_OF_RANGE; break;
    case seaprop::StatusCode::kFailedPrecondition: code = StatusCode::FAILED_PRECONDITION; break;
    case seaprop::StatusCode::kNotFound: code = StatusCode::NOT_FOUND; break;
    case seaprop::StatusCode::kDataLoss: code = StatusCode::DATA_LOSS; break;
    case seaprop::StatusCode::kInternal: code = StatusCode::INTERNAL; break;
    case seaprop::StatusCode::kResourceExhausted: code = StatusCode::RESOURCE_EXHAUSTED; break;
    case seaprop::StatusCode::kAlreadyExists: code = StatusCode::ALREADY_EXISTS; break;
    case seaprop::StatusCode::kAborted: code = StatusCode::ABORTED; break;
    case seaprop::StatusCode::kUnauthenticated: code = StatusCode::UNAUTHENTICATED; break;
    case seaprop::StatusCode::kPermissionDenied: code = StatusCode::PERMISSION_DENIED; break;
    case seaprop::StatusCode::kUnavailable: code = StatusCode::UNAVAILABLE; break;
  }
  return grpc::Status(code, s.message());
}

grpc::Status to_grpc(grpc::ServerContextBase* context, const Status& s) {
  if (is_storage_full(s)) context->AddTrailingMetadata(kRetryReasonKey, kRetryReasonStorageFull);
  return to_grpc(s);
}

grpc::Status check_role(grpc::ServerContextBase* context, Database& db, std::initializer_list<Role> allowed) {
  const auto& md = context->client_metadata();
  auto it = md.find("authorization");
  std::string_view header;
  if (it != md.end()) header = std::string_view(it->second.data(), it->second.size());
  return to_grpc(authorize(db, header, allowed));
}

void connect_queue_to_fanout(JobQueue& queue, SampleFanout& fanout) {
  queue.set_event_sink([&fanout](const EventRecord& e, RunState after) {
    fanout.publish_event(e);
    if (is_final(after)) fanout.publish_final(e.run_id);
  });
}

}  // namespace seaprop::server
