// The web monitor over plain HTTP, as curl and scripts see it (label
// integration; no browser): the runs list for a user token in the
// Authorization header; 401 or a redirect to the login form without one;
// 403 for a worker token; the login's session cookie (HttpOnly,
// SameSite=Strict) and its end when its token is revoked; a cookie POST
// without the page's header refused; the SSE stream of a finished run from
// step 0 and resumed from Last-Event-ID.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

// A raw HTTP/1.0 POST with a form body (the login form) or none.
HttpResponse http_post(int port, const std::string& path, const std::string& body,
                       const std::vector<std::string>& headers = {}) {
  HttpResponse response;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  timeval timeout{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string request = "POST " + path +
                        " HTTP/1.0\r\nHost: 127.0.0.1\r\nContent-Type: application/x-www-form-urlencoded\r\n"
                        "Content-Length: " +
                        std::to_string(body.size()) + "\r\n";
  for (const auto& h : headers) request += h + "\r\n";
  request += "\r\n" + body;
  std::string raw;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      send(fd, request.data(), request.size(), 0) == static_cast<ssize_t>(request.size())) {
    char buffer[16384];
    for (ssize_t n; (n = recv(fd, buffer, sizeof buffer, 0)) > 0;) raw.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  const size_t end = raw.find("\r\n\r\n");
  if (raw.rfind("HTTP/", 0) != 0 || end == std::string::npos) return response;
  response.status = std::atoi(raw.c_str() + raw.find(' ') + 1);
  response.headers = raw.substr(0, end);
  response.body = raw.substr(end + 4);
  return response;
}

std::string header_value(const HttpResponse& r, const std::string& name) {
  std::smatch m;
  const std::regex line("(^|\r\n)" + name + ": ([^\r\n]*)", std::regex::icase);
  return std::regex_search(r.headers, m, line) ? m[2].str() : "";
}

// The data of each SSE event named `name` in a stream's body.
std::vector<nlohmann::json> events(const std::string& body, const std::string& name) {
  std::vector<nlohmann::json> out;
  const std::string marker = "event: " + name + "\n";
  for (size_t at = body.find(marker); at != std::string::npos; at = body.find(marker, at + 1)) {
    const size_t data = body.find("data: ", at);
    out.push_back(nlohmann::json::parse(body.substr(data + 6, body.find('\n', data) - data - 6)));
  }
  return out;
}

class WebMonitorAuth : public ::testing::Test {
 protected:
  WebMonitorAuth() : service_(ServerFlags{5000, 250, 100, {"--http-listen", "127.0.0.1:0"}}) {}
  int port() { return service_.http_port(); }
  std::string bearer(const std::string& token) { return "Authorization: Bearer " + token; }
  ServiceHarness service_;
};

TEST_F(WebMonitorAuth, RunsListNeedsAUserTokenAWorkerTokenIsRefusedAndNoTokenGoesToTheLoginForm) {
  ASSERT_GT(port(), 0) << service_.server_log();
  const std::int64_t case_id = service_.create_case(source_path("examples/dtc_calm.yaml"));
  const std::int64_t run_id = service_.submit(case_id);

  const HttpResponse user = http_get(port(), "/runs", {bearer(service_.user_token())});
  EXPECT_EQ(user.status, 200) << user.body;
  EXPECT_NE(user.headers.find("Content-Type: text/html"), std::string::npos) << user.headers;
  EXPECT_NE(user.body.find("<tr data-run-id=\"" + std::to_string(run_id) + "\">"), std::string::npos) << user.body;
  EXPECT_NE(user.body.find("dtc-calm"), std::string::npos) << "the case name, read from storage";
  EXPECT_NE(user.body.find("QUEUED"), std::string::npos);
  // Filters as `seaprop runs`.
  EXPECT_EQ(http_get(port(), "/runs?state=succeeded", {bearer(service_.user_token())})
                .body.find("data-run-id=\"" + std::to_string(run_id)),
            std::string::npos);
  EXPECT_EQ(http_get(port(), "/runs?state=sleeping", {bearer(service_.user_token())}).status, 400);

  const HttpResponse anonymous = http_get(port(), "/runs");
  EXPECT_EQ(anonymous.status, 303);
  EXPECT_EQ(header_value(anonymous, "Location"), "/login?next=/runs");
  EXPECT_EQ(http_get(port(), "/api/runs").status, 401);
  EXPECT_EQ(http_get(port(), "/api/runs/1/stream").status, 401);
  EXPECT_EQ(http_get(port(), "/runs", {"Authorization: Bearer sp_unknown"}).status, 401);

  EXPECT_EQ(http_get(port(), "/runs", {bearer(service_.worker_token())}).status, 403);
  EXPECT_EQ(http_get(port(), "/api/runs", {bearer(service_.worker_token())}).status, 403);
  EXPECT_EQ(http_post(port(), "/login", "token=" + service_.worker_token()).status, 403);

  // Read-only, plus cancel (CancelRun: a QUEUED run ends CANCELLED at once).
  const std::string cancel = "/api/runs/" + std::to_string(run_id) + "/cancel";
  EXPECT_EQ(http_post(port(), cancel, "", {bearer(service_.worker_token())}).status, 403);
  const HttpResponse cancelled = http_post(port(), cancel, "", {bearer(service_.user_token())});
  EXPECT_EQ(cancelled.status, 200) << cancelled.body;
  EXPECT_EQ(service_.get_run(run_id).state(), v1::CANCELLED);
  EXPECT_EQ(http_post(port(), cancel, "", {bearer(service_.user_token())}).status, 409) << "already final";
}

TEST_F(WebMonitorAuth, LoginSessionCookieIsHttpOnlyStrictAndEndsWhenItsTokenIsRevoked) {
  ASSERT_GT(port(), 0) << service_.server_log();
  const std::string db = service_.dir() + "/seaprop.db";
  const HttpResponse bad = http_post(port(), "/login", "token=sp_nothing&next=/runs");
  EXPECT_EQ(bad.status, 401);
  EXPECT_TRUE(header_value(bad, "Set-Cookie").empty());

  const HttpResponse login =
      http_post(port(), "/login", "token=" + service_.user_token() + "&next=/runs%3Fstate%3Dqueued");
  ASSERT_EQ(login.status, 303) << login.body;
  EXPECT_EQ(header_value(login, "Location"), "/runs?state=queued");
  const std::string cookie = header_value(login, "Set-Cookie");
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos) << cookie;
  EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos) << cookie;
  EXPECT_EQ(cookie.find("Secure"), std::string::npos) << "plain HTTP: " << cookie;
  const std::string session = cookie.substr(0, cookie.find(';'));
  EXPECT_EQ(http_get(port(), "/runs", {"Cookie: " + session}).status, 200);
  EXPECT_EQ(http_get(port(), "/api/runs", {"Cookie: other=1; " + session}).status, 200);
  // An open redirect is not followed.
  EXPECT_EQ(
      header_value(http_post(port(), "/login", "token=" + service_.user_token() + "&next=//evil.example/"), "Location"),
      "/runs");
  // A state change with the cookie needs the page's own header.
  EXPECT_EQ(http_post(port(), "/api/runs/1/cancel", "", {"Cookie: " + session}).status, 403);

  // token revoke deletes the token and, by the cascade, its sessions.
  Process lister({binary_path("server/seaprop-server"), "token", "list", "--db", db}, service_.dir() + "/tokens.txt");
  ASSERT_EQ(lister.wait(), 0);
  std::smatch m;
  const std::string tokens = read_file(service_.dir() + "/tokens.txt");
  ASSERT_TRUE(std::regex_search(tokens, m, std::regex("\n([0-9]+) +user "))) << tokens;
  Process revoke({binary_path("server/seaprop-server"), "token", "revoke", m[1].str(), "--db", db},
                 service_.dir() + "/revoke.txt");
  ASSERT_EQ(revoke.wait(), 0) << read_file(service_.dir() + "/revoke.txt");
  EXPECT_EQ(http_get(port(), "/runs", {"Cookie: " + session}).status, 303);
  EXPECT_EQ(http_get(port(), "/api/runs", {"Cookie: " + session}).status, 401);
}

