// SyntheticBackend (model "synthetic"): a deterministic signal generator with
// the shape of a propulsion run, for tests and benchmarks of the service.
//
// 20 channels (thrust, torque, heave, pitch and 16 generic ones), sinusoids
// of simulated time, sampled at the case's numerics.output_rate_hz (default
// 100 Hz) for numerics.duration_s. It computes no physics: its purpose is to
// exercise the worker, server and CLI at a known sample rate independent of
// the engine's cost. Checkpoints hold the next step only.
#pragma once

#include "worker/engine_backend.h"

namespace seaprop::worker {

class SyntheticBackend final : public EngineBackend {
 public:
  static constexpr std::size_t kChannelCount = 20;
  static Result<std::unique_ptr<EngineBackend>> create(const std::string& model, const v1::CaseSpec& spec);

  const std::vector<ChannelInfo>& channels() const override { return channels_; }
  double duration_s() const override { return duration_s_; }
  double time_s() const override;
  std::int64_t next_output_step() const override { return next_step_; }
  std::int64_t total_output_steps() const override { return total_steps_; }
  bool finished() const override { return next_step_ >= total_steps_; }
  Status advance(std::size_t max_samples, SampleSink& sink) override;
  std::string checkpoint() const override;
  Status restore(std::string_view blob) override;
  Result<std::string> summary_json() const override;

  // The value of `channel` at step `step`: the test oracle as well.
  double value(std::int64_t step, std::size_t channel) const;
  double step_time_s(std::int64_t step) const { return static_cast<double>(step) / rate_hz_; }
  // The mean of `channel` over every step of the run, in closed form (the
  // summary's value).
  double sample_mean(std::size_t channel) const;

 private:
  SyntheticBackend(double duration_s, double rate_hz);
  static double channel_omega(std::size_t channel);
  static double channel_mean(std::size_t channel);
  static double channel_amplitude(std::size_t channel);
  std::vector<ChannelInfo> channels_;
  double duration_s_;
  double rate_hz_;
  std::int64_t total_steps_;
  std::int64_t next_step_ = 0;
};

}  // namespace seaprop::worker
