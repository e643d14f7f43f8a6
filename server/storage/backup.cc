#include "server/storage/backup.h"

#include <chrono>
#include <filesystem>
#include <thread>

#include "server/storage/database.h"

namespace seaprop::server {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Status check_backup_request(const std::string& source_path, const std::string& out_path, const BackupOptions& o) {
  if (o.pages_per_step < 1) {
    return Status::invalid_argument("pages_per_step: must be >= 1, got " + std::to_string(o.pages_per_step));
  }
  if (o.pause_ms < 0 || o.pause_ms > 60000) {
    return Status::invalid_argument("pause_ms: must be 0..60000, got " + std::to_string(o.pause_ms));
  }
  std::error_code ec;
  if (!fs::is_regular_file(source_path, ec)) return Status::not_found("--db: no database file '" + source_path + "'");
  if (fs::exists(out_path, ec)) {
    return Status::already_exists("--out: '" + out_path + "' exists; a backup never overwrites, name a new file");
  }
  return Status::ok();
}

// Copies every page of `source` into `dest` in steps; `source` is inside a
// read transaction, so the copy is that snapshot.
Status copy_pages(Connection& source, Connection& dest, const BackupOptions& o, BackupReport* report) {
  sqlite3_backup* backup = sqlite3_backup_init(dest.raw(), "main", source.raw(), "main");
  if (backup == nullptr) return Status::internal(std::string("sqlite: backup_init: ") + sqlite3_errmsg(dest.raw()));
  int rc = SQLITE_OK;
  const auto busy_deadline = [&] { return Clock::now() + std::chrono::milliseconds(o.busy_timeout_ms); };
  auto give_up_busy = busy_deadline();
  while (true) {
    rc = sqlite3_backup_step(backup, o.pages_per_step);
    ++report->steps;
    if (o.progress) o.progress(sqlite3_backup_pagecount(backup) - sqlite3_backup_remaining(backup),
                               sqlite3_backup_pagecount(backup));
    if (rc == SQLITE_DONE) break;
    const bool busy = rc == SQLITE_BUSY || rc == SQLITE_LOCKED;
    if (rc != SQLITE_OK && !(busy && Clock::now() < give_up_busy)) break;
    if (!busy) give_up_busy = busy_deadline();
    std::this_thread::sleep_for(std::chrono::milliseconds(busy ? 10 : o.pause_ms));
  }
  report->pages = sqlite3_backup_pagecount(backup);
  sqlite3_backup_finish(backup);
  if (rc != SQLITE_DONE) {
    const std::string why = sqlite3_errstr(rc);
    if ((rc & 0xff) == SQLITE_FULL) return Status::resource_exhausted("storage full: writing the backup: " + why);
    return Status::internal("sqlite: backup_step: " + why);
  }
  return Status::ok();
}

}  // namespace

Result<BackupReport> backup_database(const std::string& source_path, const std::string& out_path,
                                     const BackupOptions& options) {
  RETURN_IF_ERROR(check_backup_request(source_path, out_path, options));
  const std::string partial = out_path + ".partial";
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(partial + suffix, ec);  // a crashed backup's

  BackupReport report;
  const auto start = Clock::now();
  Status copied = [&]() -> Status {
    ASSIGN_OR_RETURN(auto source, Connection::open(source_path, false));
    sqlite3_busy_timeout(source->raw(), options.busy_timeout_ms);
    RETURN_IF_ERROR(source->exec("PRAGMA query_only=1"));
    // BEGIN alone takes no snapshot; the first read does.
    RETURN_IF_ERROR(source->exec("BEGIN; SELECT count(*) FROM sqlite_schema;"));
    ASSIGN_OR_RETURN(auto dest, Connection::open(partial, false));
    Status s = copy_pages(*source, *dest, options, &report);
    (void)source->exec("COMMIT");
    if (!s.is_ok()) return s;
    report.copy_s = seconds_since(start);
    const auto check_start = Clock::now();
    RETURN_IF_ERROR(quick_check_file(*dest, partial));
    report.check_s = seconds_since(check_start);
    return Status::ok();
  }();
  if (copied.is_ok()) {
    fs::rename(partial, out_path, ec);
    if (ec) copied = Status::internal("--out: cannot rename '" + partial + "' to '" + out_path + "': " + ec.message());
  }
  if (!copied.is_ok()) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(partial + suffix, ec);
    return copied;
  }
  report.bytes = static_cast<int64_t>(fs::file_size(out_path, ec));
  return report;
}

}  // namespace seaprop::server
