#include "worker/sample_uploader.h"

#include <spdlog/spdlog.h>

#include <thread>

#include "client/backoff.h"
#include "client/grpc_channel.h"

namespace seaprop::worker {

bool lease_gone(const grpc::Status& status) {
  return status.error_code() == grpc::ABORTED || status.error_code() == grpc::NOT_FOUND;
}

SampleUploader::SampleUploader(const WorkerConfig& config, const std::string& token, v1::WorkerService::Stub& stub,
                               JobState& state, std::int64_t run_id, std::string lease_id,
                               std::vector<v1::Channel> channels)
    : config_(config), token_(token), stub_(stub), state_(state), run_id_(run_id), lease_id_(std::move(lease_id)),
      channels_(std::move(channels)) {}

bool SampleUploader::past_deadline() const { return std::chrono::steady_clock::now() >= give_up_at_.load(); }

void SampleUploader::run() {
  client::Backoff backoff(std::chrono::milliseconds(config_.backoff_initial_ms),
                          std::chrono::milliseconds(config_.backoff_max_ms));
  while (true) {
    const StreamEnd end = run_stream();
    if (end != StreamEnd::kBroken) return;
    std::unique_lock lock(state_.mutex);
    if (state_.lease_lost || past_deadline()) return;
    const auto delay = backoff.next();
    spdlog::warn("event=push_reconnect run={} delay_ms={} unacked={} error=\"{}\"", run_id_, delay.count(),
                 state_.unacked.size(), last_error_);
    state_.cv.wait_for(lock, delay, [&] { return state_.lease_lost; });
  }
}

void SampleUploader::save_checkpoint_if_ready() {
  v1::SaveCheckpointRequest request;
  {
    std::lock_guard lock(state_.mutex);
    if (!state_.checkpoint || state_.durable_steps < state_.checkpoint->step) return;
    request.set_run_id(run_id_);
    request.set_lease_id(lease_id_);
    request.mutable_checkpoint()->set_step(state_.checkpoint->step);
    request.mutable_checkpoint()->set_blob(std::move(state_.checkpoint->blob));
    state_.checkpoint.reset();
  }
  grpc::ClientContext context;
  client::prepare_context(context, token_, 10000);
  v1::SaveCheckpointResponse response;
  const grpc::Status status = stub_.SaveCheckpoint(&context, request, &response);
  if (!status.ok()) {
    // A lost checkpoint only costs recomputation on a later attempt.
    spdlog::warn("event=checkpoint_failed run={} step={} error=\"{}\"", run_id_, request.checkpoint().step(),
                 client::describe(status));
    if (lease_gone(status)) {
      std::lock_guard lock(state_.mutex);
      state_.lease_lost = true;
      state_.request_stop(StopReason::kLeaseLost);
    }
  }
}

SampleUploader::StreamEnd SampleUploader::run_stream() {
  grpc::ClientContext context;
  client::prepare_context(context, token_, 0);
  auto stream = stub_.PushSamples(&context);
  bool broken = false;
  std::thread reader([&] {
    v1::PushSamplesResponse ack;
    while (stream->Read(&ack)) apply_ack(ack);
    std::lock_guard lock(state_.mutex);
    broken = true;
    state_.cv.notify_all();
  });

  // Re-send what the previous stream did not get acknowledged, then go on
  // with new batches, at most max_in_flight_batches ahead of the acks.
  std::deque<std::shared_ptr<v1::PushSamplesRequest>> to_send;
  {
    std::lock_guard lock(state_.mutex);
    to_send = state_.unacked;
  }
  bool first = true;
  bool all_sent = false;
  while (true) {
    std::shared_ptr<v1::PushSamplesRequest> next;
    if (!to_send.empty()) {
      next = to_send.front();
      to_send.pop_front();
    } else {
      std::unique_lock lock(state_.mutex);
      state_.cv.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return broken || state_.lease_lost || !state_.outbox.empty() ||
               (state_.checkpoint && state_.durable_steps >= state_.checkpoint->step) ||
               (state_.engine_done && state_.outbox.empty() && state_.unacked.empty());
      });
      if (broken || state_.lease_lost || state_.stop == StopReason::kServerRejected || past_deadline()) break;
      if (state_.engine_done && state_.outbox.empty() && state_.unacked.empty()) {
        all_sent = true;
        break;
      }
      if (!state_.outbox.empty()) {
        next = state_.outbox.front();
        state_.outbox.pop_front();
        state_.unacked.push_back(next);
        state_.cv.notify_all();
      }
    }
    if (!next) {
      save_checkpoint_if_ready();
      continue;
    }
    v1::PushSamplesRequest with_channels;
    const v1::PushSamplesRequest* message = next.get();
    if (first) {  // the first request of each stream names the channels
      with_channels = *next;
      for (const auto& channel : channels_) *with_channels.add_channels() = channel;
      message = &with_channels;
      first = false;
    }
    if (!stream->Write(*message)) break;
  }
  stream->WritesDone();
  bool server_ended;
  {
    std::lock_guard lock(state_.mutex);
    server_ended = broken;
  }
  // Cancelling a call the server has already ended would replace its status
  // (e.g. storage full, to be retried) with CANCELLED.
  if (!all_sent && !server_ended) context.TryCancel();
  reader.join();
  const grpc::Status status = stream->Finish();
  last_error_ = client::describe(status);
  save_checkpoint_if_ready();
  if (all_sent) return StreamEnd::kAllSent;
  return classify_broken_stream(status, client::is_storage_full(context, status));
}

void SampleUploader::apply_ack(const v1::PushSamplesResponse& ack) {
  std::lock_guard lock(state_.mutex);
  state_.durable_steps = std::max(state_.durable_steps, ack.durable_steps());
  while (!state_.unacked.empty()) {
    const auto& b = state_.unacked.front()->batch();
    if (b.first_step() + b.times_s_size() > state_.durable_steps) break;
    state_.unacked.pop_front();
  }
  if (ack.cancel_requested() && !state_.cancel_requested) {
    state_.cancel_requested = true;
    state_.request_stop(StopReason::kCancelled);
  }
  state_.cv.notify_all();
}

SampleUploader::StreamEnd SampleUploader::classify_broken_stream(const grpc::Status& status, bool storage_full) {
  std::lock_guard lock(state_.mutex);
  if (state_.lease_lost || past_deadline()) return StreamEnd::kFatal;
  if (lease_gone(status)) {
    state_.lease_lost = true;
    state_.request_stop(StopReason::kLeaseLost);
    return StreamEnd::kFatal;
  }
  // The batches stay unacknowledged (the engine waits once
  // max_in_flight_batches are) and are re-sent after the backoff.
  if (storage_full) {
    spdlog::warn("event=push_storage_full run={} durable_steps={} error=\"{}\"", run_id_, state_.durable_steps,
                 client::describe(status));
    return StreamEnd::kBroken;
  }
  const auto code = status.error_code();
  if (code == grpc::INVALID_ARGUMENT || code == grpc::FAILED_PRECONDITION || code == grpc::RESOURCE_EXHAUSTED ||
      code == grpc::PERMISSION_DENIED || code == grpc::UNAUTHENTICATED) {
    state_.request_stop(StopReason::kServerRejected, Status::failed_precondition(client::describe(status)));
    return StreamEnd::kFatal;
  }
  return StreamEnd::kBroken;
}

}  // namespace seaprop::worker
