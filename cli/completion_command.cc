// seaprop completion bash: prints the bash completion script, made from the
// registered commands (cli/bash_completion.h).
#include <iostream>

#include "cli/bash_completion.h"
#include "cli/command_help.h"
#include "cli/command_registry.h"

namespace seaprop::cli {
namespace {

const bool registered = CommandRegistry::add("completion", [](CLI::App& app) {
  auto shell = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("completion", "print the shell completion script of seaprop (bash)");
  cmd->add_option("shell", *shell, "the shell: bash")->required()->check(CLI::IsMember({"bash"}));
  // bash-completion also loads ~/.local/share/bash-completion/completions/;
  // for the current shell only: source <(seaprop completion bash).
  set_examples(*cmd, {"seaprop completion bash > ~/.local/share/bash-completion/completions/seaprop"});
  // `app` is the root the callback completes: it outlives the parse.
  cmd->callback([&app, shell] { std::cout << bash_completion_script(app); });
});

}  // namespace
}  // namespace seaprop::cli
