#include "server/service/case_service_impl.h"

#include <google/protobuf/util/json_util.h>

#include <charconv>

#include "engine/case/case_validation.h"
#include "server/service/proto_convert.h"
#include "server/storage/case_store.h"

namespace seaprop::server {

Status check_case_spec(const v1::CaseSpec& spec, const Limits& limits) {
  const auto bytes = static_cast<int64_t>(spec.ByteSizeLong());
  if (bytes > limits.case_bytes) {
    return Status::resource_exhausted("limits.case_bytes: the case is " + std::to_string(bytes) + " bytes, limit " +
                                      std::to_string(limits.case_bytes));
  }
  std::vector<FieldError> errors = validate_case(spec);
  if (!errors.empty()) return Status::invalid_argument(join_errors(errors));
  return Status::ok();
}

// The hull geometry a stored case refers to must be readable by any worker:
// an uploaded artifact, never a path on the submitting machine.
Status check_case_artifacts(Connection& c, const v1::CaseSpec& spec) {
  if (!spec.motions().geometry().has_stl()) return Status::ok();
  const v1::StlHull& stl = spec.motions().geometry().stl();
  if (stl.file_case() == v1::StlHull::kPath) {
    return Status::invalid_argument(
        "motions.geometry.stl.path: a file on the client cannot be read by the workers; upload it and set "
        "motions.geometry.stl.artifact_sha256 (seaprop case create|update does this for a local path)");
  }
  ASSIGN_OR_RETURN(auto exists, artifact_exists(c, stl.artifact_sha256()));
  if (!exists) {
    return Status::failed_precondition("motions.geometry.stl.artifact_sha256: no artifact " + stl.artifact_sha256() +
                                       " is stored; upload it first (UploadArtifact)");
  }
  return Status::ok();
}

std::string spec_to_json(const v1::CaseSpec& spec) {
  std::string out;
  google::protobuf::util::JsonPrintOptions opts;
  opts.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(spec, &out, opts);
  return out;
}

Result<int64_t> parse_page_token(const std::string& token) {
  if (token.empty()) return int64_t{0};
  int64_t v = 0;
  auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size() || v <= 0) {
    return Status::invalid_argument("page_token: not a token returned by this server, got '" + token + "'");
  }
  return v;
}

int page_size(int requested, const Limits& limits) {
  if (requested <= 0) return limits.default_page_size;
  return std::min(requested, limits.max_page_size);
}

grpc::Status CaseServiceImpl::CreateCase(grpc::ServerContext* ctx, const v1::CreateCaseRequest* req, v1::Case* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  Status s = check_case_spec(req->spec(), state_.config.limits);
  if (!s.is_ok()) return to_grpc(s);
  const std::string bytes = req->spec().SerializeAsString(), json = spec_to_json(req->spec());
  s = state_.db->write([&](Connection& c) {
    RETURN_IF_ERROR(check_case_artifacts(c, req->spec()));
    ASSIGN_OR_RETURN(auto r, create_case(c, req->spec().name(), bytes, json, now_ms()));
    to_proto(r, resp);
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status CaseServiceImpl::UpdateCase(grpc::ServerContext* ctx, const v1::UpdateCaseRequest* req, v1::Case* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  Status s = check_case_spec(req->spec(), state_.config.limits);
  if (!s.is_ok()) return to_grpc(s);
  const std::string bytes = req->spec().SerializeAsString(), json = spec_to_json(req->spec());
  s = state_.db->write([&](Connection& c) {
    RETURN_IF_ERROR(check_case_artifacts(c, req->spec()));
    ASSIGN_OR_RETURN(auto r, add_revision(c, req->case_id(), bytes, json, now_ms()));
    to_proto(r, resp);
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status CaseServiceImpl::GetCase(grpc::ServerContext* ctx, const v1::GetCaseRequest* req, v1::Case* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  if ((req->case_id() > 0) == !req->name().empty()) {
    return to_grpc(Status::invalid_argument("case_id, name: exactly one must be set"));
  }
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, load_case(c, req->case_id(), req->name(), req->revision()));
    to_proto(r, resp);
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status CaseServiceImpl::ListCases(grpc::ServerContext* ctx, const v1::ListCasesRequest* req,
                                        v1::ListCasesResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  auto before = parse_page_token(req->page_token());
  if (!before.is_ok()) return to_grpc(before.status());
  const int limit = page_size(req->page_size(), state_.config.limits);
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, list_cases(c, req->name_prefix(), *before, limit + 1));
    for (size_t i = 0; i < r.size() && static_cast<int>(i) < limit; ++i) to_proto(r[i], resp->add_cases());
    if (static_cast<int>(r.size()) > limit) resp->set_next_page_token(std::to_string(r[limit - 1].id));
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status CaseServiceImpl::UploadArtifact(grpc::ServerContext* ctx, const v1::UploadArtifactRequest* req,
                                             v1::UploadArtifactResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  const auto size = static_cast<int64_t>(req->content().size());
  if (size > state_.config.limits.artifact_bytes) {
    return to_grpc(Status::resource_exhausted("limits.artifact_bytes: the artifact is " + std::to_string(size) +
                                              " bytes, limit " + std::to_string(state_.config.limits.artifact_bytes)));
  }
  if (req->media_type().size() > 128) return to_grpc(Status::invalid_argument("media_type: must be <= 128 characters"));
  const std::string sha = sha256_hex(req->content());
  if (!req->expected_sha256().empty() && req->expected_sha256() != sha) {
    return to_grpc(Status::invalid_argument("expected_sha256: content hashes to " + sha + ", got " + req->expected_sha256()));
  }
  Status s = state_.db->write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, put_artifact(c, sha, req->media_type(), req->content(), now_ms()));
    resp->set_already_existed(r);
    return Status::ok();
  });
  resp->set_sha256(sha);
  resp->set_size_bytes(size);
  return to_grpc(s);
}

grpc::Status CaseServiceImpl::GetArtifact(grpc::ServerContext* ctx, const v1::GetArtifactRequest* req,
                                          v1::GetArtifactResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser, Role::kWorker}); !a.ok()) return a;
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, load_artifact(c, req->sha256()));
    resp->set_sha256(r.sha256);
    resp->set_media_type(r.media_type);
    resp->set_content(std::move(r.content));
    return Status::ok();
  });
  return to_grpc(s);
}

}  // namespace seaprop::server
