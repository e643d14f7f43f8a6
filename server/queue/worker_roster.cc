#include "server/queue/worker_roster.h"

#include <algorithm>

namespace seaprop::server {

WorkerRoster::WorkerRoster(int64_t window_ms, Clock clock) : window_ms_(window_ms), clock_(std::move(clock)) {}

void WorkerRoster::saw(const WorkerOffer& offer) {
  std::lock_guard lock(mutex_);
  workers_[offer.worker_id] = {offer, clock_()};
  drop_oldest_over_limit();
}

void WorkerRoster::touch(const std::string& worker_id) {
  std::lock_guard lock(mutex_);
  if (auto it = workers_.find(worker_id); it != workers_.end()) it->second.at_ms = clock_();
}

void WorkerRoster::drop_oldest_over_limit() {
  while (workers_.size() > kMaxWorkers) {
    auto oldest = std::min_element(workers_.begin(), workers_.end(),
                                   [](const auto& a, const auto& b) { return a.second.at_ms < b.second.at_ms; });
    workers_.erase(oldest);
  }
}

std::string describe_needed_worker(const RunBackend& backend, const std::string& model) {
  std::string text = "a worker with backend " + backend.name + " (model " + model + ")";
  if (backend.ranks > 1) text += " and >= " + std::to_string(backend.ranks) + " ranks";
  return text;
}

std::string WorkerRoster::waiting_for(const RunRecord& run) const {
  if (run.state != RunState::kQueued) return "";
  const int64_t since = clock_() - window_ms_;
  int recent = 0;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, seen] : workers_) {
      if (seen.at_ms < since) continue;
      ++recent;
      if (seen.offer.can_run(run.backend, run.model)) return "";
    }
  }
  const std::string window = std::to_string(window_ms_ / 1000) + " s";
  const std::string need = describe_needed_worker(run.backend, run.model);
  if (recent == 0) return need + ": no worker seen in the last " + window;
  return need + ": none of the " + std::to_string(recent) + (recent == 1 ? " worker" : " workers") +
         " seen in the last " + window + " has it";
}

}  // namespace seaprop::server
