#include "server/storage/sample_store.h"

#include <bit>
#include <cstring>
#include <memory>

#include "server/storage/chunk_extremes.h"
#include "server/storage/run_store.h"

namespace seaprop::server {

static_assert(std::endian::native == std::endian::little, "chunk blobs are little-endian doubles");

double chunk_double(const unsigned char* base, int64_t index) {
  double v;
  std::memcpy(&v, base + index * 8, sizeof v);
  return v;
}

namespace {

struct RunCursor {
  int64_t stored_steps;
  int channel_count;
};

Result<RunCursor> run_cursor(Connection& c, int64_t run_id) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT stored_steps, channels FROM runs WHERE id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run_id).step());
  if (!row) return Status::not_found("run " + std::to_string(run_id) + " not found");
  return RunCursor{st->column_int(0), static_cast<int>(channels_from_json(st->column_text(1)).size())};
}

}  // namespace

Result<IngestResult> ingest_batch(Connection& c, int64_t run_id, const std::string& lease_id,
                                  const std::vector<ChannelInfo>& channels, const SampleRows& rows,
                                  bool keep_new_rows) {
  RETURN_IF_ERROR(check_lease(c, run_id, lease_id));
  if (!channels.empty()) RETURN_IF_ERROR(set_channels(c, run_id, channels));
  IngestResult out;
  ASSIGN_OR_RETURN(out.appended, append_samples(c, run_id, rows, keep_new_rows));
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT cancel_requested FROM runs WHERE id = ?"));
  RETURN_IF_ERROR(st->bind(1, run_id).step());
  out.cancel_requested = st->column_int(0) != 0;
  return out;
}

Status set_channels(Connection& c, int64_t run_id, const std::vector<ChannelInfo>& channels) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT channels FROM runs WHERE id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run_id).step());
  if (!row) return Status::not_found("run " + std::to_string(run_id) + " not found");
  const std::vector<ChannelInfo> stored = channels_from_json(st->column_text(0));
  if (!stored.empty()) {
    if (stored == channels) return Status::ok();
    return Status::failed_precondition("channels: must equal the run's stored channel list (" +
                                       std::to_string(stored.size()) + " channels, first '" + stored[0].name + "')");
  }
  ASSIGN_OR_RETURN(auto up, c.prepare("UPDATE runs SET channels = ? WHERE id = ?"));
  return up->bind_text(1, channels_to_json(channels)).bind(2, run_id).run();
}

Result<AppendResult> append_samples(Connection& c, int64_t run_id, const SampleRows& rows, bool keep_new_rows) {
  ASSIGN_OR_RETURN(auto cur, run_cursor(c, run_id));
  if (cur.channel_count == 0) return Status::failed_precondition("channels: the run has no channel list yet; send it first");
  if (rows.channel_count != cur.channel_count) {
    return Status::invalid_argument("channel_count: must equal the run's " + std::to_string(cur.channel_count) +
                                    " channels, got " + std::to_string(rows.channel_count));
  }
  if (rows.first_step > cur.stored_steps) {
    return Status::failed_precondition("first_step: gap, expected step " + std::to_string(cur.stored_steps) +
                                       ", got " + std::to_string(rows.first_step));
  }
  AppendResult out;
  const int64_t skip = std::min(rows.rows(), cur.stored_steps - rows.first_step);
  out.duplicate_rows = skip;
  out.accepted_rows = rows.rows() - skip;
  out.stored_steps = cur.stored_steps + out.accepted_rows;
  if (out.accepted_rows == 0) return out;

  const int n = rows.channel_count;
  const int64_t first = cur.stored_steps, count = out.accepted_rows;
  const double* times = rows.times_s.data() + skip;
  const double* values = rows.values.data() + skip * n;
  // The blob straight from the caller's rows: one copy, no zero fill (a
  // 10 000-row batch is 1.7 MB; copies and page faults were most of the
  // server's ingest CPU).
  const size_t time_bytes = 8 * static_cast<size_t>(count), blob_bytes = time_bytes * (1 + n);
  const auto blob = std::make_unique_for_overwrite<unsigned char[]>(blob_bytes);
  std::memcpy(blob.get(), times, time_bytes);
  std::memcpy(blob.get() + time_bytes, values, time_bytes * n);
  if (keep_new_rows) {
    SampleRows& nr = out.new_rows;
    nr.first_step = first;
    nr.channel_count = n;
    nr.times_s.assign(times, times + count);
    nr.values.assign(values, values + count * n);
  }

  auto ins = c.prepare(
      "INSERT INTO sample_chunks(run_id, first_step, last_step, t_first_s, t_last_s, channel_count, data) "
      "VALUES(?, ?, ?, ?, ?, ?, ?)");
  if (!ins.is_ok()) return ins.status();
  Status s = (*ins)->bind(1, run_id).bind(2, first).bind(3, first + count - 1).bind(4, times[0])
                 .bind(5, times[count - 1]).bind(6, int64_t{n}).bind_blob_unowned(7, blob.get(), blob_bytes).run();
  if (!s.is_ok()) return s;
  const int64_t chunk_id = sqlite3_last_insert_rowid(c.raw());
  const std::string extremes = ChunkExtremes::encode(times, values, count, n, ChunkExtremes::kBlockRows);
  ASSIGN_OR_RETURN(auto ext, c.prepare("INSERT INTO sample_chunk_extremes(chunk_id, block_rows, data) VALUES(?, ?, ?)"));
  s = ext->bind(1, chunk_id).bind(2, int64_t{ChunkExtremes::kBlockRows}).bind_blob(3, extremes.data(), extremes.size()).run();
  if (!s.is_ok()) return s;
  ASSIGN_OR_RETURN(auto up, c.prepare("UPDATE runs SET stored_steps = ?, last_time_s = ? WHERE id = ?"));
  s = up->bind(1, out.stored_steps).bind(2, times[count - 1]).bind(3, run_id).run();
  if (!s.is_ok()) return s;
  return out;
}

