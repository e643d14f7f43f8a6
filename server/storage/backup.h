// Online backup of the server's SQLite file while the server runs.
//
// backup_database copies the database with SQLite's online backup API
// (sqlite3_backup_init/step/finish) a few pages per step, pausing between
// steps so the copy's I/O leaves room for ingestion. The source connection
// holds one read transaction for the whole copy: in WAL mode that pins a
// snapshot without blocking the server's writer, so the copy is the
// database exactly as it was when the backup began (runs, samples, leases),
// and writes committed meanwhile neither restart the copy nor leak into it.
// While the copy runs the server's checkpoints cannot pass that snapshot,
// so its WAL file grows by what is written meanwhile.
//
// The copy goes to `<out>.partial`, is checked with PRAGMA quick_check and
// is renamed to `out` only when complete: `out` is a whole backup or absent.
// Starting seaprop-server on `out` restores it; runs that were RUNNING at
// the backup keep their leases there, which expire, so the lease reaper
// queues them again and their next attempt resumes from their checkpoint.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "engine/common/status.h"

namespace seaprop::server {

struct BackupOptions {
  int pages_per_step = 256;  // 16 MiB of 64 KiB pages per step
  int pause_ms = 5;          // between steps
  int busy_timeout_ms = 5000;
  // Called after each step with the pages copied and the total.
  std::function<void(int64_t copied, int64_t total)> progress;
};

struct BackupReport {
  int64_t pages = 0;
  int64_t bytes = 0;  // of `out`
  int steps = 0;
  double copy_s = 0;   // the copy itself
  double check_s = 0;  // the quick_check of the copy
};

// Copies the database `source_path` to the new file `out_path`.
// INVALID_ARGUMENT when an option is out of range, NOT_FOUND when the source
// is missing, ALREADY_EXISTS when `out_path` exists (a backup never
// overwrites), DATA_LOSS when the copy fails its quick_check, INTERNAL or
// RESOURCE_EXHAUSTED (disk full) on I/O errors; on any error `out_path` is
// not created.
Result<BackupReport> backup_database(const std::string& source_path, const std::string& out_path,
                                     const BackupOptions& options = {});

}  // namespace seaprop::server
