#include "server/metrics/server_metrics.h"

#include <prometheus/text_serializer.h>

#include <algorithm>

namespace seaprop::server {
namespace {

// From a worker picking a run up at once to runs queued behind a day of
// others.
const prometheus::Histogram::BucketBoundaries kQueueWaitBuckets = {0.1, 0.5, 1,   5,    10,    30,
                                                                   60,  300, 900, 3600, 14400, 86400};

prometheus::Counter& counter(prometheus::Registry& r, const char* name, const char* help) {
  return prometheus::BuildCounter().Name(name).Help(help).Register(r).Add({});
}

}  // namespace

ServerMetrics::ServerMetrics(Database& db, const SampleFanout& fanout)
    : registry_(std::make_shared<prometheus::Registry>()),
      state_(std::make_shared<StateCollector>(db, fanout)),
      ingested_samples_(counter(*registry_, "seaprop_ingested_samples_total",
                                "Samples (time steps, all channels) stored by PushSamples; rate() is samples/s")),
      ingested_duplicates_(counter(*registry_, "seaprop_ingested_duplicate_samples_total",
                                   "Samples PushSamples received that were already stored (a worker's retry)")),
      ingested_batches_(counter(*registry_, "seaprop_ingested_batches_total",
                                "PushSamples batches committed (one transaction each)")),
      queue_wait_(prometheus::BuildHistogram()
                      .Name("seaprop_queue_wait_seconds")
                      .Help("Time a run waited in QUEUED (since submission or its requeue) until a worker leased it")
                      .Register(*registry_)
                      .Add({}, kQueueWaitBuckets)),
      lease_expiries_(counter(*registry_, "seaprop_lease_expiries_total",
                              "Attempts ended by the lease reaper because their worker stopped heartbeating")),
      rpc_(*registry_, {"seaprop.v1.CaseService", "seaprop.v1.RunService", "seaprop.v1.WorkerService"}) {}

void ServerMetrics::ingested_batch(int64_t stored_rows, int64_t duplicate_rows) {
  ingested_batches_.Increment();
  if (stored_rows > 0) ingested_samples_.Increment(static_cast<double>(stored_rows));
  if (duplicate_rows > 0) ingested_duplicates_.Increment(static_cast<double>(duplicate_rows));
}

void ServerMetrics::leased(double queue_wait_s) { queue_wait_.Observe(std::max(0.0, queue_wait_s)); }

void ServerMetrics::leases_expired(int64_t count) {
  if (count > 0) lease_expiries_.Increment(static_cast<double>(count));
}

std::vector<std::weak_ptr<prometheus::Collectable>> ServerMetrics::collectables() const { return {registry_, state_}; }

std::string ServerMetrics::text() const {
  std::vector<prometheus::MetricFamily> families = registry_->Collect();
  for (auto& f : state_->Collect()) families.push_back(std::move(f));
  return prometheus::TextSerializer().Serialize(families);
}

}  // namespace seaprop::server
