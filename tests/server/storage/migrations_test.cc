#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "server/storage/migrations.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

TEST(Migrations, BuiltinMigrationsApplyAndRecordTheirVersion) {
  testing::TempDatabase t;  // applies builtin_migrations()
  auto v = schema_version(t.db());
  ASSERT_TRUE(v.is_ok()) << v.status().message();
  EXPECT_EQ(*v, builtin_migrations().back().version);
  // The schema is usable: the runs table exists with its foreign keys.
  EXPECT_GT(t.make_run(t.make_case()), 0);
}

TEST(Migrations, ReapplyingIsANoOp) {
  testing::TempDatabase t;
  auto again = apply_migrations(t.db(), builtin_migrations());
  ASSERT_TRUE(again.is_ok()) << again.status().message();
  EXPECT_EQ(*again, builtin_migrations().back().version);
}

TEST(Migrations, ApplyInOrderAndRecordEachVersion) {
  testing::TempDatabase t;
  std::vector<Migration> ms = builtin_migrations();
  const int base = ms.back().version;
  ms.push_back({base + 1, "x_a.sql", "CREATE TABLE extra_a(x INTEGER);"});
  ms.push_back({base + 2, "x_b.sql", "INSERT INTO extra_a(x) VALUES (7);"});
  auto v = apply_migrations(t.db(), ms);
  ASSERT_TRUE(v.is_ok()) << v.status().message();
  EXPECT_EQ(*v, base + 2);
  int64_t rows = 0;
  ASSERT_TRUE(t.db().read([&](Connection& c) {
    auto st = c.prepare("SELECT COUNT(*) FROM schema_version");
    if (!st.is_ok()) return st.status();
    (void)(*st)->step();
    rows = (*st)->column_int(0);
    return Status::ok();
  }).is_ok());
  EXPECT_EQ(rows, static_cast<int64_t>(ms.size()));
}

TEST(Migrations, FailedMigrationIsRolledBackAndNamed) {
  testing::TempDatabase t;
  std::vector<Migration> ms = builtin_migrations();
  const int base = ms.back().version;
  ms.push_back({base + 1, "bad.sql", "CREATE TABLE half_done(x INTEGER); THIS IS NOT SQL;"});
  auto v = apply_migrations(t.db(), ms);
  ASSERT_FALSE(v.is_ok());
  EXPECT_NE(v.status().message().find("bad.sql"), std::string::npos) << v.status().message();
  EXPECT_EQ(*schema_version(t.db()), base);
  // Rolled back as a whole: the table of its first statement is absent.
  Status probe = t.db().read([](Connection& c) { return c.exec("SELECT * FROM half_done"); });
  EXPECT_FALSE(probe.is_ok());
}

TEST(Migrations, NewerDatabaseThanServerIsRefused) {
  testing::TempDatabase t;
  // A server that knows no migration meets a database at version >= 1.
  auto v = apply_migrations(t.db(), {});
  ASSERT_FALSE(v.is_ok());
  EXPECT_EQ(v.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(v.status().message().find("newer"), std::string::npos);
}

TEST(Migrations, RunsStoredBeforeBackendsAreBuiltinRunsOnOneRank) {
  char tmpl[] = "/tmp/seaprop_migration_test_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  DatabaseOptions options;
  options.path = dir + "/old.db";
  auto db = Database::open(options);
  ASSERT_TRUE(db.is_ok()) << db.status().message();
  std::vector<Migration> before;  // the schema of a server from before migrations/0004
  for (const auto& m : builtin_migrations())
    if (m.version < 4) before.push_back(m);
  ASSERT_TRUE(apply_migrations(**db, before).is_ok());
  ASSERT_TRUE((*db)->write([](Connection& c) {
    RETURN_IF_ERROR(c.exec("INSERT INTO cases(id, name, created_ms) VALUES (1, 'c', 1)"));
    RETURN_IF_ERROR(c.exec("INSERT INTO case_revisions(case_id, revision, spec, spec_json, created_ms) "
                           "VALUES (1, 1, x'00', '{}', 1)"));
    return c.exec("INSERT INTO runs(case_id, case_revision, model, overrides, spec, state, max_attempts, priority, "
                  "labels, created_ms) VALUES (1, 1, 'ad', '[]', x'00', 1, 3, 0, '{}', 1)");
  }).is_ok());
  auto v = apply_migrations(**db, builtin_migrations());
  ASSERT_TRUE(v.is_ok()) << v.status().message();
  RunRecord run;
  ASSERT_TRUE((*db)->read([&](Connection& c) {
    ASSIGN_OR_RETURN(run, load_run(c, 1));
    return Status::ok();
  }).is_ok());
  EXPECT_EQ(run.backend, (RunBackend{"builtin", "", 1}));
  db->reset();
  std::filesystem::remove_all(dir);
}

// Two processes on one file (a server and `seaprop-server token create`):
// after the second commits, the first must still write. Before the fix the
// first's writer kept the read snapshot of the version query open, and every
// write failed "database is locked" for as long as it ran.
TEST(Migrations, AWriteByAnotherConnectionDoesNotLockTheServerOut) {
  testing::TempDatabase server;  // opened and migrated, as serve() does
  auto version = schema_version(server.db());
  ASSERT_TRUE(version.is_ok());
  {
    auto other = Database::open(DatabaseOptions{server.path()});
    ASSERT_TRUE(other.is_ok()) << other.status().message();
    ASSERT_TRUE(apply_migrations(**other, builtin_migrations()).is_ok());
    Status written = (*other)->write([](Connection& c) { return create_case(c, "by-the-other", "spec", "{}", 1).status(); });
    ASSERT_TRUE(written.is_ok()) << written.message();
  }
  EXPECT_GT(server.make_case("after-the-other-process"), 0);
}

// Two processes migrating a new file at once: each migration is applied once
// (the version is read again under the write lock), neither start fails.
TEST(Migrations, ConcurrentStartsOnANewFileApplyEachMigrationOnce) {
  for (int round = 0; round < 10; ++round) {
    char tmpl[] = "/tmp/seaprop_migration_race_XXXXXX";
    const std::string dir = mkdtemp(tmpl);
    const std::string path = dir + "/race.db";
    Result<int> results[2] = {0, 0};
    std::thread starts[2];
    for (int i = 0; i < 2; ++i) {
      starts[i] = std::thread([&, i] {
        auto db = Database::open(DatabaseOptions{path});
        results[i] = db.is_ok() ? apply_migrations(**db, builtin_migrations()) : Result<int>(db.status());
      });
    }
    for (auto& t : starts) t.join();
    for (const auto& r : results) {
      ASSERT_TRUE(r.is_ok()) << "round " << round << ": " << r.status().message();
      EXPECT_EQ(*r, builtin_migrations().back().version);
    }
    std::filesystem::remove_all(dir);
  }
}

}  // namespace
}  // namespace seaprop::server
