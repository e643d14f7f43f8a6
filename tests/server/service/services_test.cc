// The gRPC services over an in-process channel (no network): status codes
// for bad input, and one run's path submit -> lease -> push -> watch -> done.
#include <thread>

#include "tests/server/service/services_fixture.h"
#include "worker/engine_backend.h"
#include "worker/job_runner.h"
#include "worker/synthetic_backend.h"

namespace seaprop::server {
namespace {

TEST_F(Services, MissingTokenIsUnauthenticatedAndWrongRoleIsPermissionDenied) {
  v1::ListCasesResponse list;
  grpc::ClientContext bare;
  EXPECT_EQ(case_stub_->ListCases(&bare, {}, &list).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(case_stub_->ListCases(as("sp_nope").get(), {}, &list).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(case_stub_->ListCases(as(worker_).get(), {}, &list).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  v1::AcquireJobRequest acq;
  acq.set_worker_id("w");
  v1::AcquireJobResponse job;
  EXPECT_EQ(worker_stub_->AcquireJob(as(user_).get(), acq, &job).error_code(), grpc::StatusCode::PERMISSION_DENIED);
}

TEST_F(Services, AcquireJobNamesAMissingPhysicsVersionOrAnOversizedEngineVersion) {
  v1::AcquireJobRequest acq;
  acq.set_worker_id("w");
  acq.add_models("ad");
  v1::AcquireJobResponse job;
  grpc::Status status = worker_stub_->AcquireJob(as(worker_).get(), acq, &job);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("physics_version: must be >= 1"), std::string::npos) << status.error_message();
  acq.set_physics_version(kPhysicsVersion);
  acq.set_engine_version(std::string(257, 'v'));
  status = worker_stub_->AcquireJob(as(worker_).get(), acq, &job);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("engine_version"), std::string::npos) << status.error_message();
}

TEST_F(Services, InvalidCaseIsRejectedNamingTheFieldAndNothingIsStored) {
  v1::CreateCaseRequest req;
  *req.mutable_spec() = example("dtc_calm.yaml");
  req.mutable_spec()->mutable_propeller()->set_diameter_m(-0.14);
  v1::Case out;
  grpc::Status s = case_stub_->CreateCase(as(user_).get(), req, &out);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("propeller.diameter_m"), std::string::npos) << s.error_message();
  v1::ListCasesResponse list;
  ASSERT_TRUE(case_stub_->ListCases(as(user_).get(), {}, &list).ok());
  EXPECT_EQ(list.cases_size(), 0);
}

TEST_F(Services, UnknownRunIsNotFoundAndBadOverrideIsInvalid) {
  v1::GetRunRequest get;
  get.set_run_id(999);
  v1::Run run;
  EXPECT_EQ(run_stub_->GetRun(as(user_).get(), get, &run).error_code(), grpc::StatusCode::NOT_FOUND);
  v1::SubmitRunRequest sub;
  sub.set_case_id(create("dtc_calm.yaml"));
  sub.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  sub.add_overrides("propeller.diameter_m=-1");
  grpc::Status s = run_stub_->SubmitRun(as(user_).get(), sub, &run);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("propeller.diameter_m"), std::string::npos) << s.error_message();
  v1::ListRunsResponse list;
  ASSERT_TRUE(run_stub_->ListRuns(as(user_).get(), {}, &list).ok());
  EXPECT_EQ(list.runs_size(), 0);
}

// The model is the API's ModelKind enum; a value this server does not know
// (a newer client's) is refused naming the field, and nothing is stored.
TEST_F(Services, AnUnknownModelKindIsInvalidAndTheRunsRecordNamesTheModel) {
  v1::SubmitRunRequest sub;
  sub.set_case_id(create("dtc_calm.yaml"));
  sub.set_model(static_cast<v1::ModelKind>(7));
  v1::Run run;
  grpc::Status s = run_stub_->SubmitRun(as(user_).get(), sub, &run);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("model: must be MODEL_KIND_ACTUATOR_DISK or MODEL_KIND_BLADE_RESOLVED, got 7"),
            std::string::npos)
      << s.error_message();
  v1::ListRunsResponse list;
  ASSERT_TRUE(run_stub_->ListRuns(as(user_).get(), {}, &list).ok());
  EXPECT_EQ(list.runs_size(), 0);

