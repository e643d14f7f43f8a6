// WebSessions: the web monitor's login sessions (migrations/0006).
//
// A browser logs in once with a user token (the login form) and from then
// on sends only the session cookie: EventSource cannot send an
// Authorization header. A session id is 256 random bits ("ws_" + hex); only
// its SHA-256 is stored, with the id of the token it was made from, so that
// revoking the token ends its sessions (ON DELETE CASCADE) and a copy of the
// database holds no usable session. Sessions live in the database, not in
// memory, so that an open page survives a server restart.
//
// Bounds: a session expires `ttl_ms` after its login; the table holds at most
// `max_sessions` rows: a login first deletes the expired ones and then, while
// the table is full, the oldest ones (the newest login always succeeds; an
// old session has to log in again). Thread-safe (every call is one
// transaction of the Database).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "server/auth/token_store.h"
#include "server/storage/database.h"

namespace seaprop::server {

struct WebSessionOptions {
  int64_t ttl_ms = 12LL * 3600 * 1000;  // http.session_ttl_s
  int max_sessions = 1000;              // limits.http_sessions
};

class WebSessions {
 public:
  WebSessions(Database& db, WebSessionOptions options) : db_(db), options_(options) {}

  // Checks `token` and makes a session for it; returns the session id (shown
  // once, as the cookie). UNAUTHENTICATED for an unknown token,
  // PERMISSION_DENIED for a worker token (the monitor is for users).
  Result<std::string> login(std::string_view token);
  // The role of the token behind a session id; UNAUTHENTICATED when the
  // session is unknown, expired, or its token was revoked.
  Result<Role> lookup(std::string_view session_id);
  // Deletes the session (logout); unknown ids are ignored.
  Status logout(std::string_view session_id);
  // Rows in the table now (expired ones included until the next login).
  Result<int64_t> count();
  const WebSessionOptions& options() const { return options_; }

 private:
  Database& db_;
  WebSessionOptions options_;
};

}  // namespace seaprop::server
