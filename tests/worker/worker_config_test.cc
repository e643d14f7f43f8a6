// The worker's configuration and what it advertises.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/common/version.h"
#include "worker/worker_config.h"

namespace seaprop {
namespace {

TEST(WorkerConfig, AWorkerThatSubstitutesModelsSaysSoInTheEngineVersionItsRunsRecord) {
  worker::WorkerConfig config;
  EXPECT_EQ(worker::advertised_engine_version(config), engine_version_text());
  config.run_model_as = {"ad=synthetic"};
  const std::string marked = worker::advertised_engine_version(config);
  EXPECT_EQ(marked.rfind(engine_version_text(), 0), 0u) << marked;
  EXPECT_NE(marked.find("NOT the engine's results"), std::string::npos) << marked;
  EXPECT_NE(marked.find("ad=synthetic"), std::string::npos) << marked;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("seaprop-worker-config-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(WorkerConfig, TokenFileAndCaFileAreReadAndAnUnreadableOneIsAnErrorNotAFallback) {
  worker::WorkerConfig config;
  config.token_file = temp_file("token", "sp_worker_123\n");
  config.ca_file = temp_file("ca.pem", "-----BEGIN CERTIFICATE-----\n");
  ASSERT_TRUE(worker::load_worker_files(config).is_ok());
  EXPECT_EQ(config.token, "sp_worker_123");
  EXPECT_EQ(config.ca_pem, "-----BEGIN CERTIFICATE-----\n");

  // Before, an unreadable token file left the token empty (the worker then
  // ran unauthenticated or on the environment's token) and an unreadable
  // ca_file gave the system's roots.
  worker::WorkerConfig missing_token;
  missing_token.token_file = config.token_file + ".missing";
  const Status token = worker::load_worker_files(missing_token);
  EXPECT_FALSE(token.is_ok());
  EXPECT_EQ(token.message().rfind("token_file: cannot read " + missing_token.token_file, 0), 0u) << token.message();

  worker::WorkerConfig empty_token;
  empty_token.token_file = temp_file("empty-token", "\n");
  EXPECT_NE(worker::load_worker_files(empty_token).message().find("holds no token"), std::string::npos);

  worker::WorkerConfig missing_ca;
  missing_ca.ca_file = config.ca_file + ".missing";
  const Status ca = worker::load_worker_files(missing_ca);
  EXPECT_EQ(ca.message().rfind("ca_file: cannot read " + missing_ca.ca_file, 0), 0u) << ca.message();
}

}  // namespace
}  // namespace seaprop
