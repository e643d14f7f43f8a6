// Bearer tokens: created by `seaprop-server token create`, stored only as
// their SHA-256 (so a copy of the database does not reveal usable tokens),
// looked up on every RPC.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "server/storage/database.h"

namespace seaprop::server {

enum class Role { kUser, kWorker, kAdmin };

const char* role_name(Role r);
// "user", "worker" or "admin"; INVALID_ARGUMENT otherwise.
Result<Role> parse_role(std::string_view text);

// Lowercase hex SHA-256 of `data` (OpenSSL EVP).
std::string sha256_hex(std::string_view data);

// Creates a token (256 random bits, "sp_" + hex) and stores its hash.
// Returns the token: it is shown once and never stored in clear.
Result<std::string> create_token(Database& db, Role role, const std::string& name);

// A stored token as `seaprop-server token list` shows it (never the token).
struct TokenRecord {
  int64_t id = 0;
  Role role = Role::kUser;
  std::string name;
  int64_t created_ms = 0;
};

// Every stored token, oldest first.
Result<std::vector<TokenRecord>> list_tokens(Database& db);

// Deletes token `id`: from the next RPC on it no longer authenticates
// (every RPC looks its token up). NOT_FOUND naming the id when none.
Status revoke_token(Database& db, int64_t id);

// The role of a presented token; UNAUTHENTICATED when unknown.
Result<Role> lookup_token(Database& db, std::string_view token);
// The stored record of a presented token (id, role, name); UNAUTHENTICATED
// when unknown. The web monitor ties its sessions to the token's id.
Result<TokenRecord> find_token(Database& db, std::string_view token);

// Checks the "authorization" metadata value ("Bearer <token>") against the
// roles allowed for an RPC: UNAUTHENTICATED when missing, malformed or
// unknown; PERMISSION_DENIED when the token's role is not allowed (admin is
// always allowed).
Status authorize(Database& db, std::string_view authorization_header, std::initializer_list<Role> allowed);

}  // namespace seaprop::server
