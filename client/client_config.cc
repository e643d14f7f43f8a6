#include "client/client_config.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>

#include "engine/common/file_reader.h"

namespace seaprop::client {
namespace {

namespace fs = std::filesystem;

std::string expand_home(const std::string& path, const EnvLookup& env) {
  if (path.starts_with("~/")) {
    if (auto home = env("HOME")) return *home + path.substr(1);
  }
  return path;
}

std::optional<std::string> default_config_path(const EnvLookup& env) {
  if (auto xdg = env("XDG_CONFIG_HOME"); xdg && !xdg->empty()) return *xdg + "/seaprop/config.yaml";
  if (auto home = env("HOME"); home && !home->empty()) return *home + "/.config/seaprop/config.yaml";
  return std::nullopt;
}

struct FileSettings {
  std::optional<std::string> server, token;
  bool tls = false;
  std::string ca_file;
};

Result<std::string> read_token_file(const std::string& path, const std::string& config_path) {
  Result<std::string> token = read_first_line(path);
  if (!token.is_ok()) return Status::not_found(config_path + ": token_file: " + token.status().message());
  return token;
}

Result<FileSettings> read_config_file(const std::string& path, const EnvLookup& env) {
  FileSettings settings;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Status::invalid_argument(path + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) return settings;
  if (!root.IsMap()) return Status::invalid_argument(path + ": must be a mapping of key: value");
  try {
    for (const auto& item : root) {
      const auto key = item.first.as<std::string>();
      if (key == "server") settings.server = item.second.as<std::string>();
      else if (key == "token") settings.token = item.second.as<std::string>();
      else if (key == "tls") settings.tls = item.second.as<bool>();
      else if (key == "ca_file") settings.ca_file = expand_home(item.second.as<std::string>(), env);
      else if (key == "token_file") {
        auto token = read_token_file(expand_home(item.second.as<std::string>(), env), path);
        if (!token.is_ok()) return token.status();
        settings.token = token.value();
      } else {
        return Status::invalid_argument(path + ": unknown key \"" + key +
                                        "\" (known: server, token, token_file, tls, ca_file)");
      }
    }
  } catch (const YAML::Exception& e) {
    return Status::invalid_argument(path + ": wrong value type: " + e.what());
  }
  return settings;
}

}  // namespace

EnvLookup process_env() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* value = std::getenv(name.c_str());
    if (value == nullptr) return std::nullopt;
    return std::string(value);
  };
}

Result<bool> parse_switch(const std::string& what, const std::string& text) {
  if (text == "1" || text == "true" || text == "yes" || text == "on") return true;
  if (text == "0" || text == "false" || text == "no" || text == "off") return false;
  return Status::invalid_argument(what + ": must be 1/true/yes/on or 0/false/no/off, got \"" + text + "\"");
}

Result<ClientConfig> resolve_client_config(const ClientConfigFlags& flags, const EnvLookup& env) {
  ClientConfig config;
  std::optional<std::string> path = flags.config_file;
  if (!path) path = env("SEAPROP_CONFIG");
  const bool explicit_path = path.has_value();
  if (!path) path = default_config_path(env);

  FileSettings file;
  if (path && (explicit_path || fs::exists(*path))) {
    if (!fs::exists(*path)) return Status::not_found("config file \"" + *path + "\" does not exist");
    ASSIGN_OR_RETURN(auto read, read_config_file(*path, env));
    file = read;
  }
  const std::string file_source = path ? "config file " + *path : "";

  auto pick = [&](const std::optional<std::string>& flag, const char* env_name,
                  const std::optional<std::string>& from_file, std::string& value, std::string& source) {
    if (flag) { value = *flag; source = "flag"; }
    else if (auto e = env(env_name); e && !e->empty()) { value = *e; source = std::string("env ") + env_name; }
    else if (from_file) { value = *from_file; source = file_source; }
    else source = "default";
  };
  pick(flags.server, "SEAPROP_SERVER", file.server, config.server, config.server_source);
  pick(flags.token, "SEAPROP_TOKEN", file.token, config.token, config.token_source);
  config.tls = file.tls;
  config.ca_file = file.ca_file;
  if (auto tls = env("SEAPROP_TLS"); tls && !tls->empty()) {
    ASSIGN_OR_RETURN(config.tls, parse_switch("env SEAPROP_TLS", *tls));
  }
  if (auto ca = env("SEAPROP_CA_FILE"); ca && !ca->empty()) config.ca_file = *ca;
  // Roots are only used by TLS: naming them asks for it.
  if (!config.ca_file.empty()) config.tls = true;
  if (config.server.empty()) return Status::invalid_argument("server: must be host:port, got an empty string");
  if (!config.ca_file.empty()) {
    const bool from_env = env("SEAPROP_CA_FILE").value_or("") == config.ca_file;
    ASSIGN_OR_RETURN(config.ca_pem,
                     read_setting_file(from_env ? std::string("env SEAPROP_CA_FILE") : file_source + ": ca_file",
                                       config.ca_file));
  }
  return config;
}

}  // namespace seaprop::client
