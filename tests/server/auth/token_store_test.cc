#include <gtest/gtest.h>

#include "server/auth/token_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

TEST(TokenStore, Sha256MatchesTheFips180Vector) {
  // FIPS 180-2, Appendix B.1: SHA-256("abc").
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(TokenStore, TokensAreStoredOnlyAsHashes) {
  testing::TempDatabase t;
  auto token = create_token(t.db(), Role::kUser, "alice");
  ASSERT_TRUE(token.is_ok());
  std::string stored;
  ASSERT_TRUE(t.db().read([&](Connection& c) {
    auto st = c.prepare("SELECT token_sha256 FROM tokens");
    if (!st.is_ok()) return st.status();
    (void)(*st)->step();
    stored = (*st)->column_text(0);
    return Status::ok();
  }).is_ok());
  EXPECT_EQ(stored, sha256_hex(*token));
  EXPECT_EQ(stored.find(*token), std::string::npos);
}

TEST(TokenStore, RoleChecksGiveUnauthenticatedOrPermissionDenied) {
  testing::TempDatabase t;
  const std::string user = *create_token(t.db(), Role::kUser, "u");
  const std::string worker = *create_token(t.db(), Role::kWorker, "w");
  const std::string admin = *create_token(t.db(), Role::kAdmin, "a");
  EXPECT_TRUE(authorize(t.db(), "Bearer " + user, {Role::kUser}).is_ok());
  EXPECT_TRUE(authorize(t.db(), "Bearer " + admin, {Role::kWorker}).is_ok());
  EXPECT_EQ(authorize(t.db(), "Bearer " + worker, {Role::kUser}).code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(authorize(t.db(), "Bearer " + user, {Role::kWorker}).code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(authorize(t.db(), "", {Role::kUser}).code(), StatusCode::kUnauthenticated);
  EXPECT_EQ(authorize(t.db(), "Bearer sp_unknown", {Role::kUser}).code(), StatusCode::kUnauthenticated);
  EXPECT_EQ(authorize(t.db(), user, {Role::kUser}).code(), StatusCode::kUnauthenticated);  // no "Bearer "
}

TEST(TokenStore, ListShowsEveryTokenWithoutItAndRevokedTokensStopAuthenticating) {
  testing::TempDatabase t;
  const std::string user = *create_token(t.db(), Role::kUser, "alice");
  const std::string worker = *create_token(t.db(), Role::kWorker, "node-1");
  auto tokens = list_tokens(t.db());
  ASSERT_TRUE(tokens.is_ok()) << tokens.status().message();
  ASSERT_EQ(tokens->size(), 2u);
  EXPECT_EQ((*tokens)[0].name, "alice");
  EXPECT_EQ((*tokens)[0].role, Role::kUser);
  EXPECT_EQ((*tokens)[1].name, "node-1");
  EXPECT_EQ((*tokens)[1].role, Role::kWorker);
  EXPECT_GT((*tokens)[1].id, (*tokens)[0].id);
  EXPECT_GT((*tokens)[0].created_ms, 0);

  ASSERT_TRUE(revoke_token(t.db(), (*tokens)[1].id).is_ok());
  EXPECT_EQ(authorize(t.db(), "Bearer " + worker, {Role::kWorker}).code(), StatusCode::kUnauthenticated);
  EXPECT_TRUE(authorize(t.db(), "Bearer " + user, {Role::kUser}).is_ok());  // the others are untouched
  EXPECT_EQ(list_tokens(t.db())->size(), 1u);

  const Status again = revoke_token(t.db(), (*tokens)[1].id);
  EXPECT_EQ(again.code(), StatusCode::kNotFound);
  EXPECT_NE(again.message().find("token " + std::to_string((*tokens)[1].id) + ": no such token"), std::string::npos);
}

}  // namespace
}  // namespace seaprop::server
