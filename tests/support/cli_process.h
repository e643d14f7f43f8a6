// Runs the built `seaprop` binary in a shell and collects its output and exit
// code, for the CLI tests (the binary is built by the same build as the test).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace seaprop::testing {

struct CliOutcome {
  int exit_code = -1;
  std::string output;
};

// Runs `command` with /bin/sh and collects its stdout and exit code.
inline CliOutcome run_shell(const std::string& command) {
  CliOutcome o;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return o;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) o.output.append(buffer, n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

// The built seaprop's path.
inline std::string seaprop_binary() { return std::string(SEAPROP_BINARY_DIR) + "/cli/seaprop"; }

// `arguments` is passed to the shell as written. stderr joins the output
// unless with_stderr is false (then it is dropped, so that --json parses).
inline CliOutcome run_seaprop(const std::string& arguments, bool with_stderr = true) {
  return run_shell(seaprop_binary() + " " + arguments + (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

}  // namespace seaprop::testing
