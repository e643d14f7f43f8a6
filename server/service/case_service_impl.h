// CaseServiceImpl: the thin gRPC layer of CaseService (see case_service.proto):
// checks the role and the limits, validates with the engine's
// validate_case(), and calls the case store.
#pragma once

#include "seaprop/v1/case_service.grpc.pb.h"
#include "server/service/server_state.h"

namespace seaprop::server {

class CaseServiceImpl final : public v1::CaseService::Service {
 public:
  explicit CaseServiceImpl(ServerState& state) : state_(state) {}

  grpc::Status CreateCase(grpc::ServerContext*, const v1::CreateCaseRequest*, v1::Case*) override;
  grpc::Status UpdateCase(grpc::ServerContext*, const v1::UpdateCaseRequest*, v1::Case*) override;
  grpc::Status GetCase(grpc::ServerContext*, const v1::GetCaseRequest*, v1::Case*) override;
  grpc::Status ListCases(grpc::ServerContext*, const v1::ListCasesRequest*, v1::ListCasesResponse*) override;
  grpc::Status UploadArtifact(grpc::ServerContext*, const v1::UploadArtifactRequest*, v1::UploadArtifactResponse*) override;
  grpc::Status GetArtifact(grpc::ServerContext*, const v1::GetArtifactRequest*, v1::GetArtifactResponse*) override;

 private:
  ServerState& state_;
};

// The size limit and validate_case() for a spec; INVALID_ARGUMENT lists
// every field error, one per line.
Status check_case_spec(const v1::CaseSpec& spec, const Limits& limits);
// protobuf JSON mapping with the proto field names.
std::string spec_to_json(const v1::CaseSpec& spec);
// Parses "key=value" page tokens etc.: a decimal id or 0 for "".
Result<int64_t> parse_page_token(const std::string& token);
int page_size(int requested, const Limits& limits);

}  // namespace seaprop::server
