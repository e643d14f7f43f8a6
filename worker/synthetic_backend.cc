#include "worker/synthetic_backend.h"

#include <cmath>
#include <numbers>

#include "engine/io/series_csv.h"

namespace seaprop::worker {
namespace {
constexpr std::string_view kCheckpointMagic = "synthetic-v1:";
}

SyntheticBackend::SyntheticBackend(double duration_s, double rate_hz)
    : duration_s_(duration_s),
      rate_hz_(rate_hz),
      total_steps_(static_cast<std::int64_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1) {
  channels_ = {{"thrust", "N", "propeller thrust, positive forward"},
               {"torque", "Nm", "shaft torque, positive resisting rotation"},
               {"heave", "m", "heave of the CG, positive up"},
               {"pitch", "deg", "pitch angle, positive bow down"}};
  for (std::size_t c = channels_.size(); c < kChannelCount; ++c)
    channels_.push_back({"s" + std::to_string(c), "-", "synthetic signal"});
}

Result<std::unique_ptr<EngineBackend>> SyntheticBackend::create(const std::string& /*model*/,
                                                                const v1::CaseSpec& spec) {
  const double duration_s = spec.numerics().duration_s();
  if (!(duration_s > 0 && duration_s <= 1e5))
    return Status::invalid_argument("numerics.duration_s: must be in (0, 1e5], got " + std::to_string(duration_s));
  const double rate_hz = spec.numerics().has_output_rate_hz() ? spec.numerics().output_rate_hz() : 100.0;
  if (!(rate_hz > 0 && duration_s * rate_hz <= 5e7))
    return Status::invalid_argument("numerics.output_rate_hz: must be > 0 with at most 5e7 samples, got " +
                                    std::to_string(rate_hz));
  return std::unique_ptr<EngineBackend>(new SyntheticBackend(duration_s, rate_hz));
}

double SyntheticBackend::time_s() const {
  return next_step_ == 0 ? 0.0 : step_time_s(std::min(next_step_, total_steps_) - 1);
}

double SyntheticBackend::channel_omega(std::size_t channel) {
  return 2 * std::numbers::pi * (0.5 + 0.1 * static_cast<double>(channel));
}
double SyntheticBackend::channel_mean(std::size_t channel) { return channel == 0 ? 100.0 : channel == 1 ? 5.0 : 0.0; }
double SyntheticBackend::channel_amplitude(std::size_t channel) {
  return channel == 0 ? 10.0 : channel == 1 ? 0.5 : 1.0;
}

double SyntheticBackend::value(std::int64_t step, std::size_t channel) const {
  return channel_mean(channel) + channel_amplitude(channel) * std::sin(channel_omega(channel) * step_time_s(step));
}

double SyntheticBackend::sample_mean(std::size_t channel) const {
  // Sum of sin(k·θ), k = 0..N−1, θ = ω/rate (Lagrange's trigonometric
  // identity): sin(Nθ/2)·sin((N−1)θ/2)/sin(θ/2), and 0 when θ is a multiple
  // of 2π. Summing the samples instead cost 20 × N sines at the end of every
  // run: 0.3 s of a 1e6-sample run, which bench/worker_service_bench ingest
  // counted as the service's time.
  const double theta = channel_omega(channel) / rate_hz_;
  const auto n = static_cast<double>(total_steps_);
  const double half = std::sin(theta / 2);
  const double sine_sum = std::abs(half) < 1e-12 ? 0.0 : std::sin(n * theta / 2) * std::sin((n - 1) * theta / 2) / half;
  return channel_mean(channel) + channel_amplitude(channel) * sine_sum / n;
}

Status SyntheticBackend::advance(std::size_t max_samples, SampleSink& sink) {
  SampleBatch batch;
  batch.channel_count = kChannelCount;
  const std::int64_t end = std::min<std::int64_t>(total_steps_, next_step_ + static_cast<std::int64_t>(max_samples));
  for (std::int64_t step = next_step_; step < end; ++step) {
    batch.steps.push_back(step);
    batch.times_s.push_back(step_time_s(step));
    for (std::size_t c = 0; c < kChannelCount; ++c) batch.values.push_back(value(step, c));
  }
  next_step_ = end;
  return batch.size() == 0 ? Status::ok() : sink.write(batch);
}

std::string SyntheticBackend::checkpoint() const {
  return std::string(kCheckpointMagic) + std::to_string(next_step_);
}

Status SyntheticBackend::restore(std::string_view blob) {
  if (!blob.starts_with(kCheckpointMagic))
    return Status::data_loss("checkpoint: not a synthetic-v1 checkpoint");
  const std::string digits(blob.substr(kCheckpointMagic.size()));
  char* end = nullptr;
  const long long step = std::strtoll(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0' || step < 0 || step > total_steps_)
    return Status::data_loss("checkpoint: step \"" + digits + "\" out of range 0.." + std::to_string(total_steps_));
  next_step_ = step;
  return Status::ok();
}

Result<std::string> SyntheticBackend::summary_json() const {
  if (!finished()) return Status::failed_precondition("summary: the run has not finished");
  std::string json = "{\"model\":\"synthetic\",\"samples\":" + std::to_string(total_steps_) + ",\"channels\":{";
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    json += (c ? ",\"" : "\"") + channels_[c].name + "\":{\"mean\":";
    append_double(json, sample_mean(c));
    json += "}";
  }
  return json + "}}";
}

}  // namespace seaprop::worker
