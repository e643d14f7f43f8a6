// HeadlessBrowser: Debian's chromium, headless, driven over the DevTools
// protocol for the web monitor's browser tests and its latency benchmark.
//
// Why the DevTools protocol and not `chromium --dump-dom`: the tests wait
// for live state (the thrust chart holding the run's points, a stream that
// reconnected after a server restart), which --dump-dom with
// --virtual-time-budget can only guess at with a fixed budget. Over the
// protocol a test evaluates JavaScript in the page (Runtime.evaluate) and
// waits on a condition with a deadline, as every other test here does.
//
// The browser runs with its own temporary profile and
// --remote-debugging-port=0; the port is read from the profile's
// DevToolsActivePort file. The client is a minimal WebSocket (RFC 6455)
// client: masked text frames out; text, continuation, ping and close frames
// in. One page (the first tab); calls are synchronous; events are skipped.
#pragma once

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {

class HeadlessBrowser {
 public:
  // The chromium binary ($SEAPROP_CHROMIUM, else chromium on PATH); "" when
  // there is none (the browser tests then skip with a message).
  static std::string find_chromium();
  // Starts chromium with a window of width x height and connects to its
  // first tab. Null with *why set when it cannot (no binary, no port).
  static std::unique_ptr<HeadlessBrowser> launch(const std::string& dir, int width, int height, std::string* why);
  ~HeadlessBrowser();

  // A DevTools command; the result object, or {"error": ...}.
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      std::chrono::milliseconds timeout = std::chrono::seconds(20));
  // The value of a JavaScript expression in the page (promises awaited);
  // null when it threw (the exception text in *error).
  nlohmann::json evaluate(const std::string& expression, std::string* error = nullptr);
  // Loads `url` and waits until document.readyState is "complete".
  bool navigate(const std::string& url, std::chrono::milliseconds timeout = std::chrono::seconds(20));
  // Waits until `expression` is true in the page.
  bool wait_for(const std::string& expression, std::chrono::milliseconds timeout);
  // A PNG screenshot of the page written to `path`.
  bool screenshot(const std::string& path);

 private:
  HeadlessBrowser() = default;
  bool send_text(const std::string& text);
  bool receive_message(std::string* out, std::chrono::steady_clock::time_point deadline);

  std::unique_ptr<Process> process_;
  int fd_ = -1;
  int next_id_ = 1;
};

// Logs in through the web monitor's login form at base_url with `token` and
// waits until the browser is at `path` (where the form sends it).
bool log_in(HeadlessBrowser& browser, const std::string& base_url, const std::string& path, const std::string& token);

// build/test-artifacts/NAME (the directory made), where the browser tests
// keep their screenshots.
std::string test_artifact(const std::string& name);

}  // namespace seaprop::testing
