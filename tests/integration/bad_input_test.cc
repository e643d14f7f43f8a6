// Bad input through the API gets the right gRPC status and a message naming
// the field or rule, and changes nothing stored (docs/architecture.md, security
// and errors).
#include <gtest/gtest.h>

#include "engine/common/version.h"
#include "engine/case/case_loader.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "tests/integration/service_harness.h"
#include "client/grpc_channel.h"

namespace seaprop::testing {
namespace {

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    case_id_ = service_.create_case(source_path("examples/dtc_calm.yaml"));
    ASSERT_TRUE(load_case_file(source_path("examples/dtc_calm.yaml"), &spec_, nullptr).is_ok());
  }
  int case_count() {
    v1::ListCasesResponse cases;
    EXPECT_TRUE(service_.client().list_cases({}, &cases).ok());
    return cases.cases_size();
  }
  int run_count() {
    v1::ListRunsResponse runs;
    EXPECT_TRUE(service_.client().list_runs({}, &runs).ok());
    return runs.runs_size();
  }
  ServiceHarness service_;
  std::int64_t case_id_ = 0;
  v1::CaseSpec spec_;
};

TEST_F(BadInput, InvalidCaseIsRefusedNamingTheFieldAndNotStored) {
  spec_.set_name("broken");
  spec_.mutable_propeller()->set_diameter_m(-0.14);
  v1::Case stored;
  const grpc::Status status = service_.client().create_case(spec_, &stored);
  EXPECT_EQ(status.error_code(), grpc::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("propeller.diameter_m"), std::string::npos) << status.error_message();
  EXPECT_EQ(case_count(), 1);
}

TEST_F(BadInput, BadOverrideIsRefusedNamingTheFieldAndNoRunIsQueued) {
  v1::SubmitRunRequest request;
  request.set_case_id(case_id_);
  request.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  request.add_overrides("propeller.diameter_m=-0.14");
  v1::Run run;
  const grpc::Status status = service_.client().submit_run(request, &run);
  EXPECT_EQ(status.error_code(), grpc::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("propeller.diameter_m"), std::string::npos) << status.error_message();
  EXPECT_EQ(run_count(), 0);
}

TEST_F(BadInput, UnknownRunIsNotFoundAndTheCliExitsWithCode6) {
  v1::Run run;
  EXPECT_EQ(service_.client().get_run(987654, &run).error_code(), grpc::NOT_FOUND);
  std::string out, err;
  EXPECT_EQ(service_.run_cli({"show", "987654"}, &out, &err), 6);
  EXPECT_NE(err.find("NOT_FOUND"), std::string::npos) << err;
}

TEST_F(BadInput, MissingTokenIsUnauthenticatedAndWrongRoleIsPermissionDenied) {
  client::SeapropClient anonymous(service_.client_config(""));
  v1::ListRunsResponse runs;
  EXPECT_EQ(anonymous.list_runs({}, &runs).error_code(), grpc::UNAUTHENTICATED);

  client::SeapropClient as_worker(service_.client_config(service_.worker_token()));
  v1::SubmitRunRequest submit;
  submit.set_case_id(case_id_);
  submit.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  v1::Run run;
  EXPECT_EQ(as_worker.submit_run(submit, &run).error_code(), grpc::PERMISSION_DENIED);

  auto stub = v1::WorkerService::NewStub(client::make_channel(service_.client_config("")));
  grpc::ClientContext context;
  client::prepare_context(context, service_.user_token(), 5000);
  v1::AcquireJobRequest acquire;
  acquire.set_worker_id("intruder");
  acquire.add_models("ad");
  v1::AcquireJobResponse job;
  EXPECT_EQ(stub->AcquireJob(&context, acquire, &job).error_code(), grpc::PERMISSION_DENIED);
  EXPECT_EQ(run_count(), 0);
}

TEST_F(BadInput, OversizedBatchIsResourceExhaustedNamingTheLimitAndStoresNothing) {
  const std::int64_t run_id = service_.submit(case_id_);
  auto stub = v1::WorkerService::NewStub(client::make_channel(service_.client_config("")));
  v1::AcquireJobResponse job;
  {
    grpc::ClientContext context;
    client::prepare_context(context, service_.worker_token(), 10000);
    v1::AcquireJobRequest acquire;
    acquire.set_worker_id("test");
    acquire.add_models("ad");
    acquire.set_physics_version(seaprop::kPhysicsVersion);
    acquire.set_wait_ms(2000);
    ASSERT_TRUE(stub->AcquireJob(&context, acquire, &job).ok());
    ASSERT_TRUE(job.has_job());
    ASSERT_EQ(job.lease().run_id(), run_id);
  }
  grpc::ClientContext context;
  client::prepare_context(context, service_.worker_token(), 10000);
  auto stream = stub->PushSamples(&context);
  v1::PushSamplesRequest push;
  push.add_channels()->set_name("thrust");
  auto* batch = push.mutable_batch();
  batch->set_run_id(run_id);
  batch->set_lease_id(job.lease().lease_id());
  batch->set_first_step(0);
  batch->set_channel_count(1);
  const int rows = 20001;  // server default limits.batch_samples = 20000
  for (int i = 0; i < rows; ++i) {
    batch->add_times_s(i * 0.01);
    batch->add_values(1.0);
  }
  stream->Write(push);
  stream->WritesDone();
  v1::PushSamplesResponse ack;
  EXPECT_FALSE(stream->Read(&ack));
  const grpc::Status status = stream->Finish();
  EXPECT_EQ(status.error_code(), grpc::RESOURCE_EXHAUSTED);
  EXPECT_NE(status.error_message().find("batch_samples"), std::string::npos) << status.error_message();
  EXPECT_EQ(service_.get_run(run_id).stored_steps(), 0);
}

TEST_F(BadInput, HullGeometryMustBeAnUploadedArtifactAndNothingIsStoredOtherwise) {
  spec_.set_name("with motions");
  v1::StlHull* stl = spec_.mutable_motions()->mutable_geometry()->mutable_stl();
  spec_.mutable_motions()->set_mode(v1::MOTIONS_STRIP_THEORY);
  stl->set_scale_ratio(59.407);
  stl->set_path("hull.stl.gz");
  v1::Case stored;
  grpc::Status status = service_.client().create_case(spec_, &stored);
  EXPECT_EQ(status.error_code(), grpc::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("motions.geometry.stl.path"), std::string::npos) << status.error_message();

  stl->set_artifact_sha256(std::string(64, 'a'));
  status = service_.client().create_case(spec_, &stored);
  EXPECT_EQ(status.error_code(), grpc::FAILED_PRECONDITION);
  EXPECT_NE(status.error_message().find("motions.geometry.stl.artifact_sha256"), std::string::npos)
      << status.error_message();
  status = service_.client().update_case(case_id_, spec_, &stored);
  EXPECT_EQ(status.error_code(), grpc::FAILED_PRECONDITION);
  EXPECT_EQ(case_count(), 1);
  v1::GetCaseRequest request;
  request.set_case_id(case_id_);
  v1::Case found;
  ASSERT_TRUE(service_.client().get_case(request, &found).ok());
  EXPECT_EQ(found.latest_revision(), 1);
}

}  // namespace
}  // namespace seaprop::testing
