// Fuzzes RunService's unary handlers (server/service/run_service_impl.cc,
// run_submission.cc) with requests of any bytes from a user: SubmitRun,
// SubmitStudy, GetRun, ListRuns, CancelRun, GetSeries, GetSummary, GetLog,
// CompareRuns, GetStudy (fuzz/service_request.h for the input). Case 1 is
// the DTC calm-water example and run 1 is RUNNING with ten samples of two channels
// (FuzzServer), so submissions and queries reach their checks. An accepted
// submission must have stored only valid resolved specs
// (FuzzServer::check_stored_run). WatchRun is not fuzzed: its stream stays
// open while the run is live, by design.
#include "fuzz/service_fuzz_fixture.h"
#include "fuzz/service_request.h"

using namespace seaprop;
using namespace seaprop::server;

namespace {

template <typename Request, typename Response, typename Handler>
void call(fuzz::FuzzServer& server, const fuzz::FuzzRequest& in, Handler handler) {
  Request req;
  Response resp;
  if (in.parse(&req)) (void)(server.runs().*handler)(&server.as_user()->context, &req, &resp);
}

void submit_run(fuzz::FuzzServer& server, const fuzz::FuzzRequest& in) {
  v1::SubmitRunRequest req;
  v1::Run resp;
  if (in.parse(&req) && server.runs().SubmitRun(&server.as_user()->context, &req, &resp).ok()) {
    server.check_stored_run(resp.id());
  }
}

void submit_study(fuzz::FuzzServer& server, const fuzz::FuzzRequest& in) {
  v1::SubmitStudyRequest req;
  v1::SubmitStudyResponse resp;
  if (in.parse(&req) && server.runs().SubmitStudy(&server.as_user()->context, &req, &resp).ok()) {
    for (const v1::Run& run : resp.runs()) server.check_stored_run(run.id());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzServer& server = fuzz::FuzzServer::get();
  const fuzz::FuzzRequest in(data, size, 10);
  switch (in.rpc) {
    case 0:
      submit_run(server, in);
      break;
    case 1:
      submit_study(server, in);
      break;
    case 2:
      call<v1::GetRunRequest, v1::Run>(server, in, &RunServiceImpl::GetRun);
      break;
    case 3:
      call<v1::ListRunsRequest, v1::ListRunsResponse>(server, in, &RunServiceImpl::ListRuns);
      break;
    case 4:
      call<v1::CancelRunRequest, v1::Run>(server, in, &RunServiceImpl::CancelRun);
      break;
    case 5:
      call<v1::GetSeriesRequest, v1::GetSeriesResponse>(server, in, &RunServiceImpl::GetSeries);
      break;
    case 6:
      call<v1::GetSummaryRequest, v1::GetSummaryResponse>(server, in, &RunServiceImpl::GetSummary);
      break;
    case 7:
      call<v1::GetLogRequest, v1::GetLogResponse>(server, in, &RunServiceImpl::GetLog);
      break;
    case 8:
      call<v1::CompareRunsRequest, v1::CompareRunsResponse>(server, in, &RunServiceImpl::CompareRuns);
      break;
    case 9:
      call<v1::GetStudyRequest, v1::GetStudyResponse>(server, in, &RunServiceImpl::GetStudy);
      break;
    default:
      break;
  }
  return 0;
}
