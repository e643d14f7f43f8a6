// Database: the server's SQLite file, opened in WAL mode with one writer
// connection and a small pool of reader connections.
//
// Writes are serialized by a mutex around the single writer connection and
// run inside BEGIN IMMEDIATE ... COMMIT; a callback returning a non-OK
// Status rolls the transaction back, so nothing stored changes. Readers run
// concurrently with the writer (WAL) on their own connections. Statements
// are prepared once per connection and cached by their SQL text.
//
// Durability: synchronous=FULL (default) makes every COMMIT survive power
// loss; NORMAL in WAL mode survives a process crash (kill -9) but may lose
// the last commits on power loss. The choice is config storage.synchronous.
//
// Checkpoints: SQLite's automatic WAL checkpoint runs inside the COMMIT that
// crosses the threshold, copying the WAL into the file and syncing it there;
// with 64 KiB pages that is a 64 MB copy which stalls ingestion and live
// fan-out for ~100 ms. Instead the writer's autocheckpoint is off and a
// background thread with its own connection runs PASSIVE checkpoints (they
// never block the writer or readers) every checkpoint_interval_ms.
//
// Storage full: SQLITE_FULL (the disk is full, or the file reached
// max_page_count) is RESOURCE_EXHAUSTED with a message naming the limit;
// the write's transaction rolls back whole, so what was stored before stays
// intact and readers go on. A corrupt file (SQLITE_CORRUPT, SQLITE_NOTADB)
// is DATA_LOSS.
#pragma once

#include <sqlite3.h>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "engine/common/status.h"

namespace seaprop::server {

// A prepared statement owned by its Connection; reset before each use.
class Statement {
 public:
  Statement(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based as in SQLite.
  Statement& bind(int index, int64_t value);
  Statement& bind(int index, double value);
  Statement& bind_text(int index, std::string_view value);
  Statement& bind_blob(int index, const void* data, size_t size);
  // As bind_blob, without SQLite's copy: `data` must stay valid until the
  // statement's next step has run (the caller's buffer, bound right before).
  Statement& bind_blob_unowned(int index, const void* data, size_t size);
  Statement& bind_null(int index);

  // Advances: true with a row, false when done; an error Status otherwise.
  Result<bool> step();
  // Steps to completion, discarding rows.
  Status run();
  void reset();

  int64_t column_int(int col) const;
  double column_double(int col) const;
  std::string column_text(int col) const;
  std::string column_blob(int col) const;
  bool column_is_null(int col) const;
  const void* column_blob_data(int col) const;
  size_t column_bytes(int col) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_;
};

class Connection {
 public:
  static Result<std::unique_ptr<Connection>> open(const std::string& path, bool read_only);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Executes one or more statements without results.
  Status exec(std::string_view sql);
  // The cached prepared statement for `sql`, reset and with bindings cleared.
  Result<Statement*> prepare(const std::string& sql);
  int64_t last_insert_rowid() const;
  // Resets every cached statement (ends their implicit reads before COMMIT).
  void reset_all();
  int changes() const;
  sqlite3* raw() { return db_; }

 private:
  explicit Connection(sqlite3* db) : db_(db) {}
  sqlite3* db_;
  std::map<std::string, std::unique_ptr<Statement>, std::less<>> cache_;
};

struct DatabaseOptions {
  std::string path = "seaprop.db";
  std::string synchronous = "FULL";  // FULL or NORMAL
  int reader_connections = 4;
  int busy_timeout_ms = 5000;
  int page_size = 65536;  // bytes; applies when the file is created (bench/server_series_bench.cc)
  int64_t reader_mmap_bytes = 0;  // PRAGMA mmap_size of reader connections (0 = pread)
  int checkpoint_interval_ms = 250;  // background PASSIVE checkpoints; 0 = SQLite's automatic ones
  // PRAGMA max_page_count of the writer: the file never grows beyond this
  // many pages (0 = SQLite's own maximum). A cap below the file's current
  // size holds it at that size. Config storage.max_page_count.
  int64_t max_page_count = 0;
};

class Database {
 public:
  // Opens (creating when absent) the file, sets WAL, foreign_keys=ON and the
  // synchronous level, and opens the reader pool.
  static Result<std::unique_ptr<Database>> open(const DatabaseOptions& options);

  using Work = std::function<Status(Connection&)>;
  // Runs `work` in one write transaction; commits when it returns OK.
  Status write(const Work& work);
  // Runs `work` on a reader connection inside a read transaction (a
  // consistent snapshot).
  Status read(const Work& work);
  // The writer connection outside a transaction (migrations).
  Status with_writer(const Work& work);

  const DatabaseOptions& options() const { return options_; }

  // Copies the whole WAL into the file and truncates it, waiting for a
  // background checkpoint in progress (benchmarks, maintenance).
  Status checkpoint_now();

  // PRAGMA quick_check on the writer connection (walks every b-tree page:
  // 0.05 s for 190 MB in the page cache, bench/server_backup_bench.cc).
  // OK when the file is sound; DATA_LOSS naming the file and SQLite's first
  // findings otherwise.
  Status quick_check();

  ~Database();

 private:
  explicit Database(DatabaseOptions options) : options_(std::move(options)) {}
  void checkpoint_loop();
  // `s` with a storage-full message naming the file and the cap.
  Status describe_storage_full(Status s) const;
  DatabaseOptions options_;
  std::mutex write_mu_;
  std::unique_ptr<Connection> writer_;
  std::mutex pool_mu_;
  std::condition_variable pool_cv_;
  std::vector<std::unique_ptr<Connection>> readers_;
  std::unique_ptr<Connection> checkpointer_;
  std::mutex checkpoint_mu_;
  std::condition_variable checkpoint_cv_;
  bool stopping_ = false;
  std::thread checkpoint_thread_;
};

// Whether `status` is the storage-full error of a write (the disk or
// storage.max_page_count): it clears when space is freed, so a caller may
// retry the same write later.
bool is_storage_full(const Status& status);

// PRAGMA quick_check of the database `path` open on `c` (a connection
// outside a transaction): OK, or DATA_LOSS naming the file and SQLite's
// first findings.
Status quick_check_file(Connection& c, const std::string& path);

// Unix time in milliseconds (UTC).
int64_t now_ms();

}  // namespace seaprop::server
