-- 0006: each sample chunk's per-block minimum and maximum of every channel
-- (server/storage/chunk_extremes.h), written in the chunk's transaction. A
-- decimated GetSeries reads a block's extremes instead of its rows (1e6
-- samples x 20 channels to 2000 points: bench/server_series_bench.cc).
-- Chunks stored before this migration have none and are read row by row, as
-- before; nothing is rewritten.
CREATE TABLE sample_chunk_extremes (
  chunk_id    INTEGER PRIMARY KEY REFERENCES sample_chunks(id) ON DELETE CASCADE,
  block_rows  INTEGER NOT NULL,
  data        BLOB NOT NULL
);