  sub.set_model(v1::MODEL_KIND_BLADE_RESOLVED);
  ASSERT_TRUE(run_stub_->SubmitRun(as(user_).get(), sub, &run).ok());
  EXPECT_EQ(run.model(), "blade");
  sub.clear_model();  // UNSPECIFIED: the actuator disk
  ASSERT_TRUE(run_stub_->SubmitRun(as(user_).get(), sub, &run).ok());
  EXPECT_EQ(run.model(), "ad");
}

TEST_F(Services, SubmitLeasePushWatchCompleteDeliversEveryStepOnce) {
  v1::SubmitRunRequest sub;
  sub.set_case_id(create("dtc_calm.yaml"));
  sub.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  v1::Run run;
  ASSERT_TRUE(run_stub_->SubmitRun(as(user_).get(), sub, &run).ok());

  std::vector<int64_t> seen;
  v1::RunState final_state = v1::RUN_STATE_UNSPECIFIED;
  std::thread watcher([&] {
    v1::WatchRunRequest w;
    w.set_run_id(run.id());
    auto ctx = as(user_);
    auto reader = run_stub_->WatchRun(ctx.get(), w);
    v1::WatchRunResponse msg;
    while (reader->Read(&msg)) {
      if (msg.has_samples()) {
        for (int i = 0; i < msg.samples().times_s_size(); ++i) seen.push_back(msg.samples().first_step() + i);
      }
      if (msg.has_final()) final_state = msg.final().state();
    }
    EXPECT_TRUE(reader->Finish().ok());
  });

  v1::AcquireJobRequest acq;
  acq.set_worker_id("w1");
  acq.add_models("ad");
  acq.set_physics_version(kPhysicsVersion);
  acq.set_wait_ms(2000);
  v1::AcquireJobResponse job;
  ASSERT_TRUE(worker_stub_->AcquireJob(as(worker_).get(), acq, &job).ok());
  ASSERT_TRUE(job.has_job());
  EXPECT_EQ(job.lease().run_id(), run.id());
  EXPECT_EQ(job.spec().model().kind(), v1::MODEL_KIND_ACTUATOR_DISK);
  const std::string lease = job.lease().lease_id();

  auto ctx = as(worker_);
  auto stream = worker_stub_->PushSamples(ctx.get());
  v1::PushSamplesRequest first = batch(run.id(), lease, 0, 50);
  auto* c0 = first.add_channels();
  c0->set_name("thrust_n");
  first.add_channels()->set_name("torque_nm");
  v1::PushSamplesResponse ack;
  ASSERT_TRUE(stream->Write(first) && stream->Read(&ack));
  EXPECT_EQ(ack.durable_steps(), 50);
  ASSERT_TRUE(stream->Write(batch(run.id(), lease, 30, 50)) && stream->Read(&ack));  // overlapping resend
  EXPECT_EQ(ack.durable_steps(), 80);
  EXPECT_EQ(ack.duplicate_rows(), 20);
  ASSERT_TRUE(stream->Write(batch(run.id(), lease, 80, 40)) && stream->Read(&ack));
  EXPECT_EQ(ack.durable_steps(), 120);
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());

  v1::CompleteJobRequest done;
  done.set_run_id(run.id());
  done.set_lease_id(lease);
  done.set_summary_json("{\"thrust_n\":{\"mean\":12.5}}");
  done.set_final_steps(120);
  v1::Run finished;
  ASSERT_TRUE(worker_stub_->CompleteJob(as(worker_).get(), done, &finished).ok());
  watcher.join();
  EXPECT_EQ(final_state, v1::SUCCEEDED);
  ASSERT_EQ(seen.size(), 120u);
  for (size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], static_cast<int64_t>(i));

  v1::GetSeriesRequest sr;
  sr.set_run_id(run.id());
  sr.add_channels("torque_nm");
  sr.set_max_points(10);
  v1::GetSeriesResponse series;
  ASSERT_TRUE(run_stub_->GetSeries(as(user_).get(), sr, &series).ok());
  EXPECT_TRUE(series.decimated());
  EXPECT_LE(series.times_s_size(), 10);
  EXPECT_EQ(*std::min_element(series.values().begin(), series.values().end()), -119.0);
  EXPECT_EQ(*std::max_element(series.values().begin(), series.values().end()), 0.0);
}

