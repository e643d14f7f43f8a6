// WebSessions: the web monitor's login sessions (server/http/web_sessions.h,
// migrations/0006).
#include "server/http/web_sessions.h"

#include <gtest/gtest.h>

#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::TempDatabase;

TEST(WebSessions, UserTokenLogsInWorkerTokenIsRefusedAndRevokingTheTokenEndsItsSessions) {
  TempDatabase t;
  WebSessions sessions(t.db(), {});
  auto user = create_token(t.db(), Role::kUser, "u");
  auto worker = create_token(t.db(), Role::kWorker, "w");
  ASSERT_TRUE(user.is_ok() && worker.is_ok());
  EXPECT_EQ(sessions.login(*worker).status().code(), StatusCode::kPermissionDenied);
  EXPECT_EQ(sessions.login("sp_unknown").status().code(), StatusCode::kUnauthenticated);
  auto id = sessions.login(*user);
  ASSERT_TRUE(id.is_ok()) << id.status().message();
  EXPECT_EQ(id->rfind("ws_", 0), 0u);
  EXPECT_EQ(id->size(), 3u + 64u);
  auto role = sessions.lookup(*id);
  ASSERT_TRUE(role.is_ok());
  EXPECT_EQ(*role, Role::kUser);
  EXPECT_EQ(sessions.lookup("ws_other").status().code(), StatusCode::kUnauthenticated);

  auto tokens = list_tokens(t.db());
  ASSERT_TRUE(tokens.is_ok());
  ASSERT_TRUE(revoke_token(t.db(), tokens->front().id).is_ok());
  EXPECT_EQ(sessions.lookup(*id).status().code(), StatusCode::kUnauthenticated);
  EXPECT_EQ(*sessions.count(), 0) << "deleted by the cascade";
}

TEST(WebSessions, TableHoldsAtMostMaxSessionsTheOldestGoFirst) {
  TempDatabase t;
  WebSessions sessions(t.db(), WebSessionOptions{3600 * 1000, 3});
  auto user = create_token(t.db(), Role::kUser, "u");
  ASSERT_TRUE(user.is_ok());
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) {
    auto id = sessions.login(*user);
    ASSERT_TRUE(id.is_ok());
    ids.push_back(*id);
    EXPECT_LE(*sessions.count(), 3);
  }
  EXPECT_EQ(*sessions.count(), 3);
  EXPECT_TRUE(sessions.lookup(ids[4]).is_ok()) << "the newest login always succeeds";
  EXPECT_TRUE(sessions.lookup(ids[2]).is_ok());
  EXPECT_FALSE(sessions.lookup(ids[0]).is_ok());
  EXPECT_FALSE(sessions.lookup(ids[1]).is_ok());
  ASSERT_TRUE(sessions.logout(ids[4]).is_ok());
  EXPECT_FALSE(sessions.lookup(ids[4]).is_ok());
}

TEST(WebSessions, ExpiredSessionNoLongerAuthenticates) {
  TempDatabase t;
  WebSessions sessions(t.db(), WebSessionOptions{-1, 10});  // expired at birth
  auto user = create_token(t.db(), Role::kUser, "u");
  auto id = sessions.login(*user);
  ASSERT_TRUE(id.is_ok());
  EXPECT_EQ(sessions.lookup(*id).status().code(), StatusCode::kUnauthenticated);
}

}  // namespace
}  // namespace seaprop::server
