#include "server/storage/group_commit.h"

#include <algorithm>

namespace seaprop::server {

Result<IngestResult> GroupCommit::ingest(Database& db, const BatchToIngest& batch) {
  return std::move(ingest_all(db, {&batch}).front());
}

std::vector<Result<IngestResult>> GroupCommit::ingest_all(Database& db,
                                                          const std::vector<const BatchToIngest*>& batches) {
  std::vector<Waiter> mine(batches.size());
  for (std::size_t i = 0; i < batches.size(); ++i) mine[i].batch = batches[i];
  const auto is_mine = [&](const Waiter* w) {
    return std::any_of(mine.begin(), mine.end(), [w](const Waiter& m) { return &m == w; });
  };
  std::unique_lock lock(mu_);
  for (Waiter& w : mine) queue_.push_back(&w);
  // Groups are taken from the front in order, so the last of mine is done
  // last. A waiter of mine at the front (not yet done) leads the next group.
  while (!mine.empty() && !mine.back().done) {
    cv_.wait(lock, [&] { return mine.back().done || is_mine(queue_.front()); });
    if (mine.back().done) break;
    const std::size_t n = std::min(queue_.size(), kMaxGroupBatches);
    std::vector<Waiter*> group(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
    lock.unlock();
    commit_group(db, group);  // batches arriving now queue behind this group
    lock.lock();
    for (Waiter* w : group) {
      w->done = true;
      queue_.pop_front();
    }
    cv_.notify_all();  // this group's followers, and the next group's leader
  }
  std::vector<Result<IngestResult>> results;
  results.reserve(mine.size());
  for (Waiter& w : mine) results.push_back(std::move(w.result));
  return results;
}

void GroupCommit::commit_group(Database& db, const std::vector<Waiter*>& group) {
  auto ingest_one = [](Connection& c, const BatchToIngest& b) {
    return ingest_batch(c, b.run_id, b.lease_id, b.channels, b.rows, /*keep_new_rows=*/false);
  };
  std::vector<Result<IngestResult>> results;
  const Status shared = db.write([&](Connection& c) -> Status {
    for (const Waiter* w : group) {
      results.push_back(ingest_one(c, *w->batch));
      if (!results.back().is_ok()) return results.back().status();
    }
    return Status::ok();
  });
  if (shared.is_ok()) {
    for (std::size_t i = 0; i < group.size(); ++i) group[i]->result = std::move(results[i]);
  } else if (group.size() == 1) {
    group[0]->result = shared;  // with its storage-full description (Database::write)
  } else {
    // Rolled back whole: each batch again alone, for its own result.
    for (Waiter* w : group) {
      IngestResult ingested;
      const Status alone = db.write([&](Connection& c) -> Status {
        ASSIGN_OR_RETURN(ingested, ingest_one(c, *w->batch));
        return Status::ok();
      });
      w->result = alone.is_ok() ? Result<IngestResult>(std::move(ingested)) : Result<IngestResult>(alone);
    }
  }
  std::lock_guard lock(mu_);
  counts_.groups += 1;
  counts_.batches += static_cast<int64_t>(group.size());
}

std::size_t GroupCommit::queued() const {
  std::lock_guard lock(mu_);
  return queue_.size();
}

GroupCommit::Counts GroupCommit::counts() const {
  std::lock_guard lock(mu_);
  return counts_;
}

}  // namespace seaprop::server
