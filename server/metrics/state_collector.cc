#include "server/metrics/state_collector.h"

#include <spdlog/spdlog.h>

#include "server/storage/run_store.h"

namespace seaprop::server {
namespace {

prometheus::MetricFamily family(const char* name, const char* help, prometheus::MetricType type) {
  prometheus::MetricFamily f;
  f.name = name;
  f.help = help;
  f.type = type;
  return f;
}

prometheus::MetricFamily gauge(const char* name, const char* help, double value) {
  prometheus::MetricFamily f = family(name, help, prometheus::MetricType::Gauge);
  f.metric.emplace_back().gauge.value = value;
  return f;
}

}  // namespace

std::vector<prometheus::MetricFamily> StateCollector::Collect() const {
  std::vector<prometheus::MetricFamily> out;
  std::map<RunState, int64_t> counts;
  Status s = db_.read([&](Connection& c) {
    ASSIGN_OR_RETURN(counts, count_runs_by_state(c));
    return Status::ok();
  });
  if (s.is_ok()) {
    prometheus::MetricFamily runs = family("seaprop_runs", "Runs in each state, read from the database at scrape time",
                                           prometheus::MetricType::Gauge);
    for (const auto& [state, count] : counts) {
      prometheus::ClientMetric& m = runs.metric.emplace_back();
      m.label.push_back({"state", run_state_name(state)});
      m.gauge.value = static_cast<double>(count);
    }
    out.push_back(std::move(runs));
  } else {
    spdlog::warn("event=metrics_runs_unavailable error=\"{}\"", s.message());
  }
  const WatcherStats w = fanout_.watcher_stats();
  out.push_back(
      gauge("seaprop_watchers", "Open watchers: WatchRun streams subscribed to the live fan-out", w.watchers));
  out.push_back(gauge("seaprop_watcher_max_lag_steps",
                      "Largest number of steps a watcher is behind the newest step of its run "
                      "(stored when it subscribed, or published since)",
                      static_cast<double>(w.max_lag_steps)));
  prometheus::MetricFamily overflows =
      family("seaprop_watcher_buffer_overflows_total",
             "Times a watcher fell behind its live buffer (limits.watcher_buffer_rows) and re-read storage",
             prometheus::MetricType::Counter);
  overflows.metric.emplace_back().counter.value = static_cast<double>(w.buffer_overflows);
  out.push_back(std::move(overflows));
  return out;
}

}  // namespace seaprop::server
