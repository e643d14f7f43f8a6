// seaprop compare: summaries of runs side by side, or a study's table with
// its verification block. One row per summary field, one column per run
// (cli/metric_table_view.h); the default fields, --fields or --all.
#if defined(SEAPROP_WITH_CLIENT)
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/run_tables.h"

namespace seaprop::cli {
namespace {

struct CompareArgs {
  RemoteOptions remote;
  std::vector<std::int64_t> run_ids;
  std::int64_t study_id = 0;
  FieldChoice fields;
};

// The table of the chosen fields; false after reporting a pattern that
// matches nothing.
bool print_table(const MetricTableText& table, const FieldChoice& fields) {
  const auto chosen = choose_metrics(table.metric_names, fields);
  if (!chosen.is_ok()) {
    std::cerr << "seaprop compare: " << chosen.status().message() << "\n";
    set_exit_code(kExitUsage);
    return false;
  }
  std::cout << render_metric_table(table, *chosen, output_width());
  if (chosen->empty() && !table.metric_names.empty())
    std::cout << "(none of the default fields is in these summaries: --all shows every field)\n";
  return true;
}

void compare_study(client::SeapropClient& client, const CompareArgs& args) {
  v1::GetStudyResponse study;
  if (auto s = client.get_study(args.study_id, &study); !s.ok()) return report_failure("compare", s);
  if (args.remote.json) return void(std::cout << to_json(study) << "\n");
  const auto& s = study.study();
  std::cout << "study " << s.id() << (s.name().empty() ? "" : " '" + s.name() + "'") << ": "
            << (s.field_path().empty() ? "models" : s.field_path()) << " of "
            << (study.runs().empty() ? "case #" + std::to_string(s.case_id()) : case_label(study.runs(0))) << ", "
            << study.runs_size() << " runs\n\n";
  if (print_table(study_table_text(study), args.fields)) std::cout << render_verification(study, output_width());
}

void compare_runs(client::SeapropClient& client, const CompareArgs& args) {
  v1::CompareRunsRequest request;
  for (auto id : args.run_ids) request.add_run_ids(id);
  v1::CompareRunsResponse response;
  if (auto s = client.compare_runs(request, &response); !s.ok()) return report_failure("compare", s);
  if (args.remote.json) return void(std::cout << to_json(response) << "\n");
  print_table(compare_table_text(response), args.fields);
}

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* compare = app.add_subcommand("compare", "summaries of runs side by side (or a study's table with --study)");
  compare->add_option("runs", args->run_ids, "run ids");
  compare->add_option("--study", args->study_id, "study id: its table of swept value vs summary");
  auto* fields = compare
                     ->add_option("--fields", args->fields.patterns,
                                  "fields to show, comma-separated: globs such as 'channels.*.mean' or substrings "
                                  "such as heave (default: mean and first harmonic of thrust, torque, KT, KQ, "
                                  "power, speed and the propulsive factors)")
                     ->delimiter(',');
  compare->add_flag("--all", args->fields.all, "every numeric field of the summaries")->excludes(fields);
  add_remote_options(*compare, args->remote);
  set_examples(*compare,
               {"seaprop compare 17 18", "seaprop compare --study 3 --fields 'channels.*.mean,propulsive_factors.*'",
                "seaprop compare --study 3 --json"});
  compare->callback([args] {
    if (args->study_id == 0 && args->run_ids.empty()) {
      std::cerr << "seaprop compare: give run ids or --study\n";
      return set_exit_code(kExitUsage);
    }
    auto client = connect(args->remote);
    if (!client) return;
    if (args->study_id != 0) return compare_study(*client, *args);
    compare_runs(*client, *args);
  });
}

const bool registered = CommandRegistry::add("compare", add_compare_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
