// Fuzzes WorkerService's handlers (server/service/worker_service_impl.cc)
// with requests of any bytes from a worker: AcquireJob, Heartbeat,
// PushSamples, SaveCheckpoint, AppendLog, CompleteJob, FailJob
// (fuzz/service_request.h for the input). A request whose lease_id is
// "lease" (kLivePlaceholder) gets the run id and lease of the live RUNNING
// run, so that mutations get past the lease check; the fixture leases a new
// run when one ends. PushSamples goes through the in-process channel (only
// gRPC can make its stream) and sends its message twice: a stream's first
// and a later message take different checks.
#include "fuzz/service_fuzz_fixture.h"
#include "fuzz/service_request.h"
#include "seaprop/v1/worker_service.grpc.pb.h"

using namespace seaprop;
using namespace seaprop::server;

namespace {

template <typename Request>
void use_live_lease(fuzz::FuzzServer& server, Request* req) {
  if (req->lease_id() != fuzz::kLivePlaceholder) return;
  int64_t run = 0;
  std::string lease;
  server.live_lease(&run, &lease);
  req->set_run_id(run);
  req->set_lease_id(lease);
}

template <typename Request, typename Response, typename Handler>
void call(fuzz::FuzzServer& server, const fuzz::FuzzRequest& in, Handler handler) {
  Request req;
  Response resp;
  if (!in.parse(&req)) return;
  if constexpr (requires { req.lease_id(); }) use_live_lease(server, &req);
  (void)(server.workers().*handler)(&server.as_worker()->context, &req, &resp);
}

void push_samples(fuzz::FuzzServer& server, const fuzz::FuzzRequest& in) {
  v1::PushSamplesRequest req;
  if (!in.parse(&req)) return;
  if (req.batch().lease_id() == fuzz::kLivePlaceholder) use_live_lease(server, req.mutable_batch());
  auto stub = v1::WorkerService::NewStub(server.channel());
  grpc::ClientContext context;
  context.AddMetadata("authorization", "Bearer " + server.worker_token());
  auto stream = stub->PushSamples(&context);
  v1::PushSamplesResponse ack;
  for (int i = 0; i < 2 && stream->Write(req) && stream->Read(&ack); ++i) {
  }
  stream->WritesDone();
  while (stream->Read(&ack)) {
  }
  (void)stream->Finish();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzServer& server = fuzz::FuzzServer::get();
  const fuzz::FuzzRequest in(data, size, 7);
  switch (in.rpc) {
    case 0:
      call<v1::AcquireJobRequest, v1::AcquireJobResponse>(server, in, &WorkerServiceImpl::AcquireJob);
      break;
    case 1:
      call<v1::HeartbeatRequest, v1::HeartbeatResponse>(server, in, &WorkerServiceImpl::Heartbeat);
      break;
    case 2:
      push_samples(server, in);
      break;
    case 3:
      call<v1::SaveCheckpointRequest, v1::SaveCheckpointResponse>(server, in, &WorkerServiceImpl::SaveCheckpoint);
      break;
    case 4:
      call<v1::AppendLogRequest, v1::AppendLogResponse>(server, in, &WorkerServiceImpl::AppendLog);
      break;
    case 5:
      call<v1::CompleteJobRequest, v1::Run>(server, in, &WorkerServiceImpl::CompleteJob);
      break;
    case 6:
      call<v1::FailJobRequest, v1::Run>(server, in, &WorkerServiceImpl::FailJob);
      break;
    default:
      break;
  }
  return 0;
}
