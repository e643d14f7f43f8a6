// ServerMetrics: the Prometheus metrics of seaprop-server (docs/architecture.md,
// "Metrics"). It owns the registry and is handed to the services and the
// lease reaper, which count what happens; StateCollector reads the runs'
// states and the watchers at scrape time; RpcMetrics times every call. It
// serves nothing itself: MetricsEndpoint exposes it over HTTP, and tests
// read text() without a port.
//
// Counting is cheap enough for the ingest path: a counter is an atomic
// double (compare-and-swap, no lock), incremented once per committed batch,
// never per sample. Histograms take a short mutex, once per RPC or lease.
#pragma once

#include <prometheus/counter.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "server/fanout/sample_fanout.h"
#include "server/metrics/rpc_metrics.h"
#include "server/metrics/state_collector.h"
#include "server/storage/database.h"

namespace seaprop::server {

class ServerMetrics {
 public:
  // `db` and `fanout` are read at each collection and must outlive this.
  ServerMetrics(Database& db, const SampleFanout& fanout);

  // A PushSamples batch committed: rows new to storage and rows it already had.
  void ingested_batch(int64_t stored_rows, int64_t duplicate_rows);
  // A run was leased after waiting queue_wait_s in QUEUED.
  void leased(double queue_wait_s);
  // The reaper ended `count` attempts whose lease expired.
  void leases_expired(int64_t count);
  RpcMetrics& rpc() { return rpc_; }

  // What an Exposer serves (the registry and the collector).
  std::vector<std::weak_ptr<prometheus::Collectable>> collectables() const;
  // Everything in the text exposition format, as /metrics serves it (less
  // the exposer's own exposer_* metrics).
  std::string text() const;

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  std::shared_ptr<StateCollector> state_;
  prometheus::Counter& ingested_samples_;
  prometheus::Counter& ingested_duplicates_;
  prometheus::Counter& ingested_batches_;
  prometheus::Histogram& queue_wait_;
  prometheus::Counter& lease_expiries_;
  RpcMetrics rpc_;
};

}  // namespace seaprop::server
