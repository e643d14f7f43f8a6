// seaprop-server refuses to start on configuration it cannot use, naming the
// key and the file, before it touches the database (nothing is created).
#include <gtest/gtest.h>
#include <stdlib.h>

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
  // Runs the server with `flags`; returns its exit status, log in *log.
  int start(const std::vector<std::string>& flags, std::string* log) {
    std::vector<std::string> argv = {binary_path("server/seaprop-server"), "--listen", "127.0.0.1:0", "--db",
                                     dir_ + "/seaprop.db"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    Process server(argv, dir_ + "/server.log");
    const int status = server.wait();
    *log = read_file(dir_ + "/server.log");
    return status;
  }
  std::string dir_;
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

}  // namespace
}  // namespace seaprop::testing
