// seaprop compare: summaries of runs side by side, or a study's table with
// its verification block.
#if defined(SEAPROP_WITH_CLIENT)
#include <cstdio>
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
};

std::string cell(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// The verification block of a study over a discretisation parameter
// (server/service/study_verification.h): one line per key output.
void print_study_verification(const v1::GetStudyResponse& study) {
  if (study.verification().empty()) return;
  std::cout << "\nverification (thesis Eqs. 51-56; three finest runs, fine/medium/coarse)\n"
            << "metric\tfine\tmedium\tcoarse\tr\tR\ttype\tp\textrapolated\tGCI_fine\tU_range(Eq.56)\n";
  for (const auto& v : study.verification()) {
    std::cout << v.metric() << "\t" << cell(v.fine()) << "\t" << cell(v.medium()) << "\t" << cell(v.coarse()) << "\t"
              << cell(v.refinement_ratio()) << "\t" << cell(v.convergence_ratio()) << "\t"
              << (v.convergence_type().empty() ? "-" : v.convergence_type()) << "\t"
              << (v.has_observed_order() ? cell(v.observed_order()) : "-") << "\t"
              << (v.has_extrapolated() ? cell(v.extrapolated()) : "-") << "\t"
              << (v.has_gci_fine() ? cell(100 * v.gci_fine()) + " %" : "-") << "\t" << cell(v.range_uncertainty());
    if (!v.note().empty()) std::cout << "\t(" << v.note() << ")";
    std::cout << "\n";
  }
}

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* compare = app.add_subcommand("compare", "summaries of runs side by side (or a study's table with --study)");
  compare->add_option("runs", args->run_ids, "run ids");
  compare->add_option("--study", args->study_id, "study id: its table of swept value vs summary");
  add_remote_options(*compare, args->remote);
  set_examples(*compare, {"seaprop compare 17 18",
                          "seaprop compare --study 3 --json"});
  compare->callback([args] {
    auto client = connect(args->remote);
    if (!client) return;
    if (args->study_id != 0) {
      v1::GetStudyResponse study;
      if (auto s = client->get_study(args->study_id, &study); !s.ok()) return report_failure("compare", s);
      if (args->remote.json) return void(std::cout << to_json(study) << "\n");
      std::cerr << "study " << study.study().id() << " " << study.study().field_path() << "\n";
      print_metric_table(study.table());
      return print_study_verification(study);
    }
    if (args->run_ids.empty()) {
      std::cerr << "seaprop compare: give run ids or --study\n";
      return set_exit_code(kExitUsage);
    }
    v1::CompareRunsRequest request;
    for (auto id : args->run_ids) request.add_run_ids(id);
    v1::CompareRunsResponse response;
    if (auto s = client->compare_runs(request, &response); !s.ok()) return report_failure("compare", s);
    if (args->remote.json) return void(std::cout << to_json(response) << "\n");
    print_metric_table(response.table());
  });
}

const bool registered = CommandRegistry::add("compare", add_compare_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
