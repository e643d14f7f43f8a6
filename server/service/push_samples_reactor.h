// PushSamplesReactor: one worker's PushSamples stream, read ahead of its
// commits.
//
// A synchronous handler reads a batch, commits it, acknowledges it and only
// then reads the next, so the next batch's receipt and parse wait for the
// fsync. Here the next read starts as soon as a batch is taken, and the
// commits run on the CommitPool: up to kReadAhead batches are read while one
// commits, and the batches that arrived meanwhile share the next transaction
// (GroupCommit::ingest_all). Acknowledgements are still sent in order and
// only after the transaction holding the batch is durable.
//
// Errors keep the synchronous handler's contract: a bad batch ends the
// stream with its status after the batches before it are committed and
// acknowledged; a failed commit (lease lost, storage full) ends it with that
// status, the batches read after it dropped unacknowledged (the worker sends
// them again on its next stream).
#pragma once

#include <atomic>
#include <deque>
#include <optional>

#include "seaprop/v1/worker_service.grpc.pb.h"
#include "server/service/commit_pool.h"
#include "server/service/server_state.h"
#include "server/storage/group_commit.h"

namespace seaprop::server {

class PushSamplesReactor final
    : public grpc::ServerBidiReactor<v1::PushSamplesRequest, v1::PushSamplesResponse> {
 public:
  // Batches of one stream read and not yet committed, at most; and their
  // bytes, past which the stream reads no further until the next commit
  // takes them. A stream holds at most these plus one batch (of at most
  // limits.batch_samples rows) waiting and as much again committing.
  static constexpr std::size_t kReadAhead = 4;
  static constexpr std::size_t kReadAheadBytes = 16u << 20;

  // `awaiting_commit` counts the batches read and not yet committed, over
  // every stream of the service.
  PushSamplesReactor(grpc::CallbackServerContext* ctx, ServerState& state, GroupCommit& group, CommitPool& pool,
                     std::atomic<int64_t>& awaiting_commit);

  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override { delete this; }

 private:
  // What a step decided under mu_, done after unlocking it.
  struct Actions {
    bool read = false;
    const v1::PushSamplesResponse* write = nullptr;
    bool commit = false;
  };
  // Starts the actions, then finishes the stream if nothing is left to do.
  // Every thread that enters the reactor holds busy_ until here: the stream
  // is finished (and the reactor deleted) only once no thread is inside.
  void act(const Actions& actions);
  // The status to finish with, once nothing is in flight; marks it finished.
  std::optional<grpc::Status> take_finish_locked();
  // The batch just read, checked and converted; an error ends the stream.
  Result<BatchToIngest> take_request_locked();
  // Runs on the pool: commits the pending batches, queues their acks.
  void commit_pending();
  void drop_pending_locked();  // the batches read after a failed commit, or on cancel
  bool stopped_locked() const { return commit_error_ || cancelled_ || write_failed_; }

  grpc::CallbackServerContext* ctx_;
  ServerState& state_;
  GroupCommit& group_;
  CommitPool& pool_;
  std::atomic<int64_t>& awaiting_commit_;

  std::mutex mu_;
  v1::PushSamplesRequest request_;  // the read in flight writes here
  int64_t run_id_ = 0;
  bool first_ = true;
  bool reading_ = false;     // a read in flight
  bool reads_over_ = false;  // the client closed its side, or a batch was refused
  std::deque<BatchToIngest> pending_;
  std::size_t pending_bytes_ = 0;
  bool committing_ = false;  // a commit task posted or running
  std::deque<v1::PushSamplesResponse> acks_;  // front: being written when writing_
  bool writing_ = false;
  std::optional<grpc::Status> read_error_;    // a refused batch
  std::optional<grpc::Status> commit_error_;  // a failed commit
  bool cancelled_ = false;
  bool write_failed_ = false;  // the client is gone
  int busy_ = 0;
  bool finished_ = false;
};

}  // namespace seaprop::server
