#include "server/storage/migrations.h"

namespace seaprop::server {
namespace {

Status ensure_version_table(Connection& c) {
  return c.exec(
      "CREATE TABLE IF NOT EXISTS schema_version ("
      " version INTEGER PRIMARY KEY, name TEXT NOT NULL, applied_ms INTEGER NOT NULL)");
}

Result<int> current_version(Connection& c) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT COALESCE(MAX(version), 0) FROM schema_version"));
  RETURN_IF_ERROR(st->step());
  return static_cast<int>(st->column_int(0));
}

Status apply_one(Connection& c, const Migration& m) {
  c.reset_all();  // an unfinished cached SELECT would lock tables a migration drops
  Status s = c.exec("BEGIN IMMEDIATE");
  if (!s.is_ok()) return s;
  // Another process (a second server, `token create`) may have applied it
  // since this one read the version: checked again under the write lock.
  auto applied = current_version(c);
  c.reset_all();
  if (applied.is_ok() && *applied >= m.version) return c.exec("COMMIT");
  s = applied.is_ok() ? c.exec(m.sql) : applied.status();
  if (s.is_ok()) {
    auto st = c.prepare("INSERT INTO schema_version(version, name, applied_ms) VALUES(?, ?, ?)");
    s = st.is_ok() ? (*st)->bind(1, int64_t{m.version}).bind_text(2, m.name).bind(3, now_ms()).run() : st.status();
  }
  if (s.is_ok()) s = c.exec("COMMIT");
  if (!s.is_ok()) {
    (void)c.exec("ROLLBACK");
    return Status::internal("migration " + std::to_string(m.version) + " (" + m.name + ") failed: " + s.message());
  }
  return Status::ok();
}

}  // namespace

Result<int> schema_version(Database& db) {
  int version = 0;
  Status s = db.with_writer([&](Connection& c) {
    RETURN_IF_ERROR(ensure_version_table(c));
    ASSIGN_OR_RETURN(auto v, current_version(c));
    version = v;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return version;
}

Result<int> apply_migrations(Database& db, const std::vector<Migration>& migrations) {
  for (size_t i = 1; i < migrations.size(); ++i) {
    if (migrations[i].version <= migrations[i - 1].version) {
      return Status::internal("migrations out of order: " + migrations[i].name + " after " + migrations[i - 1].name);
    }
  }
  int version = 0;
  Status s = db.with_writer([&](Connection& c) {
    Status t = ensure_version_table(c);
    if (!t.is_ok()) return t;
    ASSIGN_OR_RETURN(auto v, current_version(c));
    version = v;
    const int known = migrations.empty() ? 0 : migrations.back().version;
    if (version > known) {
      return Status::failed_precondition("database schema version " + std::to_string(version) +
                                         " is newer than this server knows (" + std::to_string(known) +
                                         "); refusing to start: upgrade the server");
    }
    for (const Migration& m : migrations) {
      if (m.version <= version) continue;
      t = apply_one(c, m);
      if (!t.is_ok()) return t;
      version = m.version;
    }
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return version;
}

}  // namespace seaprop::server
