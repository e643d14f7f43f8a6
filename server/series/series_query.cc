#include "server/series/series_query.h"

#include <algorithm>

#include "server/series/min_max_decimator.h"
#include "server/storage/chunk_extremes.h"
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

// Feeds rows [begin, end) of a chunk to the decimator, read from its blob
// (times, then the rows' values: sample_store.h), those outside the query's
// time range skipped.
Status add_rows(ChunkBlobReader& blob, const ChunkSummaryView& v, int64_t begin, int64_t end, const SeriesQuery& q,
                const std::vector<int>& sel, MinMaxDecimator& dec, std::vector<double>& times,
                std::vector<double>& values, std::vector<double>& row) {
  const int64_t count = end - begin, channels = v.channel_count;
  times.resize(static_cast<size_t>(count));
  values.resize(static_cast<size_t>(count * channels));
  RETURN_IF_ERROR(blob.read(8 * begin, 8 * count, times.data()));
  RETURN_IF_ERROR(blob.read(8 * (v.rows + begin * channels), 8 * count * channels, values.data()));
  for (int64_t i = 0; i < count; ++i) {
    if (times[i] < q.t_start_s || times[i] > q.t_end_s) continue;
    for (size_t k = 0; k < sel.size(); ++k) row[k] = values[i * channels + sel[k]];
    dec.add(times[i], row.data());
  }
  return Status::ok();
}

// The decimation from the chunks' per-block extremes (chunk_extremes.h):
// a block inside the time range and one bucket adds its extremes, any other
// block (cut by a bucket edge or the range, a first value NaN, or a chunk
// stored without extremes) its rows. The same result as adding every row.
Status decimate(Connection& c, const SeriesQuery& q, const std::vector<int>& sel, MinMaxDecimator& dec) {
  const size_t n = sel.size();
  ChunkBlobReader blob(c);
  std::vector<double> times, values, row(n), lo(n), hi(n);
  std::vector<long> lo_at(n), hi_at(n);
  return visit_chunk_summaries(c, q.run_id, q.t_start_s, q.t_end_s, [&](const ChunkSummaryView& v) -> Status {
    for (int k : sel)
      if (k < 0 || k >= v.channel_count)
        return Status::data_loss("sample chunk at step " + std::to_string(v.first_step) + " has " +
                                 std::to_string(v.channel_count) + " channels");
    RETURN_IF_ERROR(blob.open(v.chunk_id));
    const ChunkExtremes e(v.extremes, v.extremes_bytes, v.rows, v.channel_count, v.block_rows);
    if (v.extremes == nullptr || !e.valid()) return add_rows(blob, v, 0, v.rows, q, sel, dec, times, values, row);
    for (int64_t b = 0; b < e.blocks(); ++b) {
      const double t0 = e.t_first_s(b), t1 = e.t_last_s(b);
      bool whole = t0 >= q.t_start_s && t1 <= q.t_end_s && dec.bucket_of(t0) == dec.bucket_of(t1);
      for (size_t k = 0; whole && k < n; ++k) {
        lo[k] = e.min(b, sel[k]), hi[k] = e.max(b, sel[k]);
        lo_at[k] = e.min_row(b, sel[k]), hi_at[k] = e.max_row(b, sel[k]);
        whole = lo_at[k] != ChunkExtremes::kFirstIsNaN;
      }
      if (whole)
        dec.add_block(t0, t1, static_cast<long>(e.block_end(b) - e.block_begin(b)), lo.data(), hi.data(), lo_at.data(),
                      hi_at.data());
      else
        RETURN_IF_ERROR(add_rows(blob, v, e.block_begin(b), e.block_end(b), q, sel, dec, times, values, row));
    }
    return Status::ok();
  });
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
    Status s = decimate(c, q, sel, dec);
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
