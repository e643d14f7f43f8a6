// A fresh migrated SQLite database in a temporary directory, for the server's
// storage-level tests (no network).
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>

#include "server/storage/case_store.h"
#include "server/storage/database.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"

namespace seaprop::server::testing {

// Rows [first, first + n) of a deterministic 2-channel series: t = 0.1 step,
// channel 0 = step, channel 1 = -step.
inline SampleRows rows_of(int64_t first, int64_t n) {
  SampleRows r;
  r.first_step = first;
  r.channel_count = 2;
  for (int64_t s = first; s < first + n; ++s) {
    r.times_s.push_back(0.1 * static_cast<double>(s));
    r.values.push_back(static_cast<double>(s));
    r.values.push_back(-static_cast<double>(s));
  }
  return r;
}

class TempDatabase {
 public:
  TempDatabase() {
    char tmpl[] = "/tmp/seaprop_server_test_XXXXXX";
    dir_ = mkdtemp(tmpl);
    reopen(DatabaseOptions{});
    auto v = apply_migrations(*db_, builtin_migrations());
    EXPECT_TRUE(v.is_ok()) << v.status().message();
  }
  // Closes the database and opens it again with `options` (its path is
  // always path()), as a server restart with another configuration does.
  void reopen(DatabaseOptions options) {
    db_.reset();
    options.path = path();
    auto db = Database::open(options);
    ASSERT_TRUE(db.is_ok()) << db.status().message();
    db_ = std::move(db).value();
  }
  // Closes the database (its WAL is folded into the file).
  void close() { db_.reset(); }
  std::string path() const { return dir_ + "/test.db"; }
  ~TempDatabase() {
    db_.reset();
    std::filesystem::remove_all(dir_);
  }
  Database& db() { return *db_; }
  const std::string& dir() const { return dir_; }

  // A case with one revision (storage does not validate specs).
  int64_t make_case(const std::string& name = "c") {
    int64_t id = 0;
    Status s = db_->write([&](Connection& c) {
      auto r = create_case(c, name, "spec", "{}", 1);
      if (!r.is_ok()) return r.status();
      id = r->id;
      return Status::ok();
    });
    EXPECT_TRUE(s.is_ok()) << s.message();
    return id;
  }

  int64_t make_run(int64_t case_id, const std::string& model = "ad", int priority = 0, int max_attempts = 3,
                   RunBackend backend = {}) {
    NewRun r;
    r.backend = std::move(backend);
    r.case_id = case_id;
    r.case_revision = 1;
    r.model = model;
    r.priority = priority;
    r.max_attempts = max_attempts;
    r.resolved_spec = "spec";
    int64_t id = 0;
    Status s = db_->write([&](Connection& c) {
      auto x = insert_run(c, r, 1);
      if (!x.is_ok()) return x.status();
      id = *x;
      return Status::ok();
    });
    EXPECT_TRUE(s.is_ok()) << s.message();
    return id;
  }

  // A run of a new case with the channels of rows_of ("a", "b").
  int64_t make_run_with_two_channels() {
    const int64_t id = make_run(make_case());
    Status s = db_->write([&](Connection& c) { return set_channels(c, id, {{"a", "N", ""}, {"b", "N", ""}}); });
    EXPECT_TRUE(s.is_ok()) << s.message();
    return id;
  }

  RunRecord run(int64_t id) {
    RunRecord out;
    Status s = db_->read([&](Connection& c) {
      auto r = load_run(c, id);
      if (!r.is_ok()) return r.status();
      out = *r;
      return Status::ok();
    });
    EXPECT_TRUE(s.is_ok()) << s.message();
    return out;
  }

 private:
  std::string dir_;
  std::unique_ptr<Database> db_;
};

}  // namespace seaprop::server::testing