TEST_F(WebMonitorAuth, StreamOfAFinishedRunCoversEveryStepOnceAndResumesFromLastEventId) {
  ASSERT_GT(port(), 0) << service_.server_log();
  const std::int64_t case_id = service_.create_case(source_path("examples/dtc_calm.yaml"));
  service_.start_worker("w");
  const std::int64_t run_id = service_.submit(case_id);
  const v1::Run run = service_.wait_final(run_id, std::chrono::seconds(60));
  ASSERT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  const std::string path = "/api/runs/" + std::to_string(run_id) + "/stream";

  const HttpResponse whole = http_get(port(), path, {bearer(service_.user_token())});
  ASSERT_EQ(whole.status, 200) << whole.body;
  EXPECT_NE(whole.headers.find("Content-Type: text/event-stream"), std::string::npos) << whole.headers;
  const auto header = events(whole.body, "header");
  ASSERT_EQ(header.size(), 1u);
  EXPECT_EQ(header[0]["channels"][0], "thrust");
  const auto samples = events(whole.body, "samples");
  ASSERT_FALSE(samples.empty());
  std::int64_t next = 0, points = 0;
  for (const auto& s : samples) {
    EXPECT_EQ(s["first_step"], next);
    next = s["next_step"];
    points += static_cast<std::int64_t>(s["t"].size());
    EXPECT_EQ(s["v"].size(), header[0]["channels"].size());
  }
  EXPECT_EQ(next, run.stored_steps());
  // The history is decimated to about 2000 points (ChartFeed's replay
  // budget), each batch at least 2.
  EXPECT_LE(points, 2000 + 2 * static_cast<std::int64_t>(samples.size()));
  ASSERT_EQ(events(whole.body, "final").size(), 1u);
  EXPECT_EQ(events(whole.body, "final")[0]["state"], "SUCCEEDED");

  const std::int64_t resume = run.stored_steps() / 2;
  const HttpResponse rest =
      http_get(port(), path, {bearer(service_.user_token()), "Last-Event-ID: " + std::to_string(resume)});
  const auto resumed = events(rest.body, "samples");
  ASSERT_FALSE(resumed.empty()) << rest.body;
  EXPECT_EQ(resumed.front()["first_step"], resume);
  EXPECT_EQ(resumed.back()["next_step"], run.stored_steps());
  EXPECT_EQ(http_get(port(), path + "?from=-3", {bearer(service_.user_token())}).status, 400);
}

}  // namespace
}  // namespace seaprop::testing
