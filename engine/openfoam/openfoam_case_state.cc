#include "engine/openfoam/openfoam_case_state.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace seaprop {
namespace {

namespace fs = std::filesystem;

// A directory name OpenFOAM writes for a time ("0.25", "1e-05"), as a number.
std::optional<double> time_of(const std::string& name) {
  if (name.empty() || name.find_first_not_of("0123456789.eE+-") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  const double t = std::strtod(name.c_str(), &end);
  if (end != name.c_str() + name.size()) return std::nullopt;
  return t;
}

// Time directories after 0 of one directory, by name.
std::vector<WrittenTime> written_times(const fs::path& directory) {
  std::vector<WrittenTime> times;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    if (!entry.is_directory(ec)) continue;
    const std::string name = entry.path().filename().string();
    if (auto t = time_of(name); t && *t > 0) times.push_back({name, *t});
  }
  return times;
}

// Runs tar with `arguments` in `directory`, its stdin from `input` (when
// set) and its stdout into `output` (when set), through temporary files
// beside the case (an archive is a few MB: no pipe juggling).
Status run_tar(const fs::path& directory, const std::vector<std::string>& arguments, const std::string* input,
               std::string* output) {
  const fs::path in_file = directory.string() + ".checkpoint-in.tar.gz";
  const fs::path out_file = directory.string() + ".checkpoint-out.tar.gz";
  if (input) {
    std::ofstream(in_file, std::ios::binary | std::ios::trunc) << *input;
  }
  std::vector<std::string> argv = {"tar"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const std::string dir = directory.string(), in_path = in_file.string(), out_path = out_file.string();
  const pid_t pid = ::fork();
  if (pid < 0) return Status::unavailable("checkpoint: fork failed for tar");
  if (pid == 0) {  // only async-signal-safe calls until exec
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int in = input ? ::open(in_path.c_str(), O_RDONLY) : ::open("/dev/null", O_RDONLY);
    const int out = output ? ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600) : ::open("/dev/null", O_WRONLY);
    if (in < 0 || out < 0) ::_exit(126);
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::execvp("tar", args.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::error_code ec;
  if (input) fs::remove(in_file, ec);
  if (output) {
    std::ifstream in(out_file, std::ios::binary);
    output->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    fs::remove(out_file, ec);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Status::unavailable("checkpoint: tar " + argv[1] + " in " + dir + " failed (exit " +
                               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  return Status::ok();
}

}  // namespace

std::optional<WrittenTime> latest_written_time(const fs::path& case_directory, int ranks) {
  // Decomposed: a time every processor has (they write together, but one
  // may be caught half-way).
  std::vector<WrittenTime> candidates = written_times(ranks > 1 ? case_directory / "processor0" : case_directory);
  std::optional<WrittenTime> latest;
  for (const auto& t : candidates) {
    bool everywhere = true;
    for (int p = 1; p < ranks && everywhere; ++p)
      everywhere = fs::is_directory(case_directory / ("processor" + std::to_string(p)) / t.name);
    if (everywhere && (!latest || t.time_s > latest->time_s)) latest = t;
  }
  return latest;
}

Result<std::string> pack_case_state(const fs::path& case_directory, const WrittenTime& time, int ranks) {
  std::vector<std::string> arguments = {"-czf", "-", "constant"};
  if (ranks > 1) {
    for (int p = 0; p < ranks; ++p) {
      const std::string processor = "processor" + std::to_string(p);
      arguments.push_back(processor + "/constant");
      arguments.push_back(processor + "/" + time.name);
    }
  } else {
    arguments.push_back(time.name);
  }
  if (fs::is_directory(case_directory / "postProcessing")) arguments.push_back("postProcessing");
  std::string archive;
  RETURN_IF_ERROR(run_tar(case_directory, arguments, nullptr, &archive));
  return archive;
}

Status unpack_case_state(const fs::path& case_directory, const std::string& archive) {
  return run_tar(case_directory, {"-xzf", "-"}, &archive, nullptr);
}

}  // namespace seaprop
