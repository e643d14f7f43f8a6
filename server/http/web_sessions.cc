#include "server/http/web_sessions.h"

#include "server/auth/random_hex.h"

namespace seaprop::server {
namespace {

Result<std::string> new_session_id() {
  ASSIGN_OR_RETURN(std::string random, random_hex(32));
  return "ws_" + random;
}

// Deletes expired sessions, then the oldest until there is room for one.
Status make_room(Connection& c, int64_t now, int max_sessions) {
  ASSIGN_OR_RETURN(auto expired, c.prepare("DELETE FROM web_sessions WHERE expires_ms <= ?"));
  RETURN_IF_ERROR(expired->bind(1, now).run());
  ASSIGN_OR_RETURN(
      auto oldest,
      c.prepare("DELETE FROM web_sessions WHERE session_sha256 IN (SELECT session_sha256 FROM web_sessions "
                "ORDER BY created_ms, session_sha256 LIMIT max(0, (SELECT COUNT(*) FROM web_sessions) - ? + 1))"));
  return oldest->bind(1, static_cast<int64_t>(max_sessions)).run();
}

}  // namespace

Result<std::string> WebSessions::login(std::string_view token) {
  ASSIGN_OR_RETURN(TokenRecord record, find_token(db_, token));
  if (record.role == Role::kWorker) {
    return Status::permission_denied("role: the web monitor needs a user token, the token has role worker");
  }
  ASSIGN_OR_RETURN(std::string id, new_session_id());
  const int64_t now = now_ms();
  Status s = db_.write([&](Connection& c) {
    RETURN_IF_ERROR(make_room(c, now, options_.max_sessions));
    ASSIGN_OR_RETURN(
        auto st,
        c.prepare("INSERT INTO web_sessions(session_sha256, token_id, created_ms, expires_ms) VALUES(?, ?, ?, ?)"));
    return st->bind_text(1, sha256_hex(id)).bind(2, record.id).bind(3, now).bind(4, now + options_.ttl_ms).run();
  });
  if (!s.is_ok()) return s;
  return id;
}

Result<Role> WebSessions::lookup(std::string_view session_id) {
  std::string role;
  const std::string hash = sha256_hex(session_id);
  Status s = db_.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("SELECT t.role FROM web_sessions s JOIN tokens t ON t.id = s.token_id "
                                        "WHERE s.session_sha256 = ? AND s.expires_ms > ?"));
    ASSIGN_OR_RETURN(auto row, st->bind_text(1, hash).bind(2, now_ms()).step());
    if (row) role = st->column_text(0);
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  if (role.empty()) return Status::unauthenticated("session: unknown, expired or its token was revoked; log in again");
  return parse_role(role);
}

Status WebSessions::logout(std::string_view session_id) {
  const std::string hash = sha256_hex(session_id);
  return db_.write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("DELETE FROM web_sessions WHERE session_sha256 = ?"));
    return st->bind_text(1, hash).run();
  });
}

Result<int64_t> WebSessions::count() {
  int64_t n = 0;
  Status s = db_.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("SELECT COUNT(*) FROM web_sessions"));
    ASSIGN_OR_RETURN(auto row, st->step());
    if (row) n = st->column_int(0);
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return n;
}

}  // namespace seaprop::server
