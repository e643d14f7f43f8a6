// Where the CLI finds the server and its token.
//
// Resolution order, per setting: the command-line flag, then the environment
// (SEAPROP_SERVER, SEAPROP_TOKEN), then the config file
// (~/.config/seaprop/config.yaml, or $XDG_CONFIG_HOME/seaprop/config.yaml,
// or the file named by --config / SEAPROP_CONFIG), then the default address.
// TLS: SEAPROP_TLS (1/0) and SEAPROP_CA_FILE over the file's tls and
// ca_file; a CA file, from either, turns TLS on.
//
// config.yaml:
//   server: seaprop.example.org:7443
//   token: sp_user_...            # or token_file: ~/.config/seaprop/token
//   tls: true                     # optional; default plain text (loopback)
//   ca_file: /etc/ssl/certs/our-ca.pem
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "engine/common/status.h"

namespace seaprop::client {

inline constexpr const char* kDefaultServerAddress = "127.0.0.1:50051";

struct ClientConfig {
  std::string server = kDefaultServerAddress;
  std::string token;          // empty: no Authorization metadata
  bool tls = false;
  std::string ca_file;        // PEM roots for TLS; empty = system roots
  std::string ca_pem;         // ca_file's content (read by resolve_client_config)
  std::string server_source;  // "flag", "env", "config file <path>", "default"
  std::string token_source;
};

struct ClientConfigFlags {
  std::optional<std::string> server;
  std::optional<std::string> token;
  std::optional<std::string> config_file;
};

// Looks an environment variable up; std::getenv in production, a map in tests.
using EnvLookup = std::function<std::optional<std::string>(const std::string&)>;
EnvLookup process_env();

// Resolves the settings. A missing default config file is fine; a config file
// named explicitly but missing, or one that does not parse, is an error
// naming the file and the key; so is a ca_file that cannot be read.
Result<ClientConfig> resolve_client_config(const ClientConfigFlags& flags, const EnvLookup& env);

}  // namespace seaprop::client
