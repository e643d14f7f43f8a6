// ListRuns's created_after / created_before filters: timestamps outside
// google.protobuf.Timestamp's range are refused, naming the field.
#include <limits>

#include "tests/server/service/services_fixture.h"

namespace seaprop::server {
namespace {

using ListRunsFilter = Services;

// Found while seeding fuzz/run_service_fuzzer.cc (its corpus keeps the input
// as regression-created-after-overflow): seconds near INT64_MAX overflowed
// seconds * 1000 (undefined behaviour; UBSan aborts the fuzzer, a plain
// build filtered with a wrapped, meaningless time).
TEST_F(ListRunsFilter, TimestampOutsideItsRangeIsInvalidArgumentNamingTheField) {
  const int64_t too_large[] = {std::numeric_limits<int64_t>::max(), 253'402'300'800};
  for (int64_t seconds : too_large) {
    v1::ListRunsRequest req;
    req.mutable_created_after()->set_seconds(seconds);
    v1::ListRunsResponse resp;
    grpc::Status s = run_stub_->ListRuns(as(user_).get(), req, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << seconds;
    EXPECT_NE(s.error_message().find("created_after: must be a timestamp in 0001-01-01..9999-12-31"),
              std::string::npos)
        << s.error_message();
  }
  v1::ListRunsRequest req;
  req.mutable_created_before()->set_seconds(std::numeric_limits<int64_t>::min());
  v1::ListRunsResponse resp;
  grpc::Status s = run_stub_->ListRuns(as(user_).get(), req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("created_before:"), std::string::npos) << s.error_message();
  req.mutable_created_before()->set_seconds(1);
  req.mutable_created_before()->set_nanos(-1);
  EXPECT_EQ(run_stub_->ListRuns(as(user_).get(), req, &resp).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(ListRunsFilter, CreatedRangeSelectsTheRunsSubmittedInIt) {
  const v1::Run run = submit_calm_run();
  const int64_t created_s = run.created_at().seconds();
  v1::ListRunsRequest req;
  req.mutable_created_after()->set_seconds(created_s - 60);
  req.mutable_created_before()->set_seconds(created_s + 60);
  v1::ListRunsResponse resp;
  ASSERT_TRUE(run_stub_->ListRuns(as(user_).get(), req, &resp).ok());
  ASSERT_EQ(resp.runs_size(), 1);
  EXPECT_EQ(resp.runs(0).id(), run.id());
  req.mutable_created_after()->set_seconds(created_s + 60);
  req.mutable_created_before()->set_seconds(created_s + 120);
  ASSERT_TRUE(run_stub_->ListRuns(as(user_).get(), req, &resp).ok());
  EXPECT_EQ(resp.runs_size(), 0);
}

}  // namespace
}  // namespace seaprop::server
