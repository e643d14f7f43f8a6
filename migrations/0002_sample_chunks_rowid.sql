-- 0002: sample_chunks becomes a rowid table. As a WITHOUT ROWID table its
-- large blobs lived in the primary-key B-tree, and reading a 1e6-sample run
-- took ~30x longer (measured: 3.2 s vs 0.11 s for 168 MB of chunks); SQLite
-- recommends WITHOUT ROWID only for small rows.
CREATE TABLE sample_chunks_new (
  id          INTEGER PRIMARY KEY,
  run_id      INTEGER NOT NULL REFERENCES runs(id),
  first_step  INTEGER NOT NULL,
  last_step   INTEGER NOT NULL,
  t_first_s   REAL NOT NULL,
  t_last_s    REAL NOT NULL,
  channel_count INTEGER NOT NULL,
  data        BLOB NOT NULL,
  UNIQUE (run_id, first_step)
);
INSERT INTO sample_chunks_new(run_id, first_step, last_step, t_first_s, t_last_s, channel_count, data)
  SELECT run_id, first_step, last_step, t_first_s, t_last_s, channel_count, data FROM sample_chunks ORDER BY run_id, first_step;
DROP TABLE sample_chunks;
ALTER TABLE sample_chunks_new RENAME TO sample_chunks;
