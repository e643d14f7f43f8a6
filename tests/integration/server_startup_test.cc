// seaprop-server refuses to start on configuration it cannot use, naming the
// key and the file, before it touches the database (nothing is created); and
// on a metrics address it cannot bind, naming it (exit 3, as for listen).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

class ServerStartup : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/seaprop_startup_XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Runs the server with `flags`; returns its exit status, this start's log
  // in *log. A server that starts anyway is stopped after 20 s (exit 0).
  int start(const std::vector<std::string>& flags, std::string* log) {
    std::vector<std::string> argv = {binary_path("server/seaprop-server"), "--listen", "127.0.0.1:0", "--db",
                                     dir_ + "/seaprop.db"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    const std::string log_path = dir_ + "/server-" + std::to_string(starts_++) + ".log";
    Process server(argv, log_path);
    if (!wait_until([&] { return !server.running(); }, std::chrono::seconds(20))) server.signal(SIGTERM);
    const int status = server.wait();
    *log = read_file(log_path);
    return status;
  }
  std::string dir_;
  int starts_ = 0;
};

TEST_F(ServerStartup, UnreadableTlsCertificateIsNamedAndNothingIsCreated) {
  std::ofstream(dir_ + "/key.pem") << "-----BEGIN PRIVATE KEY-----\n";
  std::string log;
  EXPECT_EQ(start({"--tls-cert", dir_ + "/missing.pem", "--tls-key", dir_ + "/key.pem"}, &log), 2);
  EXPECT_NE(log.find("tls.cert: cannot read " + dir_ + "/missing.pem"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/seaprop.db"));
}

TEST_F(ServerStartup, EmptyTlsKeyIsNamed) {
  std::ofstream(dir_ + "/key.pem").flush();
  std::ofstream(dir_ + "/cert.pem") << "-----BEGIN CERTIFICATE-----\n";
  std::string log;
  EXPECT_EQ(start({"--tls-cert", dir_ + "/cert.pem", "--tls-key", dir_ + "/key.pem"}, &log), 2);
  EXPECT_NE(log.find("tls.key: " + dir_ + "/key.pem is empty"), std::string::npos) << log;
}

TEST_F(ServerStartup, DatabaseWithADamagedPageIsRefusedWithExitCode2) {
  // A sound database (token create migrates it), then page 2's b-tree header overwritten.
  const std::string db = dir_ + "/seaprop.db";
  Process token({binary_path("server/seaprop-server"), "token", "create", "--role", "user", "--db", db},
                dir_ + "/token.log");
  ASSERT_EQ(token.wait(), 0) << read_file(dir_ + "/token.log");
  constexpr std::int64_t kPageBytes = 65536;
  ASSERT_GT(std::filesystem::file_size(db), static_cast<std::uintmax_t>(2 * kPageBytes));
  {
    std::fstream f(db, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(kPageBytes);
    const std::string garbage(64, static_cast<char>(0xA5));
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  std::string log;
  EXPECT_EQ(start({}, &log), 2);
  EXPECT_NE(log.find("database corrupt: '" + db + "' fails PRAGMA quick_check"), std::string::npos) << log;
  EXPECT_NE(log.find("refusing to serve it"), std::string::npos) << log;
  EXPECT_EQ(log.find("event=listening"), std::string::npos) << log;
}

TEST_F(ServerStartup, ATakenMetricsPortIsExitCode3NamingTheAddress) {
  const int taken = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  ASSERT_EQ(bind(taken, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(listen(taken, 1), 0);
  ASSERT_EQ(getsockname(taken, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const std::string address = "127.0.0.1:" + std::to_string(ntohs(addr.sin_port));
  std::string log;
  EXPECT_EQ(start({"--metrics-listen", address}, &log), 3);
  close(taken);
  EXPECT_NE(log.find("event=listen_failed metrics.listen=" + address), std::string::npos) << log;
  EXPECT_NE(log.find("cannot listen on " + address), std::string::npos) << log;
  EXPECT_EQ(log.find("event=listening"), std::string::npos) << log;
}

TEST_F(ServerStartup, ANonLoopbackOrMalformedMetricsAddressIsRefusedWithExitCode1) {
  std::string log;
  EXPECT_EQ(start({"--metrics-listen", "0.0.0.0:9464"}, &log), 1);
  EXPECT_NE(log.find("metrics.listen: '0.0.0.0:9464' is not a loopback address"), std::string::npos) << log;
  EXPECT_NE(log.find("--allow-insecure"), std::string::npos) << log;
  // civetweb would take a list, and bind the second address to every interface.
  EXPECT_EQ(start({"--metrics-listen", "127.0.0.1:9464,0.0.0.0:9465"}, &log), 1);
  EXPECT_NE(log.find("metrics.listen: must be host:port"), std::string::npos) << log;
  EXPECT_EQ(start({"--metrics-listen", "9464"}, &log), 1);
  EXPECT_NE(log.find("metrics.listen: must be host:port"), std::string::npos) << log;
  EXPECT_EQ(start({"--metrics-listen", "127.0.0.1:70000"}, &log), 1);
  EXPECT_NE(log.find("port 0..65535"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/seaprop.db"));
}

// The web monitor's address follows the gRPC listener's rule: plain HTTP off
// loopback needs --allow-insecure; one host:port only; a taken port is exit 3.
TEST_F(ServerStartup, WebMonitorAddressOffLoopbackMalformedOrTakenIsRefused) {
  std::string log;
  EXPECT_EQ(start({"--http-listen", "0.0.0.0:8080"}, &log), 1);
  EXPECT_NE(log.find("http.listen: '0.0.0.0:8080' is not a loopback address; plain HTTP there needs --allow-insecure"),
            std::string::npos)
      << log;
  EXPECT_EQ(start({"--http-listen", "8080"}, &log), 1);
  EXPECT_NE(log.find("http.listen: must be host:port"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/seaprop.db"));

  const int taken = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  ASSERT_EQ(bind(taken, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(listen(taken, 1), 0);
  ASSERT_EQ(getsockname(taken, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const std::string address = "127.0.0.1:" + std::to_string(ntohs(addr.sin_port));
  EXPECT_EQ(start({"--http-listen", address}, &log), 3);
  close(taken);
  EXPECT_NE(log.find("event=listen_failed http.listen=" + address), std::string::npos) << log;
  EXPECT_EQ(log.find("event=listening"), std::string::npos) << log;
}

}  // namespace
}  // namespace seaprop::testing
