#include "cli/command_help.h"

#include <algorithm>
#include <map>

namespace seaprop::cli {
namespace {

// Keyed by the command's App, which its parent owns for the program's life.
std::map<const CLI::App*, std::vector<std::string>>& examples_by_command() {
  static std::map<const CLI::App*, std::vector<std::string>> examples;
  return examples;
}

std::string footer_text(const std::vector<std::string>& examples) {
  std::string text = examples.size() == 1 ? "Example:\n" : "Examples:\n";
  for (const std::string& e : examples) text += "  " + e + "\n";
  return text;
}

bool visible(const CLI::App* command) { return !command->get_group().empty(); }

// The example `seaprop --help` shows for `command`, "" when it has none.
std::string first_example(const CLI::App& command) {
  const auto& own = examples_of(command);
  if (!own.empty()) return own.front();
  for (const CLI::App* sub : command.get_subcommands([](const CLI::App* s) { return visible(s); }))
    if (const auto& nested = examples_of(*sub); !nested.empty()) return nested.front();
  return "";
}

}  // namespace

void set_examples(CLI::App& command, std::vector<std::string> examples) {
  command.footer(footer_text(examples));
  examples_by_command()[&command] = std::move(examples);
}

const std::vector<std::string>& examples_of(const CLI::App& command) {
  static const std::vector<std::string> none;
  const auto found = examples_by_command().find(&command);
  return found == examples_by_command().end() ? none : found->second;
}

std::string overview_footer(const CLI::App& app) {
  std::string text = "Examples (seaprop COMMAND --help: the command's options and more examples):";
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App* s) { return visible(s); })) {
    std::string name = sub->get_name();
    name.resize(std::max<std::size_t>(name.size() + 1, 14), ' ');
    const std::string example = first_example(*sub);
    text += "\n  " + name + (example.empty() ? "(no example)" : example);
  }
  return text;  // CLI11 ends the help after it
}

}  // namespace seaprop::cli
