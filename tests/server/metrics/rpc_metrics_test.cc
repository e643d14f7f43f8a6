// The services count into ServerMetrics (tests/server/service/services_fixture.h
// turns them on): samples stored by PushSamples, the queue wait of a lease,
// and each call's duration and status code through the RPC interceptor.
#include <gtest/gtest.h>

#include <chrono>

#include "tests/server/service/services_fixture.h"
#include "tests/support/prometheus_text.h"

namespace seaprop::server {
namespace {

using seaprop::testing::prom_value;

using RpcMetricsTest = Services;

std::map<std::string, std::string> method(const std::string& m) { return {{"method", m}}; }

TEST_F(RpcMetricsTest, EveryMethodOfTheThreeServicesIsThereBeforeItsFirstCall) {
  const std::string text = metrics_.text();
  for (const char* m : {"CaseService/CreateCase", "CaseService/GetArtifact", "RunService/SubmitRun",
                        "RunService/WatchRun", "WorkerService/PushSamples", "WorkerService/AppendLog", "other"}) {
    EXPECT_EQ(prom_value(text, "seaprop_rpc_duration_seconds_count", method(m)), 0) << m;
  }
  EXPECT_EQ(metrics_.rpc().method("/seaprop.v1.RunService/GetRun").label, "RunService/GetRun");
  EXPECT_EQ(metrics_.rpc().method("/grpc.health.v1.Health/Check").label, "other");
  EXPECT_EQ(metrics_.rpc().method("/seaprop.v1.RunService/NoSuchMethod").label, "other");
}

TEST_F(RpcMetricsTest, EachCallIsTimedAndCountedByItsStatusCode) {
  for (int i = 0; i < 3; ++i) {
    v1::GetRunRequest req;
    req.set_run_id(999);
    v1::Run run;
    EXPECT_EQ(run_stub_->GetRun(as(user_).get(), req, &run).error_code(), grpc::StatusCode::NOT_FOUND);
  }
  v1::GetRunRequest req;
  v1::Run run;
  grpc::ClientContext anonymous;
  EXPECT_EQ(run_stub_->GetRun(&anonymous, req, &run).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  const v1::Run submitted = submit_calm_run();

  const std::string text = metrics_.text();
  EXPECT_EQ(prom_value(text, "seaprop_rpc_duration_seconds_count", method("RunService/GetRun")), 4);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", {{"method", "RunService/GetRun"}, {"code", "NOT_FOUND"}}), 3);
  EXPECT_EQ(
      prom_value(text, "seaprop_rpc_handled_total", {{"method", "RunService/GetRun"}, {"code", "UNAUTHENTICATED"}}), 1);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", {{"method", "RunService/SubmitRun"}, {"code", "OK"}}), 1);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", {{"method", "CaseService/CreateCase"}, {"code", "OK"}}), 1);
  // In-process calls of a small database: well under a second each.
  const auto sum = prom_value(text, "seaprop_rpc_duration_seconds_sum", method("RunService/GetRun"));
  ASSERT_TRUE(sum);
  EXPECT_GT(*sum, 0);
  EXPECT_LT(*sum, 4.0);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_duration_seconds_bucket", {{"method", "RunService/GetRun"}, {"le", "+Inf"}}),
            4);
}

TEST_F(RpcMetricsTest, PushSamplesCountsStoredSamplesDuplicatesAndBatches) {
  const auto before_submit = std::chrono::steady_clock::now();
  const v1::Run run = submit_calm_run();
  const v1::AcquireJobResponse job = acquire("w1");
  const double waited_at_most_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - before_submit).count();
  ASSERT_TRUE(job.has_job());
  const std::string lease = job.lease().lease_id();
  auto ctx = as(worker_);
  auto stream = worker_stub_->PushSamples(ctx.get());
  v1::PushSamplesRequest first = batch(run.id(), lease, 0, 50);
  first.add_channels()->set_name("a");
  first.add_channels()->set_name("b");
  v1::PushSamplesResponse ack;
  ASSERT_TRUE(stream->Write(first) && stream->Read(&ack));
  ASSERT_TRUE(stream->Write(batch(run.id(), lease, 30, 50)) && stream->Read(&ack));  // 20 already stored
  ASSERT_EQ(ack.durable_steps(), 80);
  stream->WritesDone();
  ASSERT_TRUE(stream->Finish().ok());

  const std::string text = metrics_.text();
  EXPECT_EQ(prom_value(text, "seaprop_ingested_samples_total"), 80);
  EXPECT_EQ(prom_value(text, "seaprop_ingested_duplicate_samples_total"), 20);
  EXPECT_EQ(prom_value(text, "seaprop_ingested_batches_total"), 2);
  // One stream: timed once, at its first acknowledgement.
  EXPECT_EQ(prom_value(text, "seaprop_rpc_duration_seconds_count", method("WorkerService/PushSamples")), 1);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", {{"method", "WorkerService/PushSamples"}, {"code", "OK"}}),
            1);
  // The lease: one queue wait, no longer than submit-to-lease took here.
  EXPECT_EQ(prom_value(text, "seaprop_queue_wait_seconds_count"), 1);
  const auto wait_s = prom_value(text, "seaprop_queue_wait_seconds_sum");
  ASSERT_TRUE(wait_s);
  EXPECT_GE(*wait_s, 0);
  EXPECT_LE(*wait_s, waited_at_most_s + 0.002);  // created_ms and leased_ms are whole ms
}

}  // namespace
}  // namespace seaprop::server
