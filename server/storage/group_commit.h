// GroupCommit: concurrent PushSamples streams share transactions.
//
// Each committed transaction costs an fsync (synchronous=FULL: 2-8 ms on
// this project's machine), whatever it holds. One transaction per pushed
// batch caps the whole server at ~150 batches/s, so many runs streaming at
// once (a CFD campaign) queue behind each other's fsyncs. Here a batch that
// arrives while another group is committing waits; the first waiting batch
// then commits every batch that queued behind it in one transaction (the
// leader/follower "group commit" of database logs). Nothing is acknowledged
// before the transaction holding it is durable.
//
// A batch's error must not cost the others theirs: when a group's
// transaction fails (a lease lost, storage full), the group is rolled back
// whole and each of its batches is ingested again in a transaction of its
// own, as a lone batch always is, so each gets exactly its own result.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>

#include "server/storage/sample_store.h"

namespace seaprop::server {

struct BatchToIngest {
  int64_t run_id = 0;
  std::string lease_id;
  std::vector<ChannelInfo> channels;  // the stream's first batch only
  SampleRows rows;
};

class GroupCommit {
 public:
  // At most this many batches per transaction (a batch is at most
  // limits.batch_samples rows): bounds a transaction's size and the wait of
  // its last batch.
  static constexpr std::size_t kMaxGroupBatches = 16;

  // Ingests `batch` (ingest_batch without keep_new_rows) in a transaction
  // shared with the batches of other streams that arrive meanwhile; returns
  // once that transaction has committed or failed. Thread-safe.
  Result<IngestResult> ingest(Database& db, const BatchToIngest& batch);
  // The same for consecutive batches of one stream, queued together so that
  // they share a transaction (at most kMaxGroupBatches per group): a stream
  // whose next batches arrived during its last commit pays one fsync for
  // them all. One result per batch, in order.
  std::vector<Result<IngestResult>> ingest_all(Database& db, const std::vector<const BatchToIngest*>& batches);

  // Groups committed (or tried) and the batches they held, for tests.
  struct Counts {
    int64_t groups = 0;
    int64_t batches = 0;
  };
  Counts counts() const;
  // Batches waiting or being committed now.
  std::size_t queued() const;

 private:
  struct Waiter {
    const BatchToIngest* batch = nullptr;
    Result<IngestResult> result = Status::internal("not ingested");
    bool done = false;
  };
  void commit_group(Database& db, const std::vector<Waiter*>& group);

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Waiter*> queue_;  // front: the leader, committing or about to
  Counts counts_;
};

}  // namespace seaprop::server
