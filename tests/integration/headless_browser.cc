#include "tests/integration/headless_browser.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <openssl/evp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

namespace seaprop::testing {
namespace {

int connect_loopback(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

bool send_all(int fd, const std::string& data) {
  size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

// Reads exactly n bytes before the deadline.
bool read_exact(int fd, char* out, size_t n, std::chrono::steady_clock::time_point deadline) {
  size_t got = 0;
  while (got < n) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    const ssize_t r = recv(fd, out + got, n - got, 0);
    if (r <= 0) return false;
    got += static_cast<size_t>(r);
  }
  return true;
}

std::string base64_decode(const std::string& text) {
  std::string out(3 * (text.size() / 4) + 3, '\0');
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                reinterpret_cast<const unsigned char*>(text.data()), static_cast<int>(text.size()));
  if (n < 0) return "";
  size_t pad = 0;
  while (pad < 2 && pad < text.size() && text[text.size() - 1 - pad] == '=') ++pad;
  out.resize(static_cast<size_t>(n) - pad);
  return out;
}

// The body of GET path from chromium's DevTools HTTP server, which answers
// HTTP/1.1 only (http_get's HTTP/1.0 gets an empty reply).
std::string devtools_get(int port, const std::string& path) {
  const int fd = connect_loopback(port);
  if (fd < 0) return "";
  std::string raw;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  if (send_all(fd, "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")) {
    char ch = 0;
    while (read_exact(fd, &ch, 1, deadline)) raw += ch;
  }
  close(fd);
  const size_t body = raw.find("\r\n\r\n");
  return raw.rfind("HTTP/1.1 200", 0) == 0 && body != std::string::npos ? raw.substr(body + 4) : "";
}

// The page target's WebSocket path (/devtools/page/ID) from /json/list.
std::string page_path(int port) {
  const nlohmann::json targets = nlohmann::json::parse(devtools_get(port, "/json/list"), nullptr, false);
  if (!targets.is_array()) return "";
  for (const auto& t : targets) {
    if (t.value("type", "") != "page") continue;
    const std::string url = t.value("webSocketDebuggerUrl", "");
    const size_t at = url.find("/devtools/");
    if (at != std::string::npos) return url.substr(at);
  }
  return "";
}

}  // namespace

std::string HeadlessBrowser::find_chromium() {
  if (const char* env = std::getenv("SEAPROP_CHROMIUM"); env != nullptr && *env != '\0') return env;
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (access(path, X_OK) == 0) return path;
  }
  return "";
}

std::unique_ptr<HeadlessBrowser> HeadlessBrowser::launch(const std::string& dir, int width, int height,
                                                         std::string* why) {
  const std::string binary = find_chromium();
  if (binary.empty()) {
    *why = "chromium not found (apt-get install chromium, as deploy/install-deps.sh does; or set SEAPROP_CHROMIUM)";
    return nullptr;
  }
  const std::string profile = dir + "/chromium-profile";
  std::filesystem::create_directories(profile);
  std::unique_ptr<HeadlessBrowser> browser(new HeadlessBrowser());
  // --no-sandbox: the tests run as root in CI, where chromium's sandbox
  // refuses to start.
  browser->process_ = std::make_unique<Process>(
      std::vector<std::string>{binary, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                               "--no-default-browser-check", "--disable-extensions", "--hide-scrollbars",
                               "--remote-debugging-port=0", "--user-data-dir=" + profile,
                               "--window-size=" + std::to_string(width) + "," + std::to_string(height), "about:blank"},
      dir + "/chromium.log");
  int port = 0;
  const std::string active = profile + "/DevToolsActivePort";
  const bool up = wait_until(
      [&] {
        std::ifstream in(active);
        return static_cast<bool>(in >> port) && port > 0;
      },
      std::chrono::seconds(30));
  if (!up) {
    *why = "chromium did not open its DevTools port within 30 s: " + read_file(dir + "/chromium.log");
    return nullptr;
  }
  std::string path;
  wait_until([&] { return !(path = page_path(port)).empty(); }, std::chrono::seconds(10));
  browser->fd_ = path.empty() ? -1 : connect_loopback(port);
  if (browser->fd_ < 0) {
    *why = "chromium's DevTools page target is not reachable on port " + std::to_string(port);
    return nullptr;
  }
  const std::string upgrade = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                              "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                              "Sec-WebSocket-Key: c2VhcHJvcC1icm93c2VyIQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  std::string reply;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  char ch = 0;
  if (!send_all(browser->fd_, upgrade)) {
    *why = "cannot send the WebSocket upgrade";
    return nullptr;
  }
  while (reply.find("\r\n\r\n") == std::string::npos && read_exact(browser->fd_, &ch, 1, deadline)) reply += ch;
  if (reply.rfind("HTTP/1.1 101", 0) != 0) {
    *why = "chromium refused the DevTools WebSocket: " + reply;
    return nullptr;
  }
  browser->call("Page.enable");
  browser->call("Runtime.enable");
  return browser;
}

