#include "server/storage/log_store.h"

#include <algorithm>

namespace seaprop::server {

Result<int64_t> append_log(Connection& c, int64_t run_id, int attempt, int64_t offset, const std::string& text,
                           int64_t keep_bytes) {
  ASSIGN_OR_RETURN(auto read, c.prepare("SELECT text, total_bytes FROM run_logs WHERE run_id = ? AND attempt = ?"));
  ASSIGN_OR_RETURN(const bool found, read->bind(1, run_id).bind(2, int64_t{attempt}).step());
  std::string stored = found ? read->column_blob(0) : std::string();
  const int64_t total = found ? read->column_int(1) : 0;
  if (offset > total)
    return Status::failed_precondition("offset: the log of run " + std::to_string(run_id) + " attempt " +
                                       std::to_string(attempt) + " has " + std::to_string(total) +
                                       " bytes; send from offset " + std::to_string(total) + ", got " +
                                       std::to_string(offset));
  const auto already = static_cast<std::size_t>(total - offset);
  if (offset < 0 || already >= text.size()) return total;
  stored.append(text, already, std::string::npos);
  const int64_t new_total = total + static_cast<int64_t>(text.size() - already);
  if (static_cast<int64_t>(stored.size()) > keep_bytes) stored.erase(0, stored.size() - static_cast<std::size_t>(keep_bytes));
  ASSIGN_OR_RETURN(auto write, c.prepare("INSERT INTO run_logs(run_id, attempt, text, total_bytes) VALUES(?, ?, ?, ?) "
                                         "ON CONFLICT(run_id, attempt) DO UPDATE SET text = excluded.text, "
                                         "total_bytes = excluded.total_bytes"));
  RETURN_IF_ERROR(write->bind(1, run_id).bind(2, int64_t{attempt}).bind_blob(3, stored.data(), stored.size())
                      .bind(4, new_total).run());
  return new_total;
}

Result<LogText> read_log(Connection& c, int64_t run_id, int attempt, int64_t from_offset, int64_t max_bytes) {
  ASSIGN_OR_RETURN(auto st, c.prepare(attempt > 0 ? "SELECT attempt, text, total_bytes FROM run_logs "
                                                    "WHERE run_id = ? AND attempt = ?"
                                                  : "SELECT attempt, text, total_bytes FROM run_logs "
                                                    "WHERE run_id = ? ORDER BY attempt DESC LIMIT 1"));
  st->bind(1, run_id);
  if (attempt > 0) st->bind(2, int64_t{attempt});
  ASSIGN_OR_RETURN(const bool found, st->step());
  LogText out;
  if (!found) return out;
  out.attempt = static_cast<int>(st->column_int(0));
  const std::string stored = st->column_blob(1);
  out.total_bytes = st->column_int(2);
  const int64_t first_kept = out.total_bytes - static_cast<int64_t>(stored.size());
  out.offset = std::clamp(from_offset, first_kept, out.total_bytes);
  out.text = stored.substr(static_cast<std::size_t>(out.offset - first_kept), static_cast<std::size_t>(std::max<int64_t>(0, max_bytes)));
  return out;
}

}  // namespace seaprop::server
