// `seaprop --help` and `seaprop COMMAND --help` of the built binary: every
// registered command (the CLI11 app as main.cc sets it up) is listed with its
// description and an example, and each command's own help ends with its
// examples, so a command added without them fails here.
#include <gtest/gtest.h>

#include <sstream>

#include "cli/command_help.h"
#include "tests/support/cli_process.h"
#include "tests/support/registered_commands.h"

namespace seaprop {
namespace {

using testing::registered_commands;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

TEST(CliHelp, EveryCommandHasExamplesThatCallIt) {
  const auto commands = registered_commands();
  ASSERT_GE(commands.size(), 6u);
  for (const auto& command : commands) {
    const auto& examples = cli::examples_of(*command.app);
    EXPECT_FALSE(examples.empty()) << "seaprop " << command.words() << " has no example (cli::set_examples)";
    const std::string call = "seaprop " + command.words();
    for (const std::string& e : examples)
      EXPECT_TRUE(e == call || starts_with(e, call + " ")) << "example of " << call << ": " << e;
  }
}

TEST(CliHelp, TopLevelHelpListsEveryCommandWithItsDescriptionAndAnExample) {
  const auto out = testing::run_seaprop("--help");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const auto lines = lines_of(out.output);
  for (const auto& command : registered_commands()) {
    if (command.path.size() != 1) continue;
    const std::string& name = command.path[0];
    bool described = false, exemplified = false;
    for (const std::string& line : lines) {
      const std::string after = line.size() > name.size() + 2 ? line.substr(name.size() + 2) : "";
      if (!starts_with(line, "  " + name + " ")) continue;
      // "  name   description" (CLI11's list) and "  name   seaprop name ..." (the examples).
      if (after.find(command.app->get_description()) != std::string::npos) described = true;
      if (after.find("seaprop " + name) != std::string::npos) exemplified = true;
    }
    EXPECT_TRUE(described) << name << " is not listed with its description in seaprop --help";
    EXPECT_TRUE(exemplified) << name << " has no example in seaprop --help";
  }
  EXPECT_EQ(out.output.find("(no example)"), std::string::npos) << out.output;
}

TEST(CliHelp, EachCommandsHelpEndsWithItsExamples) {
  for (const auto& command : registered_commands()) {
    const auto out = testing::run_seaprop(command.words() + " --help");
    EXPECT_EQ(out.exit_code, 0) << command.words() << ": " << out.output;
    const std::size_t heading = out.output.find("Example");
    ASSERT_NE(heading, std::string::npos) << "seaprop " << command.words() << " --help:\n" << out.output;
    for (const std::string& e : cli::examples_of(*command.app))
      EXPECT_NE(out.output.find("  " + e + "\n", heading), std::string::npos) << command.words() << ": " << e;
  }
}

}  // namespace
}  // namespace seaprop
