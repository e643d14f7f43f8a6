// `seaprop completion bash` as bash uses it: the script the built binary
// prints is sourced by bash and its _seaprop function is asked, as at a
// <TAB>, for the words after each command. Every sub-command and option of
// the registered commands (the CLI11 app as main.cc sets it up) must be
// offered, so a command the script leaves out fails here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/support/cli_process.h"
#include "tests/support/registered_commands.h"

namespace seaprop {
namespace {

namespace fs = std::filesystem;
using testing::registered_commands;

// The completion script and a driver that sets COMP_WORDS/COMP_CWORD as bash
// does at a <TAB> and prints COMPREPLY, one word a line. The working
// directory holds one file, so file-name completion is seen and bounded.
struct CompletionFixture : ::testing::Test {
  static inline fs::path dir;
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("seaprop_completion_" + std::to_string(::getpid()));
    fs::create_directories(dir / "cwd");
    std::ofstream(dir / "cwd" / "hull.stl.gz") << "x";
    std::ofstream(dir / "driver.sh") << "source \"$1\" || exit 9\nshift\n"
                                        "COMP_WORDS=(seaprop \"$@\"); COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))\n"
                                        "_seaprop || exit 8\nprintf '%s\\n' \"${COMPREPLY[@]}\"\n";
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }

  static testing::CliOutcome script() {
    return testing::run_seaprop("completion bash > " + (dir / "seaprop.bash").string() + " 2>&1");
  }
  // The words offered after `words` with `current` being typed.
  static std::set<std::string> complete(const std::string& words, const std::string& current) {
    const auto out = testing::run_shell("cd " + (dir / "cwd").string() + " && bash " + (dir / "driver.sh").string() +
                                        " " + (dir / "seaprop.bash").string() + " " + words + " '" + current + "'");
    EXPECT_EQ(out.exit_code, 0) << words << " " << current << ": " << out.output;
    std::set<std::string> offered;
    std::istringstream lines(out.output);
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) offered.insert(line);
    return offered;
  }
  static std::set<std::string> option_names(const CLI::App& command) {
    std::set<std::string> names;
    for (const CLI::Option* o : command.get_options()) {
      for (const std::string& s : o->get_snames()) names.insert("-" + s);
      for (const std::string& l : o->get_lnames()) names.insert("--" + l);
    }
    return names;
  }
  void SetUp() override { ASSERT_EQ(script().exit_code, 0); }
};

TEST_F(CompletionFixture, EveryRegisteredCommandIsOfferedAfterItsParent) {
  const std::set<std::string> top = complete("", "");
  std::size_t top_level = 0;
  for (const auto& command : registered_commands()) {
    const std::string parent = command.words().substr(0, command.words().size() - command.path.back().size());
    const std::set<std::string> offered = command.path.size() == 1 ? top : complete(parent, "");
    EXPECT_TRUE(offered.count(command.path.back())) << "seaprop " << command.words() << " is not completed";
    top_level += command.path.size() == 1;
  }
  // The commands of every build (the local ones and this one) are among them.
  EXPECT_GE(top_level, 6u);
  for (const char* name : {"run", "rao", "hydrostatics", "analyze", "report", "completion"})
    EXPECT_TRUE(top.count(name)) << name;
  EXPECT_FALSE(top.count("hull.stl.gz")) << "seaprop takes no file before its command";
}

TEST_F(CompletionFixture, EveryOptionOfEveryCommandIsOfferedAfterADash) {
  for (const auto& command : registered_commands()) {
    const std::set<std::string> offered = complete(command.words(), "-");
    const std::set<std::string> expected = option_names(*command.app);
    EXPECT_FALSE(expected.empty()) << command.words();
    for (const std::string& name : expected)
      EXPECT_TRUE(offered.count(name)) << "seaprop " << command.words() << " " << name << " is not completed";
  }
}

TEST_F(CompletionFixture, OnlyTheTypedPrefixIsOffered) {
  EXPECT_EQ(complete("", "hyd"), std::set<std::string>{"hydrostatics"});
  EXPECT_EQ(complete("run", "--mo"), std::set<std::string>{"--model"});
}

TEST_F(CompletionFixture, FileNamesWhereACommandOrAnOptionTakesAValue) {
  // run takes the case file; report takes no positional argument.
  EXPECT_TRUE(complete("run", "hu").count("hull.stl.gz"));
  EXPECT_TRUE(complete("report", "").empty());
  // The value of --threads or --out: a file name, not the command's words.
  EXPECT_EQ(complete("report --threads", ""), std::set<std::string>{"hull.stl.gz"});
  EXPECT_EQ(complete("run --out", "hu"), std::set<std::string>{"hull.stl.gz"});
  // --quiet is a flag: the word after it is the command's again.
  EXPECT_TRUE(complete("run --quiet", "--mo").count("--model"));
  EXPECT_TRUE(complete("run --model ad", "--qu").count("--quiet"));
}

}  // namespace
}  // namespace seaprop
