#include "server/storage/database.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

namespace seaprop::server {
namespace {

// The start of every storage-full message (is_storage_full relies on it);
// Database::write completes it with the file and the cap.
constexpr std::string_view kStorageFull = "storage full: ";

// The Status of SQLite result code `rc`: the conditions a caller can act on
// get their own codes (a full disk clears when space is freed; a corrupt
// file needs a backup), the rest are internal errors.
Status sqlite_error(sqlite3* db, int rc, std::string_view what) {
  const std::string detail = std::string("sqlite: ") + std::string(what) + ": " + sqlite3_errmsg(db);
  switch (rc & 0xff) {
    case SQLITE_FULL: return Status::resource_exhausted(std::string(kStorageFull) + detail);
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB: return Status::data_loss("database corrupt: " + detail);
    default: return Status::internal(detail);
  }
}

std::string mebibytes(int64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

}  // namespace

bool is_storage_full(const Status& status) {
  return status.code() == StatusCode::kResourceExhausted && status.message().rfind(kStorageFull, 0) == 0;
}

int64_t now_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::bind(int index, int64_t value) {
  sqlite3_bind_int64(stmt_, index, value);
  return *this;
}
Statement& Statement::bind(int index, double value) {
  sqlite3_bind_double(stmt_, index, value);
  return *this;
}
Statement& Statement::bind_text(int index, std::string_view value) {
  sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::bind_blob(int index, const void* data, size_t size) {
  sqlite3_bind_blob64(stmt_, index, size == 0 ? "" : data, size, SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::bind_blob_unowned(int index, const void* data, size_t size) {
  sqlite3_bind_blob64(stmt_, index, size == 0 ? "" : data, size, SQLITE_STATIC);
  return *this;
}
Statement& Statement::bind_null(int index) {
  sqlite3_bind_null(stmt_, index);
  return *this;
}

Result<bool> Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return sqlite_error(db_, rc, sqlite3_sql(stmt_));
}

Status Statement::run() {
  for (;;) {
    ASSIGN_OR_RETURN(auto r, step());
    if (!r) return Status::ok();
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

int64_t Statement::column_int(int col) const { return sqlite3_column_int64(stmt_, col); }
double Statement::column_double(int col) const { return sqlite3_column_double(stmt_, col); }
std::string Statement::column_text(int col) const {
  const auto* p = sqlite3_column_text(stmt_, col);
  return p ? std::string(reinterpret_cast<const char*>(p), sqlite3_column_bytes(stmt_, col)) : std::string();
}
std::string Statement::column_blob(int col) const {
  const void* p = sqlite3_column_blob(stmt_, col);
  return p ? std::string(static_cast<const char*>(p), sqlite3_column_bytes(stmt_, col)) : std::string();
}
bool Statement::column_is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
const void* Statement::column_blob_data(int col) const { return sqlite3_column_blob(stmt_, col); }
size_t Statement::column_bytes(int col) const { return static_cast<size_t>(sqlite3_column_bytes(stmt_, col)); }

Result<std::unique_ptr<Connection>> Connection::open(const std::string& path, bool read_only) {
  sqlite3* db = nullptr;
  const int flags = (read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
                    SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    Status s = Status::unavailable("cannot open database '" + path + "': " + (db ? sqlite3_errmsg(db) : "out of memory"));
    sqlite3_close(db);
    return s;
  }
  return std::unique_ptr<Connection>(new Connection(db));
}

Connection::~Connection() {
  cache_.clear();  // finalize statements before closing
  sqlite3_close(db_);
}

Status Connection::exec(std::string_view sql) {
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) return sqlite_error(db_, rc, text);
  return Status::ok();
}

Result<Statement*> Connection::prepare(const std::string& sql) {
  auto it = cache_.find(sql);
  if (it != cache_.end()) {
    it->second->reset();
    return it->second.get();
  }
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v3(db_, sql.c_str(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT,
                                   &stmt, nullptr);
  if (rc != SQLITE_OK) return sqlite_error(db_, rc, "prepare '" + sql + "'");
  auto owned = std::make_unique<Statement>(db_, stmt);
  Statement* raw = owned.get();
  cache_.emplace(sql, std::move(owned));
  return raw;
}

void Connection::reset_all() {
  for (auto& [sql, st] : cache_) st->reset();
}

int64_t Connection::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
int Connection::changes() const { return sqlite3_changes(db_); }

Result<std::unique_ptr<Database>> Database::open(const DatabaseOptions& options) {
  if (options.synchronous != "FULL" && options.synchronous != "NORMAL") {
    return Status::invalid_argument("storage.synchronous: must be FULL or NORMAL, got " + options.synchronous);
  }
  std::unique_ptr<Database> db(new Database(options));
  ASSIGN_OR_RETURN(auto writer, Connection::open(options.path, false));
  db->writer_ = std::move(writer);
  sqlite3_busy_timeout(db->writer_->raw(), options.busy_timeout_ms);
  // The page size only takes effect on a new database (before WAL). This
  // first statement reads the header: a file that is not a database fails here.
  Status s = db->writer_->exec("PRAGMA page_size=" + std::to_string(options.page_size) + ";");
  if (s.code() == StatusCode::kDataLoss) {
    return Status::data_loss("database corrupt: '" + options.path + "' is not a sound SQLite database (" +
                             s.message() + ")");
  }
  if (!s.is_ok()) return s;
  // Switching a new file to WAL needs an exclusive lock, and SQLite does not
  // wait for it (no busy handler): when a second process opens the file at
  // the same moment, try again until the busy timeout.
  const auto wal_deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options.busy_timeout_ms);
  while (sqlite3_exec(db->writer_->raw(), "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr) == SQLITE_BUSY &&
         std::chrono::steady_clock::now() < wal_deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  s = db->writer_->exec("PRAGMA journal_mode=WAL; PRAGMA foreign_keys=ON; PRAGMA synchronous=" +
                        options.synchronous + ";");
  if (!s.is_ok()) return s;
  if (options.max_page_count > 0) {
    s = db->writer_->exec("PRAGMA max_page_count=" + std::to_string(options.max_page_count) + ";");
    if (!s.is_ok()) return s;
  }
  for (int i = 0; i < std::max(1, options.reader_connections); ++i) {
    ASSIGN_OR_RETURN(auto reader, Connection::open(options.path, false));
    sqlite3_busy_timeout(reader->raw(), options.busy_timeout_ms);
    s = reader->exec("PRAGMA foreign_keys=ON; PRAGMA query_only=1; PRAGMA mmap_size=" +
                             std::to_string(options.reader_mmap_bytes) + ";");
    if (!s.is_ok()) return s;
    db->readers_.push_back(std::move(reader));
  }
  if (options.checkpoint_interval_ms > 0) {
    s = db->writer_->exec("PRAGMA wal_autocheckpoint=0;");
    if (!s.is_ok()) return s;
    ASSIGN_OR_RETURN(auto checkpointer, Connection::open(options.path, false));
    db->checkpointer_ = std::move(checkpointer);
    db->checkpoint_thread_ = std::thread([raw = db.get()] { raw->checkpoint_loop(); });
  }
  return db;
}

Database::~Database() {
  {
    std::lock_guard lock(checkpoint_mu_);
    stopping_ = true;
  }
  checkpoint_cv_.notify_all();
  if (checkpoint_thread_.joinable()) checkpoint_thread_.join();
}

Status Database::checkpoint_now() {
  std::lock_guard checkpointing(checkpoint_mu_);  // not concurrently with checkpoint_loop
  std::lock_guard writing(write_mu_);
  const int rc = sqlite3_wal_checkpoint_v2(writer_->raw(), nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
  if (rc != SQLITE_OK) return Status::internal(std::string("wal_checkpoint(TRUNCATE): ") + sqlite3_errstr(rc));
  return Status::ok();
}

void Database::checkpoint_loop() {
  std::unique_lock lock(checkpoint_mu_);
  const auto period = std::chrono::milliseconds(options_.checkpoint_interval_ms);
  while (!checkpoint_cv_.wait_for(lock, period, [this] { return stopping_; })) {
    // PASSIVE copies what no reader still needs and waits for nobody; a busy
    // result just means the next round continues.
    (void)sqlite3_wal_checkpoint_v2(checkpointer_->raw(), nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
  }
}

Status Database::write(const Work& work) {
  std::lock_guard lock(write_mu_);
  Status s = writer_->exec("BEGIN IMMEDIATE");
  if (!s.is_ok()) return describe_storage_full(std::move(s));
  s = work(*writer_);
  writer_->reset_all();
  if (s.is_ok()) s = writer_->exec("COMMIT");
  // After SQLITE_FULL SQLite may have rolled the transaction back already;
  // otherwise this undoes every statement of `work`, not just the last one.
  if (!s.is_ok() && !sqlite3_get_autocommit(writer_->raw())) (void)writer_->exec("ROLLBACK");
  return describe_storage_full(std::move(s));
}

Status Database::with_writer(const Work& work) {
  std::lock_guard lock(write_mu_);
  Status s = work(*writer_);
  // A cached SELECT left on a row keeps a read snapshot open on the writer;
  // once another process (`token create`) commits, every later BEGIN
  // IMMEDIATE of this connection fails "database is locked" (BUSY_SNAPSHOT).
  writer_->reset_all();
  return describe_storage_full(std::move(s));
}

Status Database::read(const Work& work) {
  std::unique_ptr<Connection> conn;
  {
    std::unique_lock lock(pool_mu_);
    pool_cv_.wait(lock, [&] { return !readers_.empty(); });
    conn = std::move(readers_.back());
    readers_.pop_back();
  }
  Status s = conn->exec("BEGIN");
  if (s.is_ok()) {
    s = work(*conn);
    conn->reset_all();
    (void)conn->exec("COMMIT");
  }
  {
    std::lock_guard lock(pool_mu_);
    readers_.push_back(std::move(conn));
  }
  pool_cv_.notify_one();
  return s;
}

Status Database::describe_storage_full(Status s) const {
  if (!is_storage_full(s)) return s;
  const std::string why =
      options_.max_page_count > 0
          ? "cannot grow beyond storage.max_page_count=" + std::to_string(options_.max_page_count) + " (" +
                mebibytes(options_.max_page_count * int64_t{options_.page_size}) + " of " +
                std::to_string(options_.page_size) + "-byte pages) or its disk is full"
          : "cannot grow: its disk is full (no storage.max_page_count is set)";
  return Status::resource_exhausted(std::string(kStorageFull) + "the database '" + options_.path + "' " + why +
                                    "; this write was rolled back whole, stored data is intact; retry once space "
                                    "is freed [" + s.message().substr(kStorageFull.size()) + "]");
}

Status Database::quick_check() {
  std::lock_guard lock(write_mu_);
  return quick_check_file(*writer_, options_.path);
}

Status quick_check_file(Connection& c, const std::string& path) {
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v2(c.raw(), "PRAGMA quick_check(8)", -1, &raw, nullptr);
  if (rc != SQLITE_OK) return sqlite_error(c.raw(), rc, "PRAGMA quick_check of '" + path + "'");
  Statement st(c.raw(), raw);
  std::string findings;
  for (;;) {
    Result<bool> row = st.step();
    if (!row.is_ok()) {  // a page too damaged to even walk
      findings += (findings.empty() ? "" : "; ") + row.status().message();
      break;
    }
    if (!*row) break;
    std::string line = st.column_text(0);
    std::replace(line.begin(), line.end(), '\n', ' ');  // one log line
    if (line != "ok") findings += (findings.empty() ? "" : "; ") + line;
  }
  if (findings.empty()) return Status::ok();
  return Status::data_loss("database corrupt: '" + path + "' fails PRAGMA quick_check: " + findings);
}

}  // namespace seaprop::server
