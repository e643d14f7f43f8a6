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

// The summary's closed-form mean against the samples summed one by one, for
// a rate where some channel's θ = ω/rate is a multiple of 2π (0.5 Hz at
// 0.5 samples/s: every sample of channel 0 is its mean) and ordinary ones.
TEST(SyntheticBackend, SummaryMeanEqualsTheMeanOfTheSamples) {
  for (const auto& [duration_s, rate_hz] : std::vector<std::pair<double, double>>{{1.0, 100.0}, {37.3, 1000.0},
                                                                                   {200.0, 0.5}, {5.0, 3.0}}) {
    v1::CaseSpec spec;
    spec.mutable_numerics()->set_duration_s(duration_s);
    spec.mutable_numerics()->set_output_rate_hz(rate_hz);
    auto created = worker::SyntheticBackend::create("synthetic", spec);
    ASSERT_TRUE(created.is_ok());
    const auto& backend = dynamic_cast<const worker::SyntheticBackend&>(**created);
    for (std::size_t c = 0; c < worker::SyntheticBackend::kChannelCount; ++c) {
      double sum = 0;
      for (std::int64_t s = 0; s < backend.total_output_steps(); ++s) sum += backend.value(s, c);
      const double direct = sum / static_cast<double>(backend.total_output_steps());
      EXPECT_NEAR(backend.sample_mean(c), direct, 1e-11) << "duration " << duration_s << " rate " << rate_hz
                                                         << " channel " << c;
    }
  }
}

}  // namespace
}  // namespace seaprop
