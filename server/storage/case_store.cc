#include "server/storage/case_store.h"

namespace seaprop::server {
namespace {

Status insert_revision(Connection& c, int64_t case_id, int64_t revision, const std::string& spec,
                       const std::string& spec_json, int64_t now) {
  ASSIGN_OR_RETURN(auto st, c.prepare("INSERT INTO case_revisions(case_id, revision, spec, spec_json, created_ms) VALUES(?, ?, ?, ?, ?)"));
  return st->bind(1, case_id).bind(2, revision).bind_blob(3, spec.data(), spec.size()).bind_text(4, spec_json).bind(5, now).run();
}

Result<int64_t> find_case_id(Connection& c, const std::string& name) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT id FROM cases WHERE name = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind_text(1, name).step());
  if (!row) return Status::not_found("case '" + name + "' not found");
  return st->column_int(0);
}

}  // namespace

Result<CaseRecord> create_case(Connection& c, const std::string& name, const std::string& spec,
                               const std::string& spec_json, int64_t now) {
  if (find_case_id(c, name).is_ok()) return Status::already_exists("case name '" + name + "' already exists");
  ASSIGN_OR_RETURN(auto st, c.prepare("INSERT INTO cases(name, created_ms) VALUES(?, ?)"));
  Status s = st->bind_text(1, name).bind(2, now).run();
  if (!s.is_ok()) return s;
  const int64_t id = c.last_insert_rowid();
  s = insert_revision(c, id, 1, spec, spec_json, now);
  if (!s.is_ok()) return s;
  return CaseRecord{id, name, 1, 1, spec, spec_json, now, now};
}

Result<CaseRecord> add_revision(Connection& c, int64_t case_id, const std::string& spec,
                                const std::string& spec_json, int64_t now) {
  ASSIGN_OR_RETURN(auto latest, load_case(c, case_id, "", 0));
  const int64_t rev = latest.latest_revision + 1;
  RETURN_IF_ERROR(insert_revision(c, case_id, rev, spec, spec_json, now));
  return CaseRecord{case_id, latest.name, rev, rev, spec, spec_json, latest.created_ms, now};
}

Result<CaseRecord> load_case(Connection& c, int64_t case_id, const std::string& name, int64_t revision) {
  if (case_id <= 0) {
    ASSIGN_OR_RETURN(auto id, find_case_id(c, name));
    case_id = id;
  }
  auto st = c.prepare(
      "SELECT c.name, c.created_ms, r.revision, r.spec, r.spec_json, r.created_ms, "
      "(SELECT MAX(revision) FROM case_revisions WHERE case_id = c.id) "
      "FROM cases c JOIN case_revisions r ON r.case_id = c.id "
      "WHERE c.id = ?1 AND r.revision = CASE WHEN ?2 > 0 THEN ?2 ELSE "
      "(SELECT MAX(revision) FROM case_revisions WHERE case_id = c.id) END");
  if (!st.is_ok()) return st.status();
  ASSIGN_OR_RETURN(auto row, (*st)->bind(1, case_id).bind(2, revision).step());
  if (!row) {
    return Status::not_found("case " + std::to_string(case_id) +
                             (revision > 0 ? " revision " + std::to_string(revision) : std::string()) + " not found");
  }
  const Statement& s = **st;
  return CaseRecord{case_id, s.column_text(0), s.column_int(2), s.column_int(6), s.column_blob(3), s.column_text(4),
                    s.column_int(1), s.column_int(5)};
}

Result<std::vector<CaseRecord>> list_cases(Connection& c, const std::string& name_prefix, int64_t before_id, int limit) {
  auto st = c.prepare(
      "SELECT c.id, c.name, c.created_ms, MAX(r.revision), MAX(r.created_ms) FROM cases c "
      "JOIN case_revisions r ON r.case_id = c.id WHERE (?1 = 0 OR c.id < ?1) AND substr(c.name, 1, length(?2)) = ?2 "
      "GROUP BY c.id ORDER BY c.id DESC LIMIT ?3");
  if (!st.is_ok()) return st.status();
  (*st)->bind(1, before_id).bind_text(2, name_prefix).bind(3, int64_t{limit});
  std::vector<CaseRecord> out;
  for (;;) {
    ASSIGN_OR_RETURN(auto row, (*st)->step());
    if (!row) break;
    const Statement& s = **st;
    out.push_back(CaseRecord{s.column_int(0), s.column_text(1), s.column_int(3), s.column_int(3), "", "",
                             s.column_int(2), s.column_int(4)});
  }
  return out;
}

Result<bool> put_artifact(Connection& c, const std::string& sha256, const std::string& media_type,
                          const std::string& content, int64_t now) {
  auto st = c.prepare(
      "INSERT INTO artifacts(sha256, media_type, size_bytes, content, created_ms) VALUES(?, ?, ?, ?, ?) "
      "ON CONFLICT(sha256) DO NOTHING");
  if (!st.is_ok()) return st.status();
  Status s = (*st)->bind_text(1, sha256).bind_text(2, media_type).bind(3, static_cast<int64_t>(content.size()))
                 .bind_blob(4, content.data(), content.size()).bind(5, now).run();
  if (!s.is_ok()) return s;
  return c.changes() == 0;
}

Result<ArtifactRecord> load_artifact(Connection& c, const std::string& sha256) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT media_type, content FROM artifacts WHERE sha256 = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind_text(1, sha256).step());
  if (!row) return Status::not_found("artifact " + sha256 + " not found");
  return ArtifactRecord{sha256, st->column_text(0), st->column_blob(1)};
}

Result<bool> artifact_exists(Connection& c, const std::string& sha256) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT 1 FROM artifacts WHERE sha256 = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind_text(1, sha256).step());
  return row;
}

}  // namespace seaprop::server