Result<SampleRows> read_samples(Connection& c, int64_t run_id, int64_t from_step, int64_t max_rows) {
  // Only the rows asked for are read from each chunk (incremental blob I/O):
  // a watcher catching up reads 2048 rows at a time from chunks of up to
  // 10 000, and reading whole blobs read each one five times.
  auto st = c.prepare(
      "SELECT id, first_step, last_step, channel_count FROM sample_chunks "
      "WHERE run_id = ? AND last_step >= ? ORDER BY first_step");
  if (!st.is_ok()) return st.status();
  (*st)->bind(1, run_id).bind(2, from_step);
  // First the chunks' row ranges, so that the rows are allocated once at
  // their final size (a watcher's 16 384-row read spans two chunks; growing
  // the vectors chunk by chunk briefly held twice the rows and copied them).
  struct Range {
    int64_t chunk_id, chunk_rows, begin, end;
  };
  std::vector<Range> ranges;
  SampleRows out;
  out.first_step = from_step;
  int64_t total = 0;
  Status status = Status::ok();
  while (total < max_rows) {
    auto row = (*st)->step();
    if (!row.is_ok()) status = row.status();
    if (!row.is_ok() || !*row) break;
    const Statement& s = **st;
    const int64_t first = s.column_int(1), rows = s.column_int(2) - first + 1;
    out.channel_count = static_cast<int>(s.column_int(3));
    const int64_t begin = std::max<int64_t>(0, from_step - first);
    const int64_t end = std::min(rows, begin + (max_rows - total));
    ranges.push_back({s.column_int(0), rows, begin, end});
    total += end - begin;
  }
  (*st)->reset();
  if (!status.is_ok()) return status;
  const int64_t n = out.channel_count;
  out.times_s.resize(static_cast<size_t>(total));
  out.values.resize(static_cast<size_t>(total * n));
  ChunkBlobReader blob(c);
  int64_t at = 0;
  for (const Range& r : ranges) {
    const int64_t count = r.end - r.begin;
    RETURN_IF_ERROR(blob.open(r.chunk_id));
    RETURN_IF_ERROR(blob.read(8 * r.begin, 8 * count, out.times_s.data() + at));
    RETURN_IF_ERROR(blob.read(8 * (r.chunk_rows + r.begin * n), 8 * count * n, out.values.data() + at * n));
    at += count;
  }
  return out;
}

Status visit_chunks(Connection& c, int64_t run_id, double t_start, double t_end,
                    const std::function<void(const ChunkView&)>& visitor) {
  auto st = c.prepare(
      "SELECT first_step, last_step, channel_count, data FROM sample_chunks "
      "WHERE run_id = ? AND t_last_s >= ? AND t_first_s <= ? ORDER BY first_step");
  if (!st.is_ok()) return st.status();
  (*st)->bind(1, run_id).bind(2, t_start).bind(3, t_end);
  for (;;) {
    ASSIGN_OR_RETURN(auto row, (*st)->step());
    if (!row) break;
    const Statement& s = **st;
    ChunkView v{};
    v.first_step = s.column_int(0);
    v.rows = s.column_int(1) - v.first_step + 1;
    v.channel_count = static_cast<int>(s.column_int(2));
    v.raw = static_cast<const unsigned char*>(s.column_blob_data(3));
    if (s.column_bytes(3) != static_cast<size_t>(8 * v.rows * (1 + v.channel_count))) {
      return Status::data_loss("sample chunk of run " + std::to_string(run_id) + " at step " +
                               std::to_string(v.first_step) + " has a wrong size");
    }
    visitor(v);
  }
  (*st)->reset();
  return Status::ok();
}

ChunkBlobReader::~ChunkBlobReader() {
  if (blob_ != nullptr) sqlite3_blob_close(blob_);
}

