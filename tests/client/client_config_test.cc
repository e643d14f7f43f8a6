// The client's configuration: resolution order flag > environment > file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "client/client_config.h"

namespace seaprop {
namespace {

client::EnvLookup env_of(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("seaprop-unit-" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(ClientConfig, FlagBeatsEnvironmentBeatsConfigFile) {
  const std::string file = temp_file("config.yaml", "server: file:1\ntoken: file-token\n");
  client::ClientConfigFlags flags;
  flags.config_file = file;
  auto from_file = client::resolve_client_config(flags, env_of({}));
  ASSERT_TRUE(from_file.is_ok()) << from_file.status().message();
  EXPECT_EQ(from_file->server, "file:1");
  EXPECT_EQ(from_file->token, "file-token");

  auto from_env = client::resolve_client_config(flags, env_of({{"SEAPROP_SERVER", "env:2"}}));
  EXPECT_EQ(from_env->server, "env:2");
  EXPECT_EQ(from_env->token, "file-token");

  flags.server = "flag:3";
  auto from_flag = client::resolve_client_config(flags, env_of({{"SEAPROP_SERVER", "env:2"}}));
  EXPECT_EQ(from_flag->server, "flag:3");
  EXPECT_EQ(from_flag->server_source, "flag");
}

TEST(ClientConfig, TlsAndTheCaFileComeFromTheEnvironmentOverTheFile) {
  const std::string ca = temp_file("ca.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
  const std::string file = temp_file("tls.yaml", "server: s:1\ntls: false\n");
  client::ClientConfigFlags flags;
  flags.config_file = file;
  auto plain = client::resolve_client_config(flags, env_of({}));
  ASSERT_TRUE(plain.is_ok()) << plain.status().message();
  EXPECT_FALSE(plain->tls);

  auto on = client::resolve_client_config(flags, env_of({{"SEAPROP_TLS", "1"}}));
  ASSERT_TRUE(on.is_ok()) << on.status().message();
  EXPECT_TRUE(on->tls);
  EXPECT_TRUE(on->ca_pem.empty());  // the system's roots

  // A CA file asks for TLS and is read.
  auto with_ca = client::resolve_client_config(flags, env_of({{"SEAPROP_CA_FILE", ca}}));
  ASSERT_TRUE(with_ca.is_ok()) << with_ca.status().message();
  EXPECT_TRUE(with_ca->tls);
  EXPECT_NE(with_ca->ca_pem.find("BEGIN CERTIFICATE"), std::string::npos);

  auto missing = client::resolve_client_config(flags, env_of({{"SEAPROP_CA_FILE", ca + ".absent"}}));
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.status().message().find("env SEAPROP_CA_FILE"), std::string::npos) << missing.status().message();

  auto bad = client::resolve_client_config(flags, env_of({{"SEAPROP_TLS", "maybe"}}));
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("env SEAPROP_TLS: must be 1/true"), std::string::npos);
}

TEST(ClientConfig, DefaultAddressWhenNothingIsSetAndNoDefaultFileExists) {
  auto config = client::resolve_client_config({}, env_of({{"HOME", "/nonexistent-home"}}));
  ASSERT_TRUE(config.is_ok());
  EXPECT_EQ(config->server, client::kDefaultServerAddress);
  EXPECT_TRUE(config->token.empty());
}

TEST(ClientConfig, UnknownKeyAndMissingExplicitFileAreErrorsNamingThem) {
  client::ClientConfigFlags flags;
  flags.config_file = temp_file("bad.yaml", "sever: x:1\n");
  auto bad = client::resolve_client_config(flags, env_of({}));
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("\"sever\""), std::string::npos);
  flags.config_file = "/nonexistent/seaprop.yaml";
  auto missing = client::resolve_client_config(flags, env_of({}));
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.status().message().find("/nonexistent/seaprop.yaml"), std::string::npos);
}

TEST(ClientConfig, ACaFileIsReadIntoThePemAndAnUnreadableOneIsAnErrorNamingIt) {
  const std::string pem = temp_file("roots.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
  client::ClientConfigFlags flags;
  flags.config_file = temp_file("tls.yaml", "server: host:1\ntls: true\nca_file: " + pem + "\n");
  auto config = client::resolve_client_config(flags, env_of({}));
  ASSERT_TRUE(config.is_ok()) << config.status().message();
  EXPECT_EQ(config->ca_pem.rfind("-----BEGIN CERTIFICATE-----", 0), 0u);

  // Before, a mistyped ca_file gave an empty root set silently.
  const std::string missing = pem + ".missing";
  flags.config_file = temp_file("tls-missing.yaml", "server: host:1\ntls: true\nca_file: " + missing + "\n");
  auto bad = client::resolve_client_config(flags, env_of({}));
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("ca_file: cannot read " + missing), std::string::npos)
      << bad.status().message();
}

}  // namespace
}  // namespace seaprop
