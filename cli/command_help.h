// Usage examples of the `seaprop` sub-commands. A command gives its examples
// where it declares its options; `seaprop COMMAND --help` ends with them and
// `seaprop --help` lists every command with its first example, so that a new
// command shows up in both without editing main.cc:
//
//   set_examples(*cmd, {"seaprop run examples/dtc_calm.yaml --out out/dtc_calm"});
//
// Each example is one command line, starting with "seaprop" and the
// command's path ("seaprop case create ..."); tests/cli/command_help_test.cc
// holds every registered command to that.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace seaprop::cli {

// Records `examples` for `command` and makes them its --help footer.
void set_examples(CLI::App& command, std::vector<std::string> examples);

// The examples given to `command`; empty when it has none.
const std::vector<std::string>& examples_of(const CLI::App& command);

// The footer of `seaprop --help`: one example per visible sub-command of
// `app` (its own first one, else its first sub-command's), built when the
// help is printed so that every registered command is in it.
std::string overview_footer(const CLI::App& app);

}  // namespace seaprop::cli
