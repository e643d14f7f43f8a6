// A watcher that disconnects mid-run and reconnects from its last step + 1
// sees every step exactly once (RunService.WatchRun contract).
#include <gtest/gtest.h>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(WatchResume, DisconnectedWatcherResumingFromLastStepSeesEveryStepOnce) {
  ServiceHarness service;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  service.start_worker("w", {"--max-samples-per-s", "60"});
  const std::int64_t run_id = service.submit(case_id);

  std::vector<std::int64_t> steps;
  client::WatchHandler first;
  first.on_samples = [&](const v1::SampleBatch& b) {
    for (int i = 0; i < b.times_s_size(); ++i) steps.push_back(b.first_step() + i);
    return steps.size() < 50;  // hang up mid-run
  };
  v1::Run final_run;
  EXPECT_EQ(service.client().watch_run(run_id, 0, first, &final_run).error_code(), grpc::CANCELLED);
  ASSERT_GE(steps.size(), 50u);
  EXPECT_NE(service.get_run(run_id).state(), v1::SUCCEEDED);  // really mid-run

  client::WatchHandler second;
  second.on_samples = [&](const v1::SampleBatch& b) {
    for (int i = 0; i < b.times_s_size(); ++i) steps.push_back(b.first_step() + i);
    return true;
  };
  ASSERT_TRUE(service.client().watch_run(run_id, steps.back() + 1, second, &final_run).ok());
  EXPECT_EQ(final_run.state(), v1::SUCCEEDED);
  ASSERT_EQ(static_cast<std::int64_t>(steps.size()), final_run.stored_steps());
  for (std::size_t i = 0; i < steps.size(); ++i) ASSERT_EQ(steps[i], static_cast<std::int64_t>(i));
}

}  // namespace
}  // namespace seaprop::testing
