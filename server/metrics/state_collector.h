// StateCollector: the metrics read at scrape time rather than counted as
// things happen, so that they agree with what the server shows elsewhere:
//
//   seaprop_runs{state}                      gauge: runs in each state, from
//       the database (what ListRuns with a state filter pages through)
//   seaprop_watchers                         gauge: open watchers (WatchRun
//       streams subscribed to the fan-out)
//   seaprop_watcher_max_lag_steps            gauge: the slowest watcher's
//       steps behind its run's newest step (SampleFanout::watcher_stats)
//   seaprop_watcher_buffer_overflows_total   counter: live buffers dropped
//       for a watcher that fell behind (it re-reads storage)
//
// One read transaction (a GROUP BY over the runs' state column) and one pass
// over the fan-out's watchers per scrape.
#pragma once

#include <prometheus/collectable.h>
#include <prometheus/metric_family.h>

#include <vector>

#include "server/fanout/sample_fanout.h"
#include "server/storage/database.h"

namespace seaprop::server {

class StateCollector : public prometheus::Collectable {
 public:
  StateCollector(Database& db, const SampleFanout& fanout) : db_(db), fanout_(fanout) {}
  // Without seaprop_runs when the database cannot be read (logged).
  std::vector<prometheus::MetricFamily> Collect() const override;

 private:
  Database& db_;
  const SampleFanout& fanout_;
};

}  // namespace seaprop::server
