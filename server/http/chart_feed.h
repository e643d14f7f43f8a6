// ChartFeed: a run's sample batches, as a watcher delivers them, turned into
// the web monitor's chart updates (the SSE `samples` events), decimated for a
// browser.
//
// A browser redraws a chart per update; fed every step of a fast run it
// would spend its time drawing. So:
// - Stored history (steps below `replay_end_step`, what the run had when the
//   page subscribed) is sent batch by batch as it is read, each batch
//   decimated to its share of `replay_points`: the whole history is about
//   replay_points points per chart, however long the run.
// - Live rows are collected and sent at most every `live_interval`, each
//   update at most `live_points` points: live_points / live_interval points
//   per second per chart (30 per 100 ms = 300/s by default).
// Decimation is MinMaxDecimator's (server/series/): every bucket's minimum
// and maximum of every channel stay, so no peak is lost. An update covers
// the steps [first_step, next_step) whole, whatever points it keeps: a page
// that resumes from next_step (Last-Event-ID) sees each step once.
//
// Plain class, one thread (the stream's); memory is bounded by
// max_pending_rows rows of the selected channels.
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "server/storage/records.h"

namespace seaprop::server {

struct ChartFeedOptions {
  int replay_points = 2000;
  int live_points = 30;
  std::chrono::milliseconds live_interval{100};
  int64_t max_pending_rows = 8192;  // an update is sent early at this many
};

struct ChartUpdate {
  int64_t first_step = 0;
  int64_t next_step = 0;                    // one past the last step covered
  int64_t source_rows = 0;                  // = next_step - first_step
  std::vector<double> times_s;              // the kept points
  std::vector<std::vector<double>> values;  // per selected channel, parallel to times_s
};

class ChartFeed {
 public:
  using Clock = std::chrono::steady_clock;
  // `channels`: indices into the run's channel list of the charted channels.
  ChartFeed(std::vector<int> channels, int64_t replay_end_step, ChartFeedOptions options = {});

  // Rows in step order, contiguous with the previous ones.
  void add(const SampleRows& rows, Clock::time_point now);
  // The next update if one is due at `now` (or any pending rows when
  // `force`, e.g. before the final state).
  std::optional<ChartUpdate> take(Clock::time_point now, bool force = false);
  // How long until the pending rows are due (`idle` when none are pending).
  std::chrono::milliseconds wait_hint(Clock::time_point now, std::chrono::milliseconds idle) const;

 private:
  ChartUpdate decimate(int max_points) const;

  std::vector<int> channels_;
  int64_t replay_end_step_;
  ChartFeedOptions options_;
  // Pending rows of the selected channels.
  SampleRows pending_;
  bool pending_is_replay_ = false;
  Clock::time_point last_live_{};
};

}  // namespace seaprop::server