TEST_F(Services, OversizedBatchAndGapGetTheirCodes) {
  const v1::Run run = submit_calm_run();
  const v1::AcquireJobResponse job = acquire("w1");
  ASSERT_TRUE(job.has_job());
  auto push = [&](v1::PushSamplesRequest r) {
    r.add_channels()->set_name("a");
    r.add_channels()->set_name("b");
    auto ctx = as(worker_);
    auto stream = worker_stub_->PushSamples(ctx.get());
    stream->Write(r);
    v1::PushSamplesResponse ack;
    stream->Read(&ack);
    stream->WritesDone();
    return stream->Finish();
  };
  grpc::Status big = push(batch(run.id(), job.lease().lease_id(), 0, 101));
  EXPECT_EQ(big.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(big.error_message().find("limits.batch_samples"), std::string::npos);
  grpc::Status gap = push(batch(run.id(), job.lease().lease_id(), 5, 10));
  EXPECT_EQ(gap.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(gap.error_message().find("expected step 0"), std::string::npos) << gap.error_message();
  grpc::Status stale = push(batch(run.id(), "not-the-lease", 0, 10));
  EXPECT_EQ(stale.error_code(), grpc::StatusCode::ABORTED);
}

TEST_F(Services, StudyOverThreeWaveLengthsCreatesThreeRunsAndATable) {
  v1::SubmitStudyRequest req;
  req.set_case_id(create("dtc_waves_case1.yaml"));
  req.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  req.mutable_field()->set_field_path("environment.regular.wavelength_over_lpp");
  for (const char* v : {"0.187", "0.303", "0.451"}) req.mutable_field()->add_values(v);
  v1::SubmitStudyResponse resp;
  grpc::Status s = run_stub_->SubmitStudy(as(user_).get(), req, &resp);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(resp.runs_size(), 3);
  v1::GetStudyRequest g;
  g.set_study_id(resp.study().id());
  v1::GetStudyResponse study;
  ASSERT_TRUE(run_stub_->GetStudy(as(user_).get(), g, &study).ok());
  ASSERT_EQ(study.table().rows_size(), 3);
  EXPECT_EQ(study.table().rows(1).label(), "0.303");
  EXPECT_EQ(study.study().field_path(), "environment.regular.wavelength_over_lpp");
}

// Listings name a run's case (issue 16 item 6): every Run the service
// returns carries the case's name, the example file's `name:`.
TEST_F(Services, EveryRunReturnedCarriesItsCaseName) {
  const std::string name = example("dtc_calm.yaml").name();
  ASSERT_FALSE(name.empty());
  const v1::Run submitted = submit_calm_run();
  EXPECT_EQ(submitted.case_name(), name);
  v1::GetRunRequest get;
  get.set_run_id(submitted.id());
  v1::Run run;
  ASSERT_TRUE(run_stub_->GetRun(as(user_).get(), get, &run).ok());
  EXPECT_EQ(run.case_name(), name);
  v1::ListRunsResponse list;
  ASSERT_TRUE(run_stub_->ListRuns(as(user_).get(), v1::ListRunsRequest(), &list).ok());
  ASSERT_EQ(list.runs_size(), 1);
  EXPECT_EQ(list.runs(0).case_name(), name);
  v1::CompareRunsRequest compare;
  compare.add_run_ids(submitted.id());
  v1::CompareRunsResponse compared;
  ASSERT_TRUE(run_stub_->CompareRuns(as(user_).get(), compare, &compared).ok());
  EXPECT_EQ(compared.runs(0).case_name(), name);
}

// A backend whose checkpoints are never accepted; the registry creates it
// once and then fails (as a backend whose resources vanished would).
class RefusingBackend final : public worker::EngineBackend {
 public:
  const std::vector<seaprop::ChannelInfo>& channels() const override { return channels_; }
  double duration_s() const override { return 1; }
  double time_s() const override { return 0; }
  std::int64_t next_output_step() const override { return 0; }
  std::int64_t total_output_steps() const override { return 1; }
  bool finished() const override { return false; }
  Status advance(std::size_t, SampleSink&) override { return Status::internal("never advanced"); }
  std::string checkpoint() const override { return ""; }
  Status restore(std::string_view) override { return Status::failed_precondition("checkpoint: not mine"); }
  Result<std::string> summary_json() const override { return Status::internal("no summary"); }

 private:
  std::vector<seaprop::ChannelInfo> channels_;
};

TEST_F(Services, WorkerFailsTheAttemptWhenItCannotRecreateTheBackendAfterARejectedCheckpoint) {
  static int creations = 0;
  worker::EngineBackendRegistry::add(
      {"refusing", {"refusing"}, [](const worker::BackendJob&) -> Result<std::unique_ptr<worker::EngineBackend>> {
         if (creations++ == 0) return std::unique_ptr<worker::EngineBackend>(std::make_unique<RefusingBackend>());
         return Status::internal("refusing backend: gone");
       }});
  v1::Run run = submit_calm_run();
  // A first attempt leaves a checkpoint and is released.
  const v1::AcquireJobResponse first = acquire("w0");
  ASSERT_TRUE(first.has_job());
  v1::SaveCheckpointRequest save;
  save.set_run_id(run.id());
  save.set_lease_id(first.lease().lease_id());
  save.mutable_checkpoint()->set_step(0);
  save.mutable_checkpoint()->set_blob("state of attempt 1");
  v1::SaveCheckpointResponse saved;
  ASSERT_TRUE(worker_stub_->SaveCheckpoint(as(worker_).get(), save, &saved).ok());
  v1::FailJobRequest release;
  release.set_run_id(run.id());
  release.set_lease_id(first.lease().lease_id());
  release.set_reason("released");
  release.set_retryable(true);
  ASSERT_TRUE(worker_stub_->FailJob(as(worker_).get(), release, &run).ok());
  ASSERT_EQ(run.state(), v1::QUEUED);

  const v1::AcquireJobResponse second = acquire("w1");
  ASSERT_TRUE(second.has_job());
  ASSERT_TRUE(second.has_checkpoint());
  worker::WorkerConfig config;
  config.run_model_as = {"ad=refusing"};
  config.artifact_cache_dir = t_.dir() + "/artifacts";
  const std::atomic<bool> shutdown{false};
  worker::JobRunner runner(config, worker_, *worker_stub_, *case_stub_, shutdown);
  const worker::JobOutcome outcome = runner.run(second);
  EXPECT_EQ(outcome.reason, worker::StopReason::kEngineError);
  EXPECT_NE(outcome.message.find("refusing backend: gone"), std::string::npos) << outcome.message;
  EXPECT_EQ(creations, 2);

  // The attempt ended at once (not when its lease expires), naming the cause.
  v1::GetRunRequest get;
  get.set_run_id(run.id());
  ASSERT_TRUE(run_stub_->GetRun(as(user_).get(), get, &run).ok());
  EXPECT_EQ(run.state(), v1::FAILED);
  EXPECT_NE(run.error().find("refusing backend: gone"), std::string::npos) << run.error();
}

// A lease of 1 s renewed every 100 ms, and a reaper as the server's.
class ServicesWithShortLease : public Services {
 protected:
  ServicesWithShortLease() : Services(QueueOptions{1000, 100}) {}
};

TEST_F(ServicesWithShortLease, TheLeaseIsRenewedWhileTheBackendIsBeingMade) {
  // Making this backend takes 2.5 leases, as fetching a large hull and
  // solving its strip theory may on a slow worker.
  worker::EngineBackendRegistry::add(
      {"slow_start", {"slow_start"}, [](const worker::BackendJob& job) {
         std::this_thread::sleep_for(std::chrono::milliseconds(2500));
         return worker::SyntheticBackend::create("synthetic", job.spec);
       }});
  const v1::Run submitted = submit_calm_run();
  const v1::AcquireJobResponse job = acquire("w0");
  ASSERT_TRUE(job.has_job());
  std::atomic<bool> ended{false};
  std::thread reaper([&] {
    while (!ended) {
      ASSERT_TRUE(queue_.reap_expired().is_ok());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  worker::WorkerConfig config;
  config.run_model_as = {"ad=slow_start"};
  config.batch_samples = 100;  // the fixture's limits.batch_samples
  config.artifact_cache_dir = t_.dir() + "/artifacts";
  const std::atomic<bool> shutdown{false};
  worker::JobRunner runner(config, worker_, *worker_stub_, *case_stub_, shutdown);
  const worker::JobOutcome outcome = runner.run(job);
  ended = true;
  reaper.join();
  EXPECT_EQ(outcome.reason, worker::StopReason::kFinished) << outcome.message;
  v1::GetRunRequest get;
  get.set_run_id(submitted.id());
  v1::Run run;
  ASSERT_TRUE(run_stub_->GetRun(as(user_).get(), get, &run).ok());
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_EQ(run.attempt(), 1);
}

}  // namespace
}  // namespace seaprop::server
