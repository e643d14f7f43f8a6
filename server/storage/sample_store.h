// SampleStore: a run's time series as chunked blobs.
//
// Layout (decided with bench/server_ingest_bench.cc): one sample_chunks row
// per ingested batch holding steps first_step..last_step contiguously; the
// blob is the rows' times then their values (row-major), all little-endian
// IEEE doubles. A row per sample would cost one B-tree insert per sample
// (20 channels -> 21 columns); a chunk costs one insert per batch.
//
// Ingestion is idempotent on (run, step): runs.stored_steps is the next
// expected step; rows below it are dropped as duplicates (a retried batch, a
// resumed attempt re-sending from its checkpoint), and a batch starting above
// it is refused with FAILED_PRECONDITION naming the expected step.
#pragma once

#include <functional>
#include <vector>

#include "server/storage/database.h"
#include "server/storage/records.h"

namespace seaprop::server {

struct AppendResult {
  int64_t accepted_rows = 0;
  int64_t duplicate_rows = 0;
  int64_t stored_steps = 0;   // after the append
  SampleRows new_rows;        // the rows actually stored (for fan-out); empty when none
};

// Appends `rows` to run `run_id` (caller's write transaction). The run's
// channel list must already be set (channel_count must match it). Without
// `keep_new_rows`, new_rows stays empty: a caller that publishes its own
// copy of the rows (PushSamples) spares the copy.
Result<AppendResult> append_samples(Connection& c, int64_t run_id, const SampleRows& rows, bool keep_new_rows = true);

// One batch a worker pushed, ingested in the caller's write transaction:
// the lease must be the run's current one (ABORTED otherwise), the channel
// list, when given (a stream's first message), is set or must equal the
// stored one, and the rows are appended as append_samples does. Any error
// leaves the transaction for the caller to roll back: nothing is stored.
struct IngestResult {
  AppendResult appended;
  bool cancel_requested = false;  // the run's flag after the append, for the ack
};
Result<IngestResult> ingest_batch(Connection& c, int64_t run_id, const std::string& lease_id,
                                  const std::vector<ChannelInfo>& channels, const SampleRows& rows,
                                  bool keep_new_rows = true);

// Sets the run's channel list when it has none; when it has one, `channels`
// must equal it (FAILED_PRECONDITION otherwise).
Status set_channels(Connection& c, int64_t run_id, const std::vector<ChannelInfo>& channels);

// Up to max_rows rows from from_step on (fewer at the end of the stored data).
Result<SampleRows> read_samples(Connection& c, int64_t run_id, int64_t from_step, int64_t max_rows);

// One chunk as read from storage; data points into SQLite's buffer and is
// valid only during the visitor call.
struct ChunkView {
  int64_t first_step;
  int64_t rows;
  int channel_count;
  const double* times_s;   // rows values (may be unaligned: read with memcpy)
  const double* values;    // rows * channel_count values
  const unsigned char* raw;
};
// Visits, in step order, the chunks whose time span overlaps [t_start, t_end].
Status visit_chunks(Connection& c, int64_t run_id, double t_start, double t_end,
                    const std::function<void(const ChunkView&)>& visitor);

// Little-endian double at index i of a chunk blob region (alignment-safe).
double chunk_double(const unsigned char* base, int64_t index);

// A chunk without its blob: where it is, and its per-block extremes
// (chunk_extremes.h) when it was stored with them (migrations/0007; older
// chunks have none: extremes is null). Valid only during the visitor call.
struct ChunkSummaryView {
  int64_t chunk_id = 0;  // sample_chunks.id, for ChunkBlobReader
  int64_t first_step = 0;
  int64_t rows = 0;
  int channel_count = 0;
  int block_rows = 0;
  const unsigned char* extremes = nullptr;
  size_t extremes_bytes = 0;
};
// Visits, in step order, the chunks whose time span overlaps [t_start,
// t_end], reading their extremes but not their rows; a visitor's error
// stops the visit and is returned.
Status visit_chunk_summaries(Connection& c, int64_t run_id, double t_start, double t_end,
                             const std::function<Status(const ChunkSummaryView&)>& visitor);

// Reads byte ranges of one chunk's blob (the layout above) without the rest
// of it (SQLite incremental blob I/O), on the caller's connection and within
// its read transaction. One reader per query, reopened per chunk.
class ChunkBlobReader {
 public:
  explicit ChunkBlobReader(Connection& c) : db_(c.raw()) {}
  ~ChunkBlobReader();
  ChunkBlobReader(const ChunkBlobReader&) = delete;
  ChunkBlobReader& operator=(const ChunkBlobReader&) = delete;
  Status open(int64_t chunk_id);
  // DATA_LOSS when the range is outside the blob.
  Status read(int64_t offset, int64_t bytes, void* out);

 private:
  sqlite3* db_;
  sqlite3_blob* blob_ = nullptr;
};

Status save_checkpoint(Connection& c, int64_t run_id, int attempt, int64_t step, const std::string& blob, int64_t now);
// nullopt when the run has no checkpoint.
Result<std::optional<CheckpointRecord>> load_checkpoint(Connection& c, int64_t run_id);

// Forgets everything an earlier attempt produced (samples, channel list,
// checkpoint) so the next attempt starts from step 0 (caller's write
// transaction). Used when that attempt ran another physics version.
Status drop_samples_and_checkpoint(Connection& c, int64_t run_id);

}  // namespace seaprop::server
