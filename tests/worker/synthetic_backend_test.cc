// The synthetic backend's checkpoint contract (worker/engine_backend.h).
#include <gtest/gtest.h>

#include "worker/engine_backend.h"
#include "worker/synthetic_backend.h"

namespace seaprop {
namespace {

TEST(SyntheticBackend, RestoreFromCheckpointContinuesWithTheSameSamples) {
  v1::CaseSpec spec;
  spec.mutable_numerics()->set_duration_s(1.0);
  auto a = worker::SyntheticBackend::create("synthetic", spec);
  auto b = worker::SyntheticBackend::create("synthetic", spec);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  struct Collect : SampleSink {
    std::vector<double> values;
    Status write(const SampleBatch& batch) override {
      values.insert(values.end(), batch.values.begin(), batch.values.end());
      return Status::ok();
    }
  } first, second;
  ASSERT_TRUE((*a)->advance(40, first).is_ok());
  ASSERT_TRUE((*b)->restore((*a)->checkpoint()).is_ok());
  EXPECT_EQ((*b)->next_output_step(), 40);
  ASSERT_TRUE((*a)->advance(1000, first).is_ok());
  first.values.erase(first.values.begin(), first.values.begin() + 40 * worker::SyntheticBackend::kChannelCount);
  ASSERT_TRUE((*b)->advance(1000, second).is_ok());
  EXPECT_EQ(first.values, second.values);
  EXPECT_EQ((*b)->total_output_steps(), 101);  // 1 s at 100 Hz, both ends
  EXPECT_EQ((*b)->restore("not a checkpoint").code(), StatusCode::kDataLoss);
}

}  // namespace
}  // namespace seaprop
