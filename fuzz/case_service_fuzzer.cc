// Fuzzes CaseService's handlers (server/service/case_service_impl.cc) with
// requests of any bytes from a user: CreateCase, UpdateCase, GetCase,
// ListCases, UploadArtifact, GetArtifact (fuzz/service_request.h for the
// input). An accepted CreateCase or UpdateCase must have stored a spec that
// is within limits.case_bytes and valid (FuzzServer::check_stored_case).
#include "fuzz/service_fuzz_fixture.h"
#include "fuzz/service_request.h"

using namespace seaprop;
using namespace seaprop::server;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzServer& server = fuzz::FuzzServer::get();
  const fuzz::FuzzRequest in(data, size, 6);
  CaseServiceImpl& cases = server.cases();
  switch (in.rpc) {
    case 0: {
      v1::CreateCaseRequest req;
      v1::Case resp;
      if (in.parse(&req) && cases.CreateCase(&server.as_user()->context, &req, &resp).ok()) {
        server.check_stored_case(resp.id(), resp.revision());
      }
      break;
    }
    case 1: {
      v1::UpdateCaseRequest req;
      v1::Case resp;
      if (in.parse(&req) && cases.UpdateCase(&server.as_user()->context, &req, &resp).ok()) {
        server.check_stored_case(resp.id(), resp.revision());
      }
      break;
    }
    case 2: {
      v1::GetCaseRequest req;
      v1::Case resp;
      if (in.parse(&req)) (void)cases.GetCase(&server.as_user()->context, &req, &resp);
      break;
    }
    case 3: {
      v1::ListCasesRequest req;
      v1::ListCasesResponse resp;
      if (in.parse(&req)) (void)cases.ListCases(&server.as_user()->context, &req, &resp);
      break;
    }
    case 4: {
      v1::UploadArtifactRequest req;
      v1::UploadArtifactResponse resp;
      if (in.parse(&req)) (void)cases.UploadArtifact(&server.as_user()->context, &req, &resp);
      break;
    }
    case 5: {
      v1::GetArtifactRequest req;
      v1::GetArtifactResponse resp;
      if (in.parse(&req)) (void)cases.GetArtifact(&server.as_user()->context, &req, &resp);
      break;
    }
    default:
      break;
  }
  return 0;
}
