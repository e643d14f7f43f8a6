#include "server/fanout/sample_fanout.h"

#include <algorithm>

namespace seaprop::server {

Result<std::unique_ptr<Watcher>> SampleFanout::subscribe(int64_t run_id, int64_t from_step, int64_t stored_steps) {
  std::lock_guard lock(mu_);
  if (shutting_down_) return Status::unavailable("server shutting down: watch again when it is back");
  auto& list = watchers_[run_id];
  if (static_cast<int>(list.size()) >= options_.max_watchers_per_run) {
    return Status::resource_exhausted("limits.watchers_per_run: run " + std::to_string(run_id) + " already has " +
                                      std::to_string(list.size()) + " watchers");
  }
  std::unique_ptr<Watcher> w(new Watcher(*this, run_id, std::max<int64_t>(0, from_step), stored_steps));
  list.push_back(w.get());
  return w;
}

void SampleFanout::shutdown() {
  std::lock_guard lock(mu_);
  shutting_down_ = true;
  for (auto& [run_id, list] : watchers_) {
    for (Watcher* w : list) w->push_shutdown();
  }
}

void SampleFanout::unsubscribe(int64_t run_id, Watcher* w) {
  std::lock_guard lock(mu_);
  auto it = watchers_.find(run_id);
  if (it == watchers_.end()) return;
  std::erase(it->second, w);
  if (it->second.empty()) watchers_.erase(it);
}

template <typename F>
void SampleFanout::for_each_watcher(int64_t run_id, F&& f) {
  // Holding mu_ keeps watchers alive (unsubscribe takes it); each push takes
  // only the watcher's own short mutex.
  std::lock_guard lock(mu_);
  auto it = watchers_.find(run_id);
  if (it == watchers_.end()) return;
  for (Watcher* w : it->second) f(*w);
}

void SampleFanout::publish(int64_t run_id, std::shared_ptr<const SampleRows> rows) {
  for_each_watcher(run_id, [&](Watcher& w) { w.push(rows); });
}

void SampleFanout::publish_event(const EventRecord& event) {
  for_each_watcher(event.run_id, [&](Watcher& w) { w.push_event(event); });
}

void SampleFanout::publish_final(int64_t run_id) {
  for_each_watcher(run_id, [&](Watcher& w) { w.push_final(); });
}

int SampleFanout::watcher_count(int64_t run_id) const {
  std::lock_guard lock(mu_);
  auto it = watchers_.find(run_id);
  return it == watchers_.end() ? 0 : static_cast<int>(it->second.size());
}

WatcherStats SampleFanout::watcher_stats() const {
  WatcherStats stats;
  stats.buffer_overflows = buffer_overflows_.load(std::memory_order_relaxed);
  std::lock_guard lock(mu_);
  for (const auto& [run_id, list] : watchers_) {
    stats.watchers += static_cast<int>(list.size());
    for (const Watcher* w : list) stats.max_lag_steps = std::max(stats.max_lag_steps, w->lag_steps());
  }
  return stats;
}

Watcher::~Watcher() { fanout_.unsubscribe(run_id_, this); }

void Watcher::advance_to(int64_t step) {
  next_step_ = step;
  sent_step_.store(step, std::memory_order_relaxed);
}

int64_t Watcher::lag_steps() const {
  return std::max<int64_t>(0, newest_step_.load(std::memory_order_relaxed) - sent_step_.load(std::memory_order_relaxed));
}

void Watcher::push(std::shared_ptr<const SampleRows> rows) {
  // Publishes of a run are serialized by SampleFanout::mu_; max() because a
  // retried batch may end before the newest.
  if (rows->end_step() > newest_step_.load(std::memory_order_relaxed))
    newest_step_.store(rows->end_step(), std::memory_order_relaxed);
  {
    std::lock_guard lock(mu_);
    if (lagging_) return;  // reading from storage; live rows are not needed
    if (live_rows_ + rows->rows() > fanout_.options().buffer_rows) {
      live_.clear();
      live_rows_ = 0;
      lagging_ = true;
      ++lag_count_;
      fanout_.buffer_overflows_.fetch_add(1, std::memory_order_relaxed);
    } else {
      live_rows_ += rows->rows();
      live_.push_back(std::move(rows));
    }
  }
  cv_.notify_one();
}

void Watcher::push_event(const EventRecord& e) {
  {
    std::lock_guard lock(mu_);
    if (events_.size() >= 64) events_.pop_front();  // best-effort, bounded
    events_.push_back(e);
  }
  cv_.notify_one();
}

void Watcher::push_final() {
  {
    std::lock_guard lock(mu_);
    final_seen_ = true;
  }
  cv_.notify_one();
}

void Watcher::cancel() {
  {
    std::lock_guard lock(mu_);
    cancelled_ = true;
  }
  cv_.notify_one();
}

void Watcher::push_shutdown() {
  {
    std::lock_guard lock(mu_);
    shutdown_ = true;
  }
  cv_.notify_one();
}

int Watcher::lag_count() const {
  std::lock_guard lock(mu_);
  return lag_count_;
}

// Reads the next rows from storage; nullopt when storage has nothing beyond
// next_step_ (then the live buffer takes over).
Result<std::optional<WatchItem>> Watcher::catch_up() {
  {
    // Re-arm live buffering before reading storage: every batch committed
    // after this point reaches the buffer, every earlier one is in storage.
    std::lock_guard lock(mu_);
    lagging_ = false;
  }
  const FanoutOptions& options = fanout_.options();
  int64_t max_rows = options.replay_rows, reserved_bytes = 0;
  if (row_doubles_ > 0 && options.replay_burst_rows > max_rows) {
    const int64_t bytes = options.replay_burst_rows * row_doubles_ * int64_t{sizeof(double)};
    if (fanout_.replay_budget_->try_reserve(bytes)) {
      max_rows = options.replay_burst_rows;
      reserved_bytes = bytes;
    }
  }
  ReplayBudget* budget = reserved_bytes > 0 ? fanout_.replay_budget_.get() : nullptr;
  auto read = fanout_.source().read(run_id_, next_step_, max_rows);
  if (!read.is_ok()) {
    if (budget) budget->release(reserved_bytes);
    return read.status();
  }
  if (budget) {
    // What a short read (the end of the stored rows) did not use goes back now.
    const int64_t used = static_cast<int64_t>(read->times_s.size() + read->values.size()) * int64_t{sizeof(double)};
    budget->release(reserved_bytes - std::min(used, reserved_bytes));
    reserved_bytes = std::min(used, reserved_bytes);
  }
  // The rest goes back with the last copy of the rows: the caller holds them
  // until every message sliced from them is written.
  auto give_back = [owner = reserved_bytes > 0 ? fanout_.replay_budget_ : nullptr,
                    reserved_bytes](const SampleRows* r) {
    delete r;
    if (owner) owner->release(reserved_bytes);
  };
  std::shared_ptr<const SampleRows> rows(new SampleRows(std::move(*read)), give_back);
  if (rows->rows() == 0) return std::optional<WatchItem>();
  row_doubles_ = 1 + rows->channel_count;
  advance_to(rows->end_step());
  WatchItem item;
  item.kind = WatchItem::Kind::kSamples;
  item.rows = std::move(rows);
  return std::optional<WatchItem>(std::move(item));
}

// Under mu_: the next live item trimmed to next_step_, or nullopt.
std::optional<WatchItem> Watcher::take_live() {
  if (!events_.empty()) {
    WatchItem item;
    item.kind = WatchItem::Kind::kEvent;
    item.event = events_.front();
    events_.pop_front();
    return item;
  }
  while (!live_.empty()) {
    std::shared_ptr<const SampleRows> rows = live_.front();
    live_.pop_front();
    live_rows_ -= rows->rows();
    if (rows->end_step() <= next_step_) continue;  // already sent (replayed)
    if (rows->first_step > next_step_) {
      // Should not happen (storage holds every published row), but never
      // skip: go back to storage.
      catching_up_ = true;
      live_.clear();
      live_rows_ = 0;
      return std::nullopt;
    }
    if (rows->first_step < next_step_) {
      auto trimmed = std::make_shared<SampleRows>();
      const int64_t skip = next_step_ - rows->first_step;
      trimmed->first_step = next_step_;
      trimmed->channel_count = rows->channel_count;
      trimmed->times_s.assign(rows->times_s.begin() + skip, rows->times_s.end());
      trimmed->values.assign(rows->values.begin() + skip * rows->channel_count, rows->values.end());
      rows = std::move(trimmed);
    }
    advance_to(rows->end_step());
    WatchItem item;
    item.kind = WatchItem::Kind::kSamples;
    item.rows = std::move(rows);
    return item;
  }
  return std::nullopt;
}

Result<WatchItem> Watcher::next(std::chrono::milliseconds max_wait) {
  if (final_delivered_) return WatchItem{WatchItem::Kind::kFinal, nullptr, {}};
  const auto deadline = std::chrono::steady_clock::now() + max_wait;
  for (;;) {
    // Checked before each storage read too: a long catch-up ends at once.
    if (shutdown_) return WatchItem{WatchItem::Kind::kShutdown, nullptr, {}};
    if (catching_up_) {
      auto item = catch_up();
      if (!item.is_ok()) return item.status();
      if (item->has_value()) return std::move(**item);
      catching_up_ = false;
      bool final_published;
      {
        std::lock_guard lock(mu_);
        final_published = final_seen_;
      }
      ASSIGN_OR_RETURN(auto fin, fanout_.source().is_final(run_id_));
      if (final_published || fin) {
        // Final and storage exhausted: every sample has been delivered.
        final_delivered_ = true;
        return WatchItem{WatchItem::Kind::kFinal, nullptr, {}};
      }
    }
    std::unique_lock lock(mu_);
    if (cancelled_) return WatchItem{WatchItem::Kind::kCancelled, nullptr, {}};
    if (shutdown_) return WatchItem{WatchItem::Kind::kShutdown, nullptr, {}};
    if (lagging_) {
      catching_up_ = true;
      continue;
    }
    if (auto item = take_live()) return std::move(*item);
    if (catching_up_) continue;
    if (final_seen_) {
      // Final published after the last commit: drain storage, then final.
      catching_up_ = true;
      continue;
    }
    if (cv_.wait_until(lock, deadline, [&] {
          return cancelled_ || shutdown_ || lagging_ || final_seen_ || !live_.empty() || !events_.empty();
        })) {
      continue;
    }
    return WatchItem{WatchItem::Kind::kTimeout, nullptr, {}};
  }
}

}  // namespace seaprop::server
