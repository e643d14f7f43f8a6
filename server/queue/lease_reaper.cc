#include "server/queue/lease_reaper.h"

#include <spdlog/spdlog.h>

namespace seaprop::server {

LeaseReaper::LeaseReaper(JobQueue& queue, int interval_ms, ServerMetrics* metrics)
    : queue_(queue), interval_ms_(interval_ms), metrics_(metrics), thread_([this] { loop(); }) {}

LeaseReaper::~LeaseReaper() { stop(); }

void LeaseReaper::stop() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LeaseReaper::loop() {
  std::unique_lock lock(mu_);
  while (!stopping_) {
    cv_.wait_for(lock, std::chrono::milliseconds(interval_ms_), [&] { return stopping_; });
    if (stopping_) break;
    lock.unlock();
    auto r = queue_.reap_expired();
    if (!r.is_ok()) {
      spdlog::error("event=reap_failed error=\"{}\"", r.status().message());
    } else {
      for (int64_t id : *r) spdlog::warn("event=lease_expired run={}", id);
      if (metrics_) metrics_->leases_expired(static_cast<int64_t>(r->size()));
    }
    lock.lock();
  }
}

}  // namespace seaprop::server
