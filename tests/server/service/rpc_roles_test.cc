// Every RPC of the three services checks its caller (issue 15, item 6): no
// token or a revoked one is UNAUTHENTICATED, the other role's token is
// PERMISSION_DENIED, and the allowed role gets past the check. The table
// must name every method of the services' descriptors, so that a new RPC
// without its entry fails here.
#include <google/protobuf/descriptor.h>

#include <functional>
#include <map>
#include <set>

#include "tests/server/service/services_fixture.h"

namespace seaprop::server {
namespace {

class RpcRoles : public Services {
 protected:
  // One call of an RPC with an empty request under `context`.
  using Call = std::function<grpc::StatusCode(grpc::ClientContext*)>;
  struct Entry {
    std::set<Role> allowed;
    Call call;
  };

  std::map<std::string, Entry> calls() {
    using namespace v1;
    using Ctx = grpc::ClientContext;
    auto* cs = case_stub_.get();
    auto* rs = run_stub_.get();
    auto* ws = worker_stub_.get();
    const std::set<Role> user{Role::kUser}, worker{Role::kWorker}, both{Role::kUser, Role::kWorker};
    std::map<std::string, Entry> table;
    auto add = [&](const std::string& name, std::set<Role> allowed, auto invoke) {
      table[name] = {std::move(allowed), [invoke](Ctx* ctx) { return invoke(ctx).error_code(); }};
    };
    add("CreateCase", user, [cs](Ctx* c) { Case r; return cs->CreateCase(c, {}, &r); });
    add("UpdateCase", user, [cs](Ctx* c) { Case r; return cs->UpdateCase(c, {}, &r); });
    add("GetCase", user, [cs](Ctx* c) { Case r; return cs->GetCase(c, {}, &r); });
    add("ListCases", user, [cs](Ctx* c) { ListCasesResponse r; return cs->ListCases(c, {}, &r); });
    add("UploadArtifact", user, [cs](Ctx* c) { UploadArtifactResponse r; return cs->UploadArtifact(c, {}, &r); });
    add("GetArtifact", both, [cs](Ctx* c) { GetArtifactResponse r; return cs->GetArtifact(c, {}, &r); });
    add("SubmitRun", user, [rs](Ctx* c) { v1::Run r; return rs->SubmitRun(c, {}, &r); });
    add("SubmitStudy", user, [rs](Ctx* c) { SubmitStudyResponse r; return rs->SubmitStudy(c, {}, &r); });
    add("GetRun", user, [rs](Ctx* c) { v1::Run r; return rs->GetRun(c, {}, &r); });
    add("ListRuns", user, [rs](Ctx* c) { ListRunsResponse r; return rs->ListRuns(c, {}, &r); });
    add("CancelRun", user, [rs](Ctx* c) { v1::Run r; return rs->CancelRun(c, {}, &r); });
    add("GetSeries", user, [rs](Ctx* c) { GetSeriesResponse r; return rs->GetSeries(c, {}, &r); });
    add("GetSummary", user, [rs](Ctx* c) { GetSummaryResponse r; return rs->GetSummary(c, {}, &r); });
    add("GetLog", user, [rs](Ctx* c) { GetLogResponse r; return rs->GetLog(c, {}, &r); });
    add("CompareRuns", user, [rs](Ctx* c) { CompareRunsResponse r; return rs->CompareRuns(c, {}, &r); });
    add("GetStudy", user, [rs](Ctx* c) { GetStudyResponse r; return rs->GetStudy(c, {}, &r); });
    add("WatchRun", user, [rs](Ctx* c) {
      auto reader = rs->WatchRun(c, {});
      WatchRunResponse r;
      while (reader->Read(&r)) {
      }
      return reader->Finish();
    });
    add("AcquireJob", worker, [ws](Ctx* c) { AcquireJobResponse r; return ws->AcquireJob(c, {}, &r); });
    add("Heartbeat", worker, [ws](Ctx* c) { HeartbeatResponse r; return ws->Heartbeat(c, {}, &r); });
    add("PushSamples", worker, [ws](Ctx* c) {
      auto stream = ws->PushSamples(c);
      stream->WritesDone();
      PushSamplesResponse r;
      while (stream->Read(&r)) {
      }
      return stream->Finish();
    });
    add("SaveCheckpoint", worker, [ws](Ctx* c) { SaveCheckpointResponse r; return ws->SaveCheckpoint(c, {}, &r); });
    add("CompleteJob", worker, [ws](Ctx* c) { v1::Run r; return ws->CompleteJob(c, {}, &r); });
    add("FailJob", worker, [ws](Ctx* c) { v1::Run r; return ws->FailJob(c, {}, &r); });
    add("AppendLog", worker, [ws](Ctx* c) { AppendLogResponse r; return ws->AppendLog(c, {}, &r); });
    return table;
  }

  std::unique_ptr<grpc::ClientContext> context(const std::string* token) {
    auto ctx = token ? as(*token) : std::make_unique<grpc::ClientContext>();
    ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    return ctx;
  }
};

TEST_F(RpcRoles, EveryRpcRefusesAMissingOrRevokedTokenAndTheOtherRole) {
  auto table = calls();
  std::set<std::string> methods;
  for (const char* name : {"seaprop.v1.CaseService", "seaprop.v1.RunService", "seaprop.v1.WorkerService"}) {
    const auto* service = google::protobuf::DescriptorPool::generated_pool()->FindServiceByName(name);
    ASSERT_NE(service, nullptr) << name;
    for (int i = 0; i < service->method_count(); ++i) methods.insert(service->method(i)->name());
  }
  std::set<std::string> covered;
  for (const auto& [name, entry] : table) covered.insert(name);
  EXPECT_EQ(covered, methods) << "every RPC needs its row in this test";

  const std::string revoked = *create_token(t_.db(), Role::kUser, "gone");
  const auto tokens = *list_tokens(t_.db());
  ASSERT_TRUE(revoke_token(t_.db(), tokens.back().id).is_ok());

  for (const auto& [name, entry] : table) {
    const Call& call = entry.call;
    EXPECT_EQ(call(context(nullptr).get()), grpc::StatusCode::UNAUTHENTICATED) << name << ", no token";
    EXPECT_EQ(call(context(&revoked).get()), grpc::StatusCode::UNAUTHENTICATED) << name << ", revoked token";
    for (const auto& [role, token] : {std::pair{Role::kUser, &user_}, std::pair{Role::kWorker, &worker_}}) {
      const grpc::StatusCode code = call(context(token).get());
      if (entry.allowed.count(role)) {
        EXPECT_NE(code, grpc::StatusCode::UNAUTHENTICATED) << name << " as " << role_name(role);
        EXPECT_NE(code, grpc::StatusCode::PERMISSION_DENIED) << name << " as " << role_name(role);
      } else {
        EXPECT_EQ(code, grpc::StatusCode::PERMISSION_DENIED) << name << " as " << role_name(role);
      }
    }
  }
}

}  // namespace
}  // namespace seaprop::server
