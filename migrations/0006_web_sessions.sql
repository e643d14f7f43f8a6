-- 0006: sessions of the web monitor (server/http/, issue 17). A browser
-- logs in once with a user token and then sends only a cookie (EventSource
-- cannot send an Authorization header). Only the SHA-256 of the session id
-- is stored, as for tokens. A session belongs to its token: revoking the
-- token (DELETE FROM tokens) deletes its sessions through the cascade.
-- Kept in the database, not in memory, so that an open page survives a
-- server restart (its EventSource reconnects with the same cookie).
CREATE TABLE web_sessions (
  session_sha256  TEXT PRIMARY KEY,
  token_id        INTEGER NOT NULL REFERENCES tokens(id) ON DELETE CASCADE,
  created_ms      INTEGER NOT NULL,
  expires_ms      INTEGER NOT NULL
) WITHOUT ROWID;
CREATE INDEX web_sessions_by_expiry ON web_sessions(expires_ms);
CREATE INDEX web_sessions_by_token ON web_sessions(token_id);
