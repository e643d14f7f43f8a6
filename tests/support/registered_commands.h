// The sub-command tree of `seaprop` as the CLI tests expect it: a CLI11 app
// with every registered command set up, as main.cc does, walked into paths
// ("case create"), so that a test checks each command without listing them.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/command_registry.h"

namespace seaprop::testing {

struct RegisteredCommand {
  std::vector<std::string> path;  // {"case", "create"}
  const CLI::App* app = nullptr;
  std::string words() const {
    std::string text;
    for (const std::string& p : path) text += (text.empty() ? "" : " ") + p;
    return text;
  }
};

inline bool visible(const CLI::App* command) { return !command->get_group().empty(); }

inline void walk(const CLI::App& app, std::vector<std::string> path, std::vector<RegisteredCommand>& out) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App* s) { return visible(s); })) {
    std::vector<std::string> sub_path = path;
    sub_path.push_back(sub->get_name());
    out.push_back({sub_path, sub});
    walk(*sub, sub_path, out);
  }
}

// The root app with every registered command; lives for the test program.
inline CLI::App& registered_app() {
  static CLI::App* app = [] {
    auto* root = new CLI::App("seaprop");
    cli::CommandRegistry::setup_all(*root);
    return root;
  }();
  return *app;
}

// Every visible command and nested command, parents before their children.
inline std::vector<RegisteredCommand> registered_commands() {
  std::vector<RegisteredCommand> out;
  walk(registered_app(), {}, out);
  return out;
}

}  // namespace seaprop::testing
