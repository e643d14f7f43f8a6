// query_series(): a run's stored samples for GetSeries: a channel subset, a
// time range, and either raw rows (paged by step) or a min/max-preserving
// decimation (MinMaxDecimator) to a point budget. Reads the chunk blobs in
// place, one chunk at a time, so memory is bounded by the output.
#pragma once

#include <limits>
#include <vector>

#include "server/storage/database.h"

namespace seaprop::server {

struct SeriesQuery {
  int64_t run_id = 0;
  std::vector<int> channels;   // indices into the run's channel list; empty = all
  double t_start_s = -std::numeric_limits<double>::infinity();
  double t_end_s = std::numeric_limits<double>::infinity();
  int max_points = 0;          // 0 = raw rows
  int64_t from_step = 0;       // raw mode
  int64_t max_rows = 100000;   // raw mode page size (limits.series_points)
};

struct SeriesResult {
  int channel_count = 0;
  std::vector<double> times_s;
  std::vector<double> values;  // row-major
  bool decimated = false;
  int64_t first_step = 0;
  int64_t next_step = -1;      // raw mode: first step not returned; -1 when done
  int64_t source_rows = 0;
};

// `run_channels` is the run's channel count.
Result<SeriesResult> query_series(Connection& c, const SeriesQuery& query, int run_channels);

}  // namespace seaprop::server