Status ChunkBlobReader::open(int64_t chunk_id) {
  const int rc = blob_ == nullptr ? sqlite3_blob_open(db_, "main", "sample_chunks", "data", chunk_id, 0, &blob_)
                                  : sqlite3_blob_reopen(blob_, chunk_id);
  if (rc != SQLITE_OK) {
    return Status::internal("sample chunk " + std::to_string(chunk_id) + ": " + sqlite3_errmsg(db_));
  }
  return Status::ok();
}

Status ChunkBlobReader::read(int64_t offset, int64_t bytes, void* out) {
  if (blob_ == nullptr || offset < 0 || bytes < 0 || offset + bytes > sqlite3_blob_bytes(blob_)) {
    return Status::data_loss("sample chunk: a read of " + std::to_string(bytes) + " bytes at " + std::to_string(offset) +
                             " is outside its blob");
  }
  const int rc = sqlite3_blob_read(blob_, out, static_cast<int>(bytes), static_cast<int>(offset));
  if (rc != SQLITE_OK) return Status::internal(std::string("sample chunk: ") + sqlite3_errmsg(db_));
  return Status::ok();
}

Status visit_chunk_summaries(Connection& c, int64_t run_id, double t_start, double t_end,
                             const std::function<Status(const ChunkSummaryView&)>& visitor) {
  // Columns before `data` only: SQLite then reads no overflow page of the blob.
  auto st = c.prepare(
      "SELECT c.id, c.first_step, c.last_step, c.channel_count, e.block_rows, e.data FROM sample_chunks c "
      "LEFT JOIN sample_chunk_extremes e ON e.chunk_id = c.id "
      "WHERE c.run_id = ? AND c.t_last_s >= ? AND c.t_first_s <= ? ORDER BY c.first_step");
  if (!st.is_ok()) return st.status();
  (*st)->bind(1, run_id).bind(2, t_start).bind(3, t_end);
  for (;;) {
    auto row = (*st)->step();
    if (!row.is_ok()) {
      (*st)->reset();
      return row.status();
    }
    if (!*row) break;
    const Statement& s = **st;
    ChunkSummaryView v{};
    v.chunk_id = s.column_int(0);
    v.first_step = s.column_int(1);
    v.rows = s.column_int(2) - v.first_step + 1;
    v.channel_count = static_cast<int>(s.column_int(3));
    if (!s.column_is_null(4)) {
      v.block_rows = static_cast<int>(s.column_int(4));
      v.extremes = static_cast<const unsigned char*>(s.column_blob_data(5));
      v.extremes_bytes = s.column_bytes(5);
    }
    if (Status status = visitor(v); !status.is_ok()) {
      (*st)->reset();
      return status;
    }
  }
  (*st)->reset();
  return Status::ok();
}

Status save_checkpoint(Connection& c, int64_t run_id, int attempt, int64_t step, const std::string& blob, int64_t now) {
  // The writer's versions are the leased attempt's, as its worker advertised
  // them to AcquireJob (runs.engine_version, runs.physics_version).
  auto st = c.prepare(
      "INSERT INTO checkpoints(run_id, step, attempt, blob, created_ms, physics_version, engine_version) "
      "SELECT ?1, ?2, ?3, ?4, ?5, physics_version, engine_version FROM runs WHERE id = ?1 "
      "ON CONFLICT(run_id) DO UPDATE SET step = excluded.step, attempt = excluded.attempt, blob = excluded.blob, "
      "created_ms = excluded.created_ms, physics_version = excluded.physics_version, "
      "engine_version = excluded.engine_version");
  if (!st.is_ok()) return st.status();
  return (*st)->bind(1, run_id).bind(2, step).bind(3, int64_t{attempt}).bind_blob(4, blob.data(), blob.size()).bind(5, now).run();
}

Result<std::optional<CheckpointRecord>> load_checkpoint(Connection& c, int64_t run_id) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT step, attempt, blob, physics_version, engine_version FROM checkpoints WHERE run_id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run_id).step());
  if (!row) return std::optional<CheckpointRecord>();
  return std::optional<CheckpointRecord>(CheckpointRecord{st->column_int(0), static_cast<int>(st->column_int(1)),
                                                          st->column_blob(2), static_cast<int>(st->column_int(3)),
                                                          st->column_text(4)});
}

Status drop_samples_and_checkpoint(Connection& c, int64_t run_id) {
  for (const char* sql : {"DELETE FROM sample_chunk_extremes WHERE chunk_id IN (SELECT id FROM sample_chunks WHERE run_id = ?)",
                          "DELETE FROM sample_chunks WHERE run_id = ?", "DELETE FROM checkpoints WHERE run_id = ?",
                          "UPDATE runs SET stored_steps = 0, last_time_s = 0, channels = NULL WHERE id = ?"}) {
    ASSIGN_OR_RETURN(auto st, c.prepare(sql));
    RETURN_IF_ERROR(st->bind(1, run_id).run());
  }
  return Status::ok();
}

}  // namespace seaprop::server
