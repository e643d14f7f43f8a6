#include "cli/bash_completion.h"

#include <sstream>
#include <vector>

#include "engine/common/version.h"

namespace seaprop::cli {
namespace {

// One command of the tree, by its path from the root ("seaprop case create").
struct CommandWords {
  std::string path;
  std::vector<std::string> subcommands, options, valued_options;
  bool takes_positionals = false;
};

void collect(const CLI::App& command, const std::string& path, std::vector<CommandWords>& out) {
  CommandWords words{path, {}, {}, {}, false};
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_group().empty()) continue;  // hidden
    if (!option->nonpositional()) {
      words.takes_positionals = true;
      continue;
    }
    std::vector<std::string> names;
    for (const std::string& s : option->get_snames()) names.push_back("-" + s);
    for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
    words.options.insert(words.options.end(), names.begin(), names.end());
    // A flag expects no value (CLI11: expected(0)); anything else consumes
    // the next word (--savgol's two are one word, "window,order").
    if (option->get_items_expected_max() > 0)
      words.valued_options.insert(words.valued_options.end(), names.begin(), names.end());
  }
  std::vector<const CLI::App*> subs =
      command.get_subcommands([](const CLI::App* sub) { return !sub->get_group().empty(); });
  for (const CLI::App* sub : subs) words.subcommands.push_back(sub->get_name());
  out.push_back(std::move(words));
  for (const CLI::App* sub : subs) collect(*sub, path + " " + sub->get_name(), out);
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

// One associative-array initialiser line per command: ["path"]="words".
template <typename Words>
void write_table(std::ostream& out, const char* name, const std::vector<CommandWords>& commands, Words words) {
  out << "  local -A " << name << "=(\n";
  for (const CommandWords& c : commands) out << "    [\"" << c.path << "\"]=\"" << words(c) << "\"\n";
  out << "  )\n";
}

// The part that does not depend on the commands: find the command the words
// before the cursor select (skipping the values of valued options), then
// offer that command's words.
constexpr const char* kCompletionLogic = R"(  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}
  local path=seaprop word skip=0 i
  for (( i = 1; i < COMP_CWORD; i++ )); do
    word=${COMP_WORDS[i]}
    if (( skip )); then skip=0; continue; fi
    if [[ " ${valued[$path]} " == *" $word "* ]]; then skip=1; continue; fi
    if [[ " ${commands[$path]} " == *" $word "* ]]; then path="$path $word"; fi
  done
  COMPREPLY=()
  if (( COMP_CWORD > 1 )) && [[ " ${valued[$path]} " == *" $prev "* ]]; then
    compopt -o filenames 2>/dev/null
    mapfile -t COMPREPLY < <(compgen -f -- "$cur")
  elif [[ $cur == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "${options[$path]}" -- "$cur")
  else
    mapfile -t COMPREPLY < <(compgen -W "${commands[$path]}" -- "$cur")
    if [[ -n ${positionals[$path]} ]]; then
      compopt -o filenames 2>/dev/null
      mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -- "$cur")
    fi
  fi
}
complete -F _seaprop seaprop
)";

}  // namespace

std::string bash_completion_script(const CLI::App& app) {
  std::vector<CommandWords> commands;
  collect(app, "seaprop", commands);
  std::ostringstream out;
  out << "# bash completion for seaprop, printed by `seaprop completion bash` (seaprop " << engine_version_text()
      << ")\n# from its registered commands. Installed as /usr/share/bash-completion/completions/seaprop;\n"
      << "# by hand: source <(seaprop completion bash)\n"
      << "_seaprop() {\n";
  write_table(out, "commands", commands, [](const CommandWords& c) { return joined(c.subcommands); });
  write_table(out, "options", commands, [](const CommandWords& c) { return joined(c.options); });
  write_table(out, "valued", commands, [](const CommandWords& c) { return joined(c.valued_options); });
  write_table(out, "positionals", commands,
              [](const CommandWords& c) { return std::string(c.takes_positionals ? "1" : ""); });
  out << kCompletionLogic;
  return out.str();
}

}  // namespace seaprop::cli
