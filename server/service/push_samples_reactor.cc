#include "server/service/push_samples_reactor.h"

#include "server/service/proto_convert.h"
#include "server/service/worker_service_impl.h"

namespace seaprop::server {

namespace {

std::size_t bytes_of(const BatchToIngest& b) {
  return (b.rows.times_s.size() + b.rows.values.size()) * sizeof(double);
}

}  // namespace

PushSamplesReactor::PushSamplesReactor(grpc::CallbackServerContext* ctx, ServerState& state, GroupCommit& group,
                                       CommitPool& pool, std::atomic<int64_t>& awaiting_commit)
    : ctx_(ctx), state_(state), group_(group), pool_(pool), awaiting_commit_(awaiting_commit) {
  if (grpc::Status auth = check_role(ctx, *state_.db, {Role::kWorker}); !auth.ok()) {
    finished_ = true;
    Finish(auth);
    return;
  }
  reading_ = true;
  StartRead(&request_);
}

Result<BatchToIngest> PushSamplesReactor::take_request_locked() {
  const v1::PushSamplesRequest& req = request_;
  const v1::SampleBatch& b = req.batch();
  if (first_) run_id_ = b.run_id();
  if (b.run_id() != run_id_)
    return Status::invalid_argument("batch.run_id: a stream carries one run (" + std::to_string(run_id_) + ")");
  if (first_ && req.channels_size() == 0)
    return Status::invalid_argument("channels: the first message of a stream must carry the channel list");
  if (req.channels_size() > state_.config.limits.channels)
    return Status::resource_exhausted("limits.channels: " + std::to_string(req.channels_size()) + " channels");
  RETURN_IF_ERROR(check_batch(b, state_.config.limits));
  first_ = false;
  BatchToIngest batch;
  batch.run_id = run_id_;
  batch.lease_id = b.lease_id();
  batch.channels = from_proto(req.channels());
  SampleRows& rows = batch.rows;
  rows.first_step = b.first_step();
  rows.channel_count = b.channel_count();
  rows.times_s.assign(b.times_s().begin(), b.times_s().end());
  rows.values.assign(b.values().begin(), b.values().end());
  return batch;
}

void PushSamplesReactor::OnReadDone(bool ok) {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    ++busy_;
    reading_ = false;
    if (!ok) {
      reads_over_ = true;
    } else if (!finished_ && !reads_over_ && !stopped_locked()) {
      auto batch = take_request_locked();
      if (batch.is_ok()) {
        pending_bytes_ += bytes_of(*batch);
        pending_.push_back(std::move(*batch));
        ++awaiting_commit_;
        // Read on while the commit runs, up to kReadAhead batches or
        // kReadAheadBytes; the commit task resumes the reads it paused.
        if (pending_.size() < kReadAhead && pending_bytes_ < kReadAheadBytes) reading_ = actions.read = true;
      } else {
        read_error_ = to_grpc(ctx_, batch.status());  // after the batches before it
        reads_over_ = true;
      }
      if (!committing_ && !pending_.empty()) committing_ = actions.commit = true;
    }
  }
  act(actions);
}

