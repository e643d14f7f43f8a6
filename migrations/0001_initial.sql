-- 0001: the initial schema of the seaprop server.
-- Times are integer Unix milliseconds (UTC). Ids are INTEGER PRIMARY KEY.

CREATE TABLE cases (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  created_ms  INTEGER NOT NULL
);

-- Every edit of a case is a new revision; runs point at one.
CREATE TABLE case_revisions (
  case_id     INTEGER NOT NULL REFERENCES cases(id),
  revision    INTEGER NOT NULL,
  spec        BLOB NOT NULL,     -- serialized seaprop.v1.CaseSpec
  spec_json   TEXT NOT NULL,     -- the same in protobuf's JSON mapping
  created_ms  INTEGER NOT NULL,
  PRIMARY KEY (case_id, revision)
) WITHOUT ROWID;

-- Content-addressed blobs (hull STL, ...).
CREATE TABLE artifacts (
  sha256      TEXT PRIMARY KEY,
  media_type  TEXT NOT NULL,
  size_bytes  INTEGER NOT NULL,
  content     BLOB NOT NULL,
  created_ms  INTEGER NOT NULL
);

CREATE TABLE studies (
  id            INTEGER PRIMARY KEY,
  name          TEXT NOT NULL,
  case_id       INTEGER NOT NULL REFERENCES cases(id),
  case_revision INTEGER NOT NULL,
  field_path    TEXT NOT NULL,   -- '' for a model sweep
  created_ms    INTEGER NOT NULL
);

CREATE TABLE runs (
  id               INTEGER PRIMARY KEY,
  case_id          INTEGER NOT NULL,
  case_revision    INTEGER NOT NULL,
  model            TEXT NOT NULL,
  overrides        TEXT NOT NULL,     -- JSON array of "path=value"
  spec             BLOB NOT NULL,     -- resolved CaseSpec (overrides applied, validated)
  state            INTEGER NOT NULL,  -- seaprop.v1.RunState
  attempt          INTEGER NOT NULL DEFAULT 0,
  max_attempts     INTEGER NOT NULL,
  priority         INTEGER NOT NULL DEFAULT 0,
  labels           TEXT NOT NULL,     -- JSON object (run_labels is the index)
  lease_id         TEXT,
  lease_owner      TEXT,
  lease_expires_ms INTEGER,
  engine_version   TEXT NOT NULL DEFAULT '',
  cancel_requested INTEGER NOT NULL DEFAULT 0,
  created_ms       INTEGER NOT NULL,
  started_ms       INTEGER,
  finished_ms      INTEGER,
  error            TEXT NOT NULL DEFAULT '',
  summary_json     TEXT,
  channels         BLOB,              -- serialized channel list (see run_store.cc)
  stored_steps     INTEGER NOT NULL DEFAULT 0,  -- samples 0..stored_steps-1 are stored
  last_time_s      REAL NOT NULL DEFAULT 0,
  study_id         INTEGER REFERENCES studies(id),
  study_value      TEXT NOT NULL DEFAULT '',
  FOREIGN KEY (case_id, case_revision) REFERENCES case_revisions(case_id, revision)
);
-- The queue: QUEUED runs by priority then FIFO.
CREATE INDEX runs_queue ON runs(state, priority DESC, id) WHERE state = 1;
CREATE INDEX runs_lease ON runs(lease_expires_ms) WHERE state = 2;
CREATE INDEX runs_case ON runs(case_id, id);
CREATE INDEX runs_created ON runs(created_ms);

CREATE TABLE run_labels (
  run_id  INTEGER NOT NULL REFERENCES runs(id),
  key     TEXT NOT NULL,
  value   TEXT NOT NULL,
  PRIMARY KEY (run_id, key)
) WITHOUT ROWID;
CREATE INDEX run_labels_kv ON run_labels(key, value);

-- Samples in chunks: one row per ingested batch (new rows only), steps
-- first_step..last_step contiguous; blob = times then values, row-major,
-- little-endian IEEE doubles. See server/storage/sample_store.h.
CREATE TABLE sample_chunks (
  run_id      INTEGER NOT NULL REFERENCES runs(id),
  first_step  INTEGER NOT NULL,
  last_step   INTEGER NOT NULL,
  t_first_s   REAL NOT NULL,
  t_last_s    REAL NOT NULL,
  channel_count INTEGER NOT NULL,
  data        BLOB NOT NULL,
  PRIMARY KEY (run_id, first_step)
) WITHOUT ROWID;

-- The latest checkpoint of a run.
CREATE TABLE checkpoints (
  run_id      INTEGER PRIMARY KEY REFERENCES runs(id),
  step        INTEGER NOT NULL,
  attempt     INTEGER NOT NULL,
  blob        BLOB NOT NULL,
  created_ms  INTEGER NOT NULL
);

-- Bearer tokens, stored as SHA-256 hex of the token.
CREATE TABLE tokens (
  id          INTEGER PRIMARY KEY,
  token_sha256 TEXT NOT NULL UNIQUE,
  role        TEXT NOT NULL CHECK (role IN ('user', 'worker', 'admin')),
  name        TEXT NOT NULL,
  created_ms  INTEGER NOT NULL
);

CREATE TABLE events (
  id          INTEGER PRIMARY KEY,
  run_id      INTEGER NOT NULL REFERENCES runs(id),
  at_ms       INTEGER NOT NULL,
  kind        TEXT NOT NULL,
  attempt     INTEGER NOT NULL,
  message     TEXT NOT NULL
);
CREATE INDEX events_run ON events(run_id, id);
