#include "server/series/series_query.h"

#include <algorithm>

#include "server/series/min_max_decimator.h"
#include "server/storage/sample_store.h"

namespace seaprop::server {
namespace {

std::vector<int> selected_channels(const SeriesQuery& q, int run_channels) {
  if (!q.channels.empty()) return q.channels;
  std::vector<int> all(run_channels);
  for (int i = 0; i < run_channels; ++i) all[i] = i;
  return all;
}

// Rows and time span of the selection from chunk metadata only (no blob
// reads): rows is an upper bound (edge chunks may lie partly outside).
struct Extent {
  int64_t rows = 0;
  double t_first = 0, t_last = 0;
};

Result<Extent> selection_extent(Connection& c, const SeriesQuery& q) {
  auto st = c.prepare(
      "SELECT COALESCE(SUM(last_step - first_step + 1), 0), MIN(t_first_s), MAX(t_last_s) FROM sample_chunks "
      "WHERE run_id = ? AND t_last_s >= ? AND t_first_s <= ?");
  if (!st.is_ok()) return st.status();
  RETURN_IF_ERROR((*st)->bind(1, q.run_id).bind(2, q.t_start_s).bind(3, q.t_end_s).step());
  Extent e;
  e.rows = (*st)->column_int(0);
  e.t_first = std::max(q.t_start_s, (*st)->column_double(1));
  e.t_last = std::min(q.t_end_s, (*st)->column_double(2));
  return e;
}

}  // namespace

Result<SeriesResult> query_series(Connection& c, const SeriesQuery& q, int run_channels) {
  const std::vector<int> sel = selected_channels(q, run_channels);
  const int n = static_cast<int>(sel.size());
  SeriesResult out;
  out.channel_count = n;
  ASSIGN_OR_RETURN(auto extent, selection_extent(c, q));
  out.source_rows = extent.rows;
  std::vector<double> row(n);
  auto load_row = [&](const ChunkView& v, int64_t i) {
    const unsigned char* values = v.raw + 8 * v.rows;
    for (int k = 0; k < n; ++k) row[k] = chunk_double(values, i * v.channel_count + sel[k]);
  };

  if (q.max_points > 0 && extent.rows > q.max_points) {
    out.decimated = true;
    MinMaxDecimator dec(n, q.max_points / 2, extent.t_first, extent.t_last);
    Status s = visit_chunks(c, q.run_id, q.t_start_s, q.t_end_s, [&](const ChunkView& v) {
      for (int64_t i = 0; i < v.rows; ++i) {
        const double t = chunk_double(v.raw, i);
        if (t < q.t_start_s || t > q.t_end_s) continue;
        load_row(v, i);
        dec.add(t, row.data());
      }
    });
    if (!s.is_ok()) return s;
    dec.finish();
    out.source_rows = dec.rows_in();
    out.times_s = dec.times_s();
    out.values = dec.values();
    return out;
  }

  // Raw rows from from_step, at most max_rows (the whole selection when it
  // fits the point budget).
  const int64_t limit = q.max_points > 0 ? q.max_points : q.max_rows;
  out.first_step = -1;
  Status s = visit_chunks(c, q.run_id, q.t_start_s, q.t_end_s, [&](const ChunkView& v) {
    for (int64_t i = 0; i < v.rows; ++i) {
      const int64_t step = v.first_step + i;
      if (step < q.from_step || out.next_step >= 0) continue;
      const double t = chunk_double(v.raw, i);
      if (t < q.t_start_s || t > q.t_end_s) continue;
      if (static_cast<int64_t>(out.times_s.size()) >= limit) {
        out.next_step = step;
        continue;
      }
      if (out.first_step < 0) out.first_step = step;
      load_row(v, i);
      out.times_s.push_back(t);
      out.values.insert(out.values.end(), row.begin(), row.end());
    }
  });
  if (!s.is_ok()) return s;
  if (out.first_step < 0) out.first_step = q.from_step;
  return out;
}

}  // namespace seaprop::server