void PushSamplesReactor::commit_pending() {
  std::vector<BatchToIngest> batches;
  bool resume_reading = false;
  {
    std::lock_guard lock(mu_);
    ++busy_;  // held through the commit: the stream is not finished under it
    const std::size_t n = std::min(pending_.size(), GroupCommit::kMaxGroupBatches);
    for (std::size_t i = 0; i < n; ++i) {
      pending_bytes_ -= bytes_of(pending_.front());
      batches.push_back(std::move(pending_.front()));
      pending_.pop_front();
    }
    awaiting_commit_ -= static_cast<int64_t>(n);
    if (!reading_ && !reads_over_ && !stopped_locked()) reading_ = resume_reading = true;  // paused at kReadAhead
  }
  if (resume_reading) StartRead(&request_);
  std::vector<const BatchToIngest*> to_commit;
  for (const BatchToIngest& b : batches) to_commit.push_back(&b);
  std::vector<Result<IngestResult>> results = group_.ingest_all(*state_.db, to_commit);

  Actions actions;
  std::size_t committed = 0;
  {
    std::lock_guard lock(mu_);
    for (; committed < results.size() && results[committed].is_ok(); ++committed) {
      const IngestResult& ingested = *results[committed];
      const AppendResult& appended = ingested.appended;
      if (state_.metrics) state_.metrics->ingested_batch(appended.accepted_rows, appended.duplicate_rows);
      if (stopped_locked()) continue;
      v1::PushSamplesResponse& ack = acks_.emplace_back();
      ack.set_run_id(run_id_);
      ack.set_durable_steps(appended.stored_steps);
      ack.set_accepted_rows(static_cast<int32_t>(appended.accepted_rows));
      ack.set_duplicate_rows(static_cast<int32_t>(appended.duplicate_rows));
      ack.set_cancel_requested(ingested.cancel_requested);
    }
    if (committed < results.size() && !commit_error_) {
      commit_error_ = to_grpc(ctx_, results[committed].status());
      drop_pending_locked();
      reads_over_ = true;
    }
    if (!writing_ && !acks_.empty() && !write_failed_) {
      writing_ = true;
      actions.write = &acks_.front();
    }
    committing_ = false;
    if (!pending_.empty() && !stopped_locked()) committing_ = actions.commit = true;
  }
  // Committed: fanned out to the watchers, each batch's rows after its
  // duplicates (moved, not copied).
  for (std::size_t i = 0; i < committed; ++i) {
    const AppendResult& appended = results[i]->appended;
    if (appended.accepted_rows == 0) continue;
    SampleRows& rows = batches[i].rows;
    const int64_t skip = appended.duplicate_rows;
    rows.first_step += skip;
    rows.times_s.erase(rows.times_s.begin(), rows.times_s.begin() + skip);
    rows.values.erase(rows.values.begin(), rows.values.begin() + skip * rows.channel_count);
    state_.fanout->publish(run_id_, std::make_shared<const SampleRows>(std::move(rows)));
  }
  act(actions);
}

void PushSamplesReactor::drop_pending_locked() {
  awaiting_commit_ -= static_cast<int64_t>(pending_.size());
  pending_.clear();
  pending_bytes_ = 0;
}

void PushSamplesReactor::OnWriteDone(bool ok) {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    ++busy_;
    writing_ = false;
    acks_.pop_front();
    if (!ok) {
      write_failed_ = true;
      acks_.clear();
    } else if (!acks_.empty()) {
      writing_ = true;
      actions.write = &acks_.front();
    }
  }
  act(actions);
}

void PushSamplesReactor::OnCancel() {
  {
    std::lock_guard lock(mu_);
    ++busy_;
    cancelled_ = true;
    drop_pending_locked();
  }
  act({});
}

void PushSamplesReactor::act(const Actions& actions) {
  if (actions.read) StartRead(&request_);
  if (actions.write) StartWrite(actions.write);
  if (actions.commit) pool_.post([this] { commit_pending(); });
  std::optional<grpc::Status> finish;
  {
    std::lock_guard lock(mu_);
    --busy_;
    finish = take_finish_locked();
  }
  if (finish) Finish(*finish);  // the last touch: OnDone may delete the reactor from here on
}

std::optional<grpc::Status> PushSamplesReactor::take_finish_locked() {
  if (finished_ || busy_ > 0 || committing_ || writing_) return std::nullopt;
  std::optional<grpc::Status> status;
  if (cancelled_ || write_failed_) {
    status = grpc::Status(grpc::StatusCode::CANCELLED, "PushSamples: the stream was cancelled");
  } else if (commit_error_) {
    status = *commit_error_;  // a read may still be in flight: it ends with the stream
  } else if (pending_.empty() && read_error_) {
    status = *read_error_;
  } else if (pending_.empty() && reads_over_ && !reading_) {
    status = grpc::Status::OK;
  }
  if (status) finished_ = true;
  return status;
}

}  // namespace seaprop::server
