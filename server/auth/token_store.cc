#include "server/auth/token_store.h"

#include <openssl/evp.h>

#include <algorithm>
#include <optional>

#include "server/auth/random_hex.h"

namespace seaprop::server {

const char* role_name(Role r) {
  switch (r) {
    case Role::kUser: return "user";
    case Role::kWorker: return "worker";
    case Role::kAdmin: return "admin";
  }
  return "?";
}

Result<Role> parse_role(std::string_view text) {
  if (text == "user") return Role::kUser;
  if (text == "worker") return Role::kWorker;
  if (text == "admin") return Role::kAdmin;
  return Status::invalid_argument("role: must be user, worker or admin, got '" + std::string(text) + "'");
}

std::string sha256_hex(std::string_view data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(data.data(), data.size(), digest, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * len);
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

Result<std::string> create_token(Database& db, Role role, const std::string& name) {
  ASSIGN_OR_RETURN(const std::string random, random_hex(32));
  const std::string token = "sp_" + random;
  Status s = db.write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("INSERT INTO tokens(token_sha256, role, name, created_ms) VALUES(?, ?, ?, ?)"));
    return st->bind_text(1, sha256_hex(token)).bind_text(2, role_name(role)).bind_text(3, name).bind(4, now_ms()).run();
  });
  if (!s.is_ok()) return s;
  return token;
}

Result<std::vector<TokenRecord>> list_tokens(Database& db) {
  std::vector<TokenRecord> tokens;
  Status s = db.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("SELECT id, role, name, created_ms FROM tokens ORDER BY id"));
    while (true) {
      ASSIGN_OR_RETURN(auto row, st->step());
      if (!row) break;
      ASSIGN_OR_RETURN(Role role, parse_role(st->column_text(1)));
      tokens.push_back({st->column_int(0), role, st->column_text(2), st->column_int(3)});
    }
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return tokens;
}

Status revoke_token(Database& db, int64_t id) {
  bool deleted = false;
  Status s = db.write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("DELETE FROM tokens WHERE id = ?"));
    RETURN_IF_ERROR(st->bind(1, id).run());
    deleted = sqlite3_changes(c.raw()) > 0;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  if (!deleted) return Status::not_found("token " + std::to_string(id) + ": no such token (seaprop-server token list)");
  return Status::ok();
}

Result<TokenRecord> find_token(Database& db, std::string_view token) {
  std::optional<TokenRecord> found;
  const std::string hash = sha256_hex(token);
  Status s = db.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("SELECT id, role, name, created_ms FROM tokens WHERE token_sha256 = ?"));
    ASSIGN_OR_RETURN(auto row, st->bind_text(1, hash).step());
    if (!row) return Status::ok();
    ASSIGN_OR_RETURN(Role role, parse_role(st->column_text(1)));
    found = TokenRecord{st->column_int(0), role, st->column_text(2), st->column_int(3)};
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  if (!found) return Status::unauthenticated("authorization: unknown token");
  return *found;
}

Result<Role> lookup_token(Database& db, std::string_view token) {
  ASSIGN_OR_RETURN(TokenRecord record, find_token(db, token));
  return record.role;
}

Status authorize(Database& db, std::string_view header, std::initializer_list<Role> allowed) {
  constexpr std::string_view kPrefix = "Bearer ";
  if (header.empty()) return Status::unauthenticated("authorization: missing; send \"authorization: Bearer <token>\"");
  if (header.substr(0, kPrefix.size()) != kPrefix || header.size() == kPrefix.size()) {
    return Status::unauthenticated("authorization: must be \"Bearer <token>\"");
  }
  auto role = lookup_token(db, header.substr(kPrefix.size()));
  if (!role.is_ok()) return role.status();
  if (*role == Role::kAdmin || std::find(allowed.begin(), allowed.end(), *role) != allowed.end()) return Status::ok();
  std::string want;
  for (Role r : allowed) want += (want.empty() ? "" : " or ") + std::string(role_name(r));
  return Status::permission_denied(std::string("role: this call needs role ") + want + ", the token has role " +
                                   role_name(*role));
}

}  // namespace seaprop::server
