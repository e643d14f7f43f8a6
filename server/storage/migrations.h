// Numbered schema migrations, applied in order at start-up.
//
// Each migration is migrations/NNNN_name.sql in the source tree, embedded in
// the binary at build time (so an installed server needs no source tree).
// apply_migrations() records every applied version in schema_version; a
// database whose version is newer than this server knows, or a migration
// that fails, stops start-up with a message naming the version and the
// SQLite error. A failed migration is rolled back as a whole.
#pragma once

#include <string>
#include <vector>

#include "server/storage/database.h"

namespace seaprop::server {

struct Migration {
  int version;       // NNNN from the file name, > 0, strictly increasing
  std::string name;  // the file name
  std::string sql;
};

// The migrations built into this binary, in version order.
const std::vector<Migration>& builtin_migrations();

// Applies every migration newer than the recorded version. Returns the
// schema version after the call.
Result<int> apply_migrations(Database& db, const std::vector<Migration>& migrations);

// The recorded schema version (0 for an empty database).
Result<int> schema_version(Database& db);

}  // namespace seaprop::server
