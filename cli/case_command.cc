// seaprop case create|update|show|list: case definitions on the server.
#if defined(SEAPROP_WITH_CLIENT)
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "engine/case/case_loader.h"
#include "engine/common/file_reader.h"

namespace seaprop::cli {
namespace {

struct CaseArgs {
  RemoteOptions remote;
  std::string file, which;
  std::int64_t revision = 0;
  std::string format = "yaml";
  std::string prefix;
  int limit = 100;
};

void print_case_line(const v1::Case& c) {
  std::cout << c.id() << "\t" << c.name() << "\trevision " << c.latest_revision() << "\t"
            << format_time(c.revised_at()) << "\n";
}

// A hull STL given by a local path (relative to the case file) is uploaded as
// an artifact and the stored case refers to it by its sha256, so that any
// worker can fetch it.
bool upload_hull_geometry(client::SeapropClient& client, const std::string& case_file, v1::CaseSpec* spec) {
  if (!spec->motions().geometry().has_stl()) return true;
  v1::StlHull* stl = spec->mutable_motions()->mutable_geometry()->mutable_stl();
  if (stl->file_case() != v1::StlHull::kPath) return true;
  std::filesystem::path path(stl->path());
  if (path.is_relative()) path = std::filesystem::path(case_file).parent_path() / path;
  const Result<std::string> content = read_file(path.string());
  if (!content.is_ok()) {
    std::cerr << case_file << ": motions.geometry.stl.path: " << content.status().message() << "\n";
    set_exit_code(kExitInvalidCase);
    return false;
  }
  v1::UploadArtifactResponse uploaded;
  if (auto status = client.upload_artifact(*content, "model/stl", &uploaded); !status.ok()) {
    report_failure("artifact upload of " + path.string(), status);
    return false;
  }
  std::cerr << "hull STL " << path.string() << ": artifact " << uploaded.sha256() << " (" << uploaded.size_bytes()
            << " bytes" << (uploaded.already_existed() ? ", already stored" : "") << ")\n";
  stl->set_artifact_sha256(uploaded.sha256());
  return true;
}

void create_or_update(CaseArgs& args, bool update) {
  v1::CaseSpec spec;
  if (!load_and_validate_case(args.file, &spec)) return;
  auto client = connect(args.remote);
  if (!client) return;
  if (!upload_hull_geometry(*client, args.file, &spec)) return;
  v1::Case stored;
  grpc::Status status;
  if (update) {
    const std::int64_t id = resolve_case_id(*client, args.which);
    if (id == 0) return;
    status = client->update_case(id, spec, &stored);
  } else {
    status = client->create_case(spec, &stored);
  }
  if (!status.ok()) return report_failure(update ? "case update" : "case create", status, true);
  if (args.remote.json) std::cout << to_json(stored) << "\n";
  else std::cout << stored.id() << "\t" << stored.name() << "\trevision " << stored.revision() << "\n";
}

void show(CaseArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::GetCaseRequest request;
  const std::int64_t id = resolve_case_id(*client, args.which);
  if (id == 0) return;
  request.set_case_id(id);
  request.set_revision(args.revision);
  v1::Case found;
  if (auto status = client->get_case(request, &found); !status.ok()) return report_failure("case show", status);
  if (args.remote.json) std::cout << to_json(found) << "\n";
  else if (args.format == "json") std::cout << case_to_json(found.spec()) << "\n";
  else {
    std::cerr << "# case " << found.id() << " \"" << found.name() << "\" revision " << found.revision() << " of "
              << found.latest_revision() << "\n";
    std::cout << case_to_yaml(found.spec());
  }
}

void list(CaseArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::ListCasesRequest request;
  request.set_name_prefix(args.prefix);
  request.set_page_size(std::min(args.limit, 100));
  v1::ListCasesResponse all;
  while (all.cases_size() < args.limit) {
    v1::ListCasesResponse page;
    if (auto status = client->list_cases(request, &page); !status.ok()) return report_failure("case list", status);
    for (auto& c : *page.mutable_cases())
      if (all.cases_size() < args.limit) *all.add_cases() = std::move(c);
    if (page.next_page_token().empty()) break;
    request.set_page_token(page.next_page_token());
  }
  if (args.remote.json) return void(std::cout << to_json(all) << "\n");
  for (const auto& c : all.cases()) print_case_line(c);
}

void add_case_command(CLI::App& app) {
  auto args = std::make_shared<CaseArgs>();
  auto* command = app.add_subcommand("case", "create, update, show and list cases on the server");
  command->require_subcommand(1);
  set_examples(*command, {"seaprop case create examples/dtc_waves_case3.yaml", "seaprop case list --prefix dtc"});

  auto* create = command->add_subcommand("create", "store a new case from a YAML/JSON file (validated first)");
  create->add_option("file", args->file, "case file")->required();
  add_remote_options(*create, args->remote);
  set_examples(*create, {"seaprop case create examples/dtc_waves_case3.yaml"});
  create->callback([args] { create_or_update(*args, false); });

  auto* update = command->add_subcommand("update", "store a file as the next revision of a case");
  update->add_option("case", args->which, "case id or name")->required();
  update->add_option("file", args->file, "case file")->required();
  add_remote_options(*update, args->remote);
  set_examples(*update, {"seaprop case update dtc-waves-case3 examples/dtc_waves_case3.yaml"});
  update->callback([args] { create_or_update(*args, true); });

  auto* show_cmd = command->add_subcommand("show", "print a case revision as YAML (or JSON)");
  show_cmd->add_option("case", args->which, "case id or name")->required();
  show_cmd->add_option("--revision", args->revision, "revision (default latest)");
  show_cmd->add_option("--format", args->format, "yaml|json")->check(CLI::IsMember({"yaml", "json"}));
  add_remote_options(*show_cmd, args->remote);
  set_examples(*show_cmd, {"seaprop case show dtc-waves-case3 --revision 1 --format json"});
  show_cmd->callback([args] { show(*args); });

  auto* list_cmd = command->add_subcommand("list", "list cases: id, name, latest revision, last change");
  list_cmd->add_option("--prefix", args->prefix, "only names starting with this");
  list_cmd->add_option("--limit", args->limit, "at most this many");
  add_remote_options(*list_cmd, args->remote);
  set_examples(*list_cmd, {"seaprop case list --prefix dtc --json"});
  list_cmd->callback([args] { list(*args); });
}

const bool registered = CommandRegistry::add("case", add_case_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
