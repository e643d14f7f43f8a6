#include "cli/command_registry.h"

#include <map>

namespace seaprop::cli {
namespace {
std::map<std::string, CommandRegistry::Setup>& registry() {
  static std::map<std::string, CommandRegistry::Setup> commands;
  return commands;
}
int g_exit_code = kExitOk;
}  // namespace

bool CommandRegistry::add(std::string name, Setup setup) {
  registry().emplace(std::move(name), std::move(setup));
  return true;
}
void CommandRegistry::setup_all(CLI::App& app) {
  for (auto& [name, setup] : registry()) setup(app);
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

}  // namespace seaprop::cli
