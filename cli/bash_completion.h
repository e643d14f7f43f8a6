// The bash completion script of `seaprop`, made from the CLI11 app after
// every command registered (cli/command_registry.h), so that it names each
// sub-command and option the binary has and never lags behind them.
// `seaprop completion bash` prints it; the Debian package installs it as
// /usr/share/bash-completion/completions/seaprop.
//
// What it completes: at a command (the words typed so far select the path,
// e.g. "seaprop case create"), its sub-commands, and file names where the
// command takes positional arguments; after "-", the command's options; after
// an option that takes a value, file names (the value may be a path; other
// values are typed).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace seaprop::cli {

// The script for `app`, the root of `seaprop`: defines the function _seaprop
// and registers it with `complete`. Hidden commands and options (empty group)
// are left out.
std::string bash_completion_script(const CLI::App& app);

}  // namespace seaprop::cli