HeadlessBrowser::~HeadlessBrowser() {
  if (fd_ >= 0) close(fd_);
  if (process_) {
    process_->signal(SIGTERM);
    if (!wait_until([&] { return !process_->running(); }, std::chrono::seconds(5))) process_->signal(SIGKILL);
    process_->wait();
  }
}

bool HeadlessBrowser::send_text(const std::string& text) {
  std::string frame;
  frame += static_cast<char>(0x81);  // FIN, text
  const size_t n = text.size();
  if (n < 126) {
    frame += static_cast<char>(0x80 | n);
  } else if (n < 65536) {
    frame += static_cast<char>(0x80 | 126);
    frame += static_cast<char>(n >> 8);
    frame += static_cast<char>(n & 0xff);
  } else {
    frame += static_cast<char>(0x80 | 127);
    for (int i = 7; i >= 0; --i) frame += static_cast<char>((static_cast<uint64_t>(n) >> (8 * i)) & 0xff);
  }
  static std::mt19937 random(std::random_device{}());
  char mask[4];
  for (char& m : mask) m = static_cast<char>(random() & 0xff);
  frame.append(mask, 4);
  for (size_t i = 0; i < n; ++i) frame += static_cast<char>(text[i] ^ mask[i % 4]);
  return send_all(fd_, frame);
}

bool HeadlessBrowser::receive_message(std::string* out, std::chrono::steady_clock::time_point deadline) {
  out->clear();
  for (;;) {
    unsigned char head[2];
    if (!read_exact(fd_, reinterpret_cast<char*>(head), 2, deadline)) return false;
    const bool fin = head[0] & 0x80;
    const int opcode = head[0] & 0x0f;
    uint64_t length = head[1] & 0x7f;
    if (length >= 126) {
      unsigned char ext[8];
      const size_t bytes = length == 126 ? 2 : 8;
      if (!read_exact(fd_, reinterpret_cast<char*>(ext), bytes, deadline)) return false;
      length = 0;
      for (size_t i = 0; i < bytes; ++i) length = (length << 8) | ext[i];
    }
    std::string payload(length, '\0');
    if (length > 0 && !read_exact(fd_, payload.data(), length, deadline)) return false;
    if (opcode == 0x8) return false;               // close
    if (opcode == 0x9 || opcode == 0xA) continue;  // ping, pong (chromium does not ping its clients)
    *out += payload;
    if (fin) return true;
  }
}

nlohmann::json HeadlessBrowser::call(const std::string& method, const nlohmann::json& params,
                                     std::chrono::milliseconds timeout) {
  const int id = next_id_++;
  if (!send_text(nlohmann::json{{"id", id}, {"method", method}, {"params", params}}.dump())) {
    return {{"error", "send failed"}};
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string text;
  while (receive_message(&text, deadline)) {
    const nlohmann::json message = nlohmann::json::parse(text, nullptr, false);
    if (!message.is_object() || message.value("id", -1) != id) continue;  // an event, or another call's reply
    if (message.contains("error")) return {{"error", message["error"].dump()}};
    return message.value("result", nlohmann::json::object());
  }
  return {{"error", method + ": no reply within the timeout"}};
}

nlohmann::json HeadlessBrowser::evaluate(const std::string& expression, std::string* error) {
  const nlohmann::json result =
      call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}});
  if (result.contains("exceptionDetails") || result.contains("error")) {
    if (error != nullptr) *error = result.dump();
    return nullptr;
  }
  return result.contains("result") ? result["result"].value("value", nlohmann::json()) : nlohmann::json();
}

bool HeadlessBrowser::navigate(const std::string& url, std::chrono::milliseconds timeout) {
  const nlohmann::json result = call("Page.navigate", {{"url", url}});
  if (result.contains("error") || result.contains("errorText")) return false;
  return wait_for("document.readyState === 'complete' && location.href !== 'about:blank'", timeout);
}

bool HeadlessBrowser::wait_for(const std::string& expression, std::chrono::milliseconds timeout) {
  return wait_until([&] { return evaluate("Boolean(" + expression + ")") == true; }, timeout);
}

bool HeadlessBrowser::screenshot(const std::string& path) {
  const nlohmann::json result = call("Page.captureScreenshot", {{"format", "png"}, {"captureBeyondViewport", true}});
  if (!result.contains("data")) return false;
  const std::string png = base64_decode(result["data"].get<std::string>());
  std::ofstream out(path, std::ios::binary);
  out << png;
  return static_cast<bool>(out) && png.size() > 8;
}

bool log_in(HeadlessBrowser& browser, const std::string& base_url, const std::string& path, const std::string& token) {
  if (!browser.navigate(base_url + "/login?next=" + path)) return false;
  browser.evaluate("document.querySelector('input[name=token]').value = '" + token +
                   "'; document.querySelector('form.login').submit(); true");
  return browser.wait_for("location.pathname === '" + path + "' && document.readyState === 'complete'",
                          std::chrono::seconds(10));
}

std::string test_artifact(const std::string& name) {
  const std::string dir = binary_path("test-artifacts");
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

}  // namespace seaprop::testing
