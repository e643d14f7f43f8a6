// The fixture of the service tests: the three gRPC services over an
// in-process channel (no network) on a temporary database, with a user and a
// worker token and helpers to create cases, submit runs and lease them.
// Metrics are on as in a server with metrics.listen (the services count into
// metrics_, the RPC interceptor times every call); no HTTP port.
#pragma once

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "engine/case/case_loader.h"
#include "engine/common/version.h"
#include "seaprop/v1/case_service.grpc.pb.h"
#include "seaprop/v1/run_service.grpc.pb.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "server/auth/token_store.h"
#include "server/service/case_service_impl.h"
#include "server/service/run_service_impl.h"
#include "server/service/worker_service_impl.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {

class Services : public ::testing::Test {
 protected:
  explicit Services(QueueOptions queue_options = {})
      : queue_(t_.db(), queue_options), source_(t_.db()), fanout_(source_, FanoutOptions{}),
        metrics_(t_.db(), fanout_), state_{ServerConfig{}, &t_.db(), &queue_, &fanout_}, cases_(state_),
        runs_(state_), workers_(state_) {
    state_.config.limits.batch_samples = 100;
    state_.metrics = &metrics_;
    connect_queue_to_fanout(queue_, fanout_);
    grpc::ServerBuilder b;
    b.RegisterService(&cases_);
    b.RegisterService(&runs_);
    b.RegisterService(&workers_);
    b.experimental().SetInterceptorCreators(metrics_.rpc().interceptor_creators());
    server_ = b.BuildAndStart();
    auto ch = server_->InProcessChannel(grpc::ChannelArguments());
    case_stub_ = v1::CaseService::NewStub(ch);
    run_stub_ = v1::RunService::NewStub(ch);
    worker_stub_ = v1::WorkerService::NewStub(ch);
    user_ = *create_token(t_.db(), Role::kUser, "u");
    worker_ = *create_token(t_.db(), Role::kWorker, "w");
  }
  ~Services() override { server_->Shutdown(); }

  std::unique_ptr<grpc::ClientContext> as(const std::string& token) {
    auto ctx = std::make_unique<grpc::ClientContext>();
    ctx->AddMetadata("authorization", "Bearer " + token);
    return ctx;
  }
  v1::CaseSpec example(const std::string& file) {
    v1::CaseSpec spec;
    Status s = load_case_file(std::string(SEAPROP_SOURCE_DIR) + "/examples/" + file, &spec, nullptr);
    EXPECT_TRUE(s.is_ok()) << s.message();
    return spec;
  }
  // As `seaprop case create` does: a hull STL given by a local path is
  // uploaded and the case refers to the artifact (the server refuses paths).
  void upload_hull(v1::CaseSpec* spec) {
    if (!spec->motions().geometry().has_stl() || spec->motions().geometry().stl().path().empty()) return;
    v1::StlHull* stl = spec->mutable_motions()->mutable_geometry()->mutable_stl();
    std::ifstream in(std::string(SEAPROP_SOURCE_DIR) + "/examples/" + stl->path(), std::ios::binary);
    ASSERT_TRUE(in) << stl->path();
    v1::UploadArtifactRequest upload;
    upload.set_content(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    v1::UploadArtifactResponse uploaded;
    grpc::Status s = case_stub_->UploadArtifact(as(user_).get(), upload, &uploaded);
    ASSERT_TRUE(s.ok()) << s.error_message();
    stl->set_artifact_sha256(uploaded.sha256());
  }
  int64_t create(const std::string& file) {
    v1::CreateCaseRequest req;
    *req.mutable_spec() = example(file);
    upload_hull(req.mutable_spec());
    v1::Case out;
    grpc::Status s = case_stub_->CreateCase(as(user_).get(), req, &out);
    EXPECT_TRUE(s.ok()) << s.error_message();
    return out.id();
  }
  // An "ad" run of the DTC calm-water example, QUEUED.
  v1::Run submit_calm_run() {
    v1::SubmitRunRequest sub;
    sub.set_case_id(create("dtc_calm.yaml"));
    sub.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
    v1::Run run;
    grpc::Status s = run_stub_->SubmitRun(as(user_).get(), sub, &run);
    EXPECT_TRUE(s.ok()) << s.error_message();
    return run;
  }
  // AcquireJob for an "ad" worker of this physics version (no long poll).
  v1::AcquireJobResponse acquire(const std::string& worker_id) {
    v1::AcquireJobRequest acq;
    acq.set_worker_id(worker_id);
    acq.add_models("ad");
    acq.set_physics_version(kPhysicsVersion);
    v1::AcquireJobResponse job;
    grpc::Status s = worker_stub_->AcquireJob(as(worker_).get(), acq, &job);
    EXPECT_TRUE(s.ok()) << s.error_message();
    return job;
  }
  static v1::PushSamplesRequest batch(int64_t run, const std::string& lease, int64_t first, int rows) {
    v1::PushSamplesRequest r;
    auto* b = r.mutable_batch();
    b->set_run_id(run);
    b->set_lease_id(lease);
    b->set_first_step(first);
    b->set_channel_count(2);
    for (int i = 0; i < rows; ++i) {
      b->add_times_s(0.01 * static_cast<double>(first + i));
      b->add_values(static_cast<double>(first + i));
      b->add_values(-static_cast<double>(first + i));
    }
    return r;
  }

  testing::TempDatabase t_;
  JobQueue queue_;
  DatabaseSampleSource source_;
  SampleFanout fanout_;
  ServerMetrics metrics_;
  ServerState state_;
  CaseServiceImpl cases_;
  RunServiceImpl runs_;
  WorkerServiceImpl workers_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<v1::CaseService::Stub> case_stub_;
  std::unique_ptr<v1::RunService::Stub> run_stub_;
  std::unique_ptr<v1::WorkerService::Stub> worker_stub_;
  std::string user_, worker_;
};

}  // namespace seaprop::server
