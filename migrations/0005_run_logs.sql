-- 0005: the solver log of each attempt (RunService.GetLog; issue 13). The
-- worker appends as the solver writes; `text` keeps the last
-- limits.log_bytes of it, `total_bytes` counts every byte received (so the
-- offset of text's first byte is total_bytes - length(text)).
CREATE TABLE run_logs (
  run_id       INTEGER NOT NULL REFERENCES runs(id),
  attempt      INTEGER NOT NULL,
  text         BLOB NOT NULL,
  total_bytes  INTEGER NOT NULL,
  PRIMARY KEY (run_id, attempt)
) WITHOUT ROWID;
