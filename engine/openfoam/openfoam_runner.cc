#include "engine/openfoam/openfoam_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <thread>

#include "engine/openfoam/disk_output.h"
#include "engine/openfoam/number_text.h"
#include "engine/openfoam/openfoam_dictionaries.h"

extern char** environ;

namespace seaprop {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollInterval = std::chrono::milliseconds(200);
constexpr auto kProgressInterval = std::chrono::seconds(1);
// A stop request: the solver's own write-and-stop first, then signals.
constexpr auto kWriteNowGrace = std::chrono::seconds(60);
constexpr auto kTerminateGrace = std::chrono::seconds(10);
constexpr const char* kDefaultProjectDir = "/usr/share/openfoam";
constexpr const char* kInstalledPluginPath = "/usr/lib/seaprop/libseapropActuatorDiskPropeller.so";

// The full path of `program` on PATH ("" when absent).
std::string find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string candidate = dirs.substr(start, end - start) + "/" + program;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

struct Child {
  pid_t pid = -1;  // also its process group
};

// Starts argv[0] (a full path) in `directory` in a new process group, its
// stdout and stderr to `log`, with WM_PROJECT_DIR set when absent.
Result<Child> spawn(const std::vector<std::string>& argv, const std::filesystem::path& directory,
                    const std::filesystem::path& log) {
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
  if (std::getenv("WM_PROJECT_DIR") == nullptr) env_strings.push_back(std::string("WM_PROJECT_DIR=") + kDefaultProjectDir);
  std::vector<char*> args, envp;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string dir = directory.string(), log_path = log.string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return Status::internal("fork failed for " + argv[0]);
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::setpgid(0, 0);
    // Should seaprop die without stopping it (SIGKILL, a SIGPIPE), the tool
    // gets SIGTERM: nothing is left running. (Sent when the forking thread
    // ends: the runner forks from the thread that waits for the child.)
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // it died before prctl
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(dir.c_str()) != 0) ::_exit(127);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execve(args[0], args.data(), envp.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: no race with a signal sent right after
  return Child{pid};
}

// Reads what a growing file gained since the last call.
class FileTail {
 public:
  explicit FileTail(std::filesystem::path path) : path_(std::move(path)) {}
  std::string read_new() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return "";
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size <= offset_) return "";
    in.seekg(offset_);
    std::string text(static_cast<std::size_t>(size - offset_), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    offset_ += static_cast<std::streamoff>(text.size());
    return text;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::streamoff offset_ = 0;
};

// The last "Courant Number mean: a max: b" of a log chunk (negative when none).
double last_max_courant(const std::string& text) {
  const std::size_t at = text.rfind("Courant Number mean:");
  if (at == std::string::npos) return -1;
  const std::size_t max_at = text.find("max:", at);
  if (max_at == std::string::npos) return -1;
  return std::strtod(text.c_str() + max_at + 4, nullptr);
}

bool mentions_floating_point_exception(const std::string& text) {
  // Not "sigFpe" alone, nor every "Floating point exception": the banners say
  // "sigFpe : Enabling floating point exception trapping" (parallel) and
  // "trapFpe: Floating point exception trapping enabled" (serial).
  if (text.find("sigFpe::sigHandler") != std::string::npos) return true;
  const std::string phrase = "Floating point exception";
  for (std::size_t at = text.find(phrase); at != std::string::npos; at = text.find(phrase, at + 1))
    if (text.compare(at + phrase.size(), 9, " trapping") != 0) return true;
  return false;
}

// controlDict's stopAt set to writeNow: the solver, re-reading it at run
// time, writes the current time and ends cleanly.
void request_write_now(const std::filesystem::path& directory) {
  const auto path = directory / "system" / "controlDict";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("stopAt ");
  if (at == std::string::npos) return;
  const std::size_t end = text.find(';', at);
  text.replace(at, end - at, "stopAt          writeNow");
  std::ofstream(path, std::ios::trunc) << text;
}

// Waits up to `grace` for the child; true when it exited (status in *wait_status).
bool wait_for(const Child& child, Clock::duration grace, int* wait_status) {
  const auto deadline = Clock::now() + grace;
  do {
    if (::waitpid(child.pid, wait_status, WNOHANG) == child.pid) return true;
    std::this_thread::sleep_for(kPollInterval);
  } while (Clock::now() < deadline);
  return false;
}

// Ends the child's process group: SIGTERM, then SIGKILL after the grace.
void terminate_group(const Child& child) {
  int status = 0;
  ::killpg(child.pid, SIGTERM);
  if (!wait_for(child, kTerminateGrace, &status)) {
    ::killpg(child.pid, SIGKILL);
    ::waitpid(child.pid, &status, 0);
  }
}

std::string exit_description(int wait_status) {
  if (WIFEXITED(wait_status)) return "exited with code " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) return "was killed by signal " + std::to_string(WTERMSIG(wait_status));
  return "ended abnormally";
}

// A tool that runs to completion before the solver (blockMesh, decomposePar).
Status run_tool(const std::vector<std::string>& argv, const std::filesystem::path& directory, const std::string& log_name,
                const std::function<bool()>& stop_requested) {
  ASSIGN_OR_RETURN(Child child, spawn(argv, directory, directory / log_name));
  int status = 0;
  while (::waitpid(child.pid, &status, WNOHANG) != child.pid) {
    if (stop_requested()) {
      terminate_group(child);
      return Status::aborted("stopped during " + log_name);
    }
    std::this_thread::sleep_for(kPollInterval);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return Status::ok();
  return Status::internal(std::filesystem::path(argv[0]).filename().string() + " " + exit_description(status) + "; " +
                          (directory / log_name).string() + " ends:\n" + last_lines(directory / log_name, kFailureLogLines));
}

std::vector<std::string> solver_command(const OpenFoamCasePlan& plan, const std::vector<std::string>& mpirun_arguments) {
  const std::string solver = find_program(openfoam_solver(plan));
  if (plan.ranks == 1) return {solver};
  std::vector<std::string> argv = {find_program("mpirun"), "-np", std::to_string(plan.ranks)};
  if (::geteuid() == 0) argv.push_back("--allow-run-as-root");
  argv.insert(argv.end(), mpirun_arguments.begin(), mpirun_arguments.end());
  argv.insert(argv.end(), {solver, "-parallel"});
  return argv;
}

}  // namespace

std::string default_openfoam_plugin_path() {
  // Absolute: the solver loads it from the case directory.
  if (const char* env = std::getenv("SEAPROP_OPENFOAM_PLUGIN"); env != nullptr && *env != '\0')
    return std::filesystem::absolute(env).lexically_normal().string();
#ifdef SEAPROP_BUILT_OPENFOAM_PLUGIN
  // Non-throwing: an installed copy of this build run by another user (the
  // Debian package's seaprop) may not even see into the build tree; it then
  // looks where the plugin is installed.
  std::error_code unreadable;
  if (std::filesystem::exists(SEAPROP_BUILT_OPENFOAM_PLUGIN, unreadable)) return SEAPROP_BUILT_OPENFOAM_PLUGIN;
#endif
  return kInstalledPluginPath;
}

namespace {

// Unavailable naming what is missing: `programs` (and decomposePar and
// mpirun when ranks > 1) on PATH, the plugin file.
Status check_programs_and_plugin(std::vector<std::string> programs, int ranks, const std::string& plugin_path) {
  if (ranks > 1) programs.insert(programs.end(), {"decomposePar", "mpirun"});
  std::vector<std::string> missing;
  for (const auto& program : programs)
    if (find_program(program).empty() && std::find(missing.begin(), missing.end(), program) == missing.end())
      missing.push_back(program == "mpirun" ? "mpirun (openmpi-bin)" : program);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    return Status::unavailable("OpenFOAM is not installed: " + list +
                               " not found on PATH (install it with deploy/install-openfoam.sh, Debian packages "
                               "openfoam and libopenfoam)");
  }
  std::error_code ec;
  if (plugin_path.empty() || !std::filesystem::is_regular_file(plugin_path, ec))
    return Status::unavailable("the actuatorDiskPropeller plugin is not built: " +
                               (plugin_path.empty() ? std::string("no path") : plugin_path) +
                               " does not exist (build it with scripts/test.sh or cmake -S openfoam; or set "
                               "SEAPROP_OPENFOAM_PLUGIN to its .so)");
  return Status::ok();
}

}  // namespace

Status check_openfoam_installation(const OpenFoamCasePlan& plan) {
  std::vector<std::string> programs = preparation_tools(plan);
  programs.push_back(openfoam_solver(plan));
  return check_programs_and_plugin(programs, plan.ranks, plan.plugin_path);
}

Status check_openfoam_backend(int max_ranks, const std::string& plugin_path) {
  return check_programs_and_plugin({"blockMesh", "setFields", "pimpleFoam", "interFoam"}, max_ranks, plugin_path);
}

OpenFoamRunner::OpenFoamRunner(std::filesystem::path case_directory, const OpenFoamCasePlan& plan)
    : directory_(std::move(case_directory)), plan_(plan) {}

std::vector<std::string> preparation_tools(const OpenFoamCasePlan& plan) {
  if (plan.domain == OpenFoamDomainKind::kPropellerOpenWater) return {"blockMesh"};
  return {"blockMesh", "setFields"};
}

std::unique_ptr<PluginOutputReader> plugin_output_reader(const OpenFoamCasePlan& plan) {
  if (plan.domain == OpenFoamDomainKind::kWaveTank) return std::make_unique<WaveGaugeReader>(plan.wave_tank.gauge_x_m);
  return std::make_unique<DiskOutputReader>(plan.ship_speed_mps);
}

std::vector<std::filesystem::path> plugin_output_files(const std::filesystem::path& case_directory,
                                                       const OpenFoamCasePlan& plan) {
  return plugin_output_files(case_directory, plan.domain == OpenFoamDomainKind::kWaveTank);
}

std::vector<std::filesystem::path> plugin_output_files(const std::filesystem::path& case_directory, bool tank) {
  const char* object = tank ? "waveGauges" : "propeller";
  const char* file_name = tank ? "waveGauges.dat" : "actuatorDiskPropeller.dat";
  std::vector<std::pair<double, std::filesystem::path>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(case_directory / "postProcessing" / object, ec)) {
    const auto file = entry.path() / file_name;
    if (std::filesystem::exists(file, ec)) found.emplace_back(std::strtod(entry.path().filename().c_str(), nullptr), file);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> files;
  for (auto& f : found) files.push_back(f.second);
  return files;
}

std::string last_lines(const std::filesystem::path& file, int lines) {
  std::ifstream in(file);
  std::deque<std::string> kept;
  for (std::string line; std::getline(in, line);) {
    kept.push_back(line);
    if (static_cast<int>(kept.size()) > lines) kept.pop_front();
  }
  std::string text;
  for (const auto& line : kept) text += "  " + line + "\n";
  return text;
}

Result<OpenFoamRunResult> OpenFoamRunner::run(const std::function<void(const OpenFoamProgress&)>& on_progress,
                                              const std::function<bool()>& stop_requested) {
  OpenFoamRunResult result;
  auto stopped_or = [&](Status status) -> Result<OpenFoamRunResult> {
    if (status.code() == StatusCode::kAborted) {
      result.outcome = OpenFoamOutcome::kStopped;
      return result;
    }
    result.outcome = OpenFoamOutcome::kFailed;
    result.failure = status.message();
    return result;
  };
  if (restart_time_s_) return run_solver(on_progress, stop_requested);  // meshed and decomposed already
  for (const auto& tool : preparation_tools(plan_)) {
    on_progress({tool, 0, plan_.end_time_s});
    if (Status s = run_tool({find_program(tool)}, directory_, "log." + tool, stop_requested); !s.is_ok())
      return stopped_or(s);
  }
  if (plan_.ranks > 1) {
    on_progress({"decomposePar", 0, plan_.end_time_s});
    if (Status s = run_tool({find_program("decomposePar"), "-force"}, directory_, "log.decomposePar", stop_requested);
        !s.is_ok())
      return stopped_or(s);
  }
  return run_solver(on_progress, stop_requested);
}

bool OpenFoamRunner::written_by_this_solver(const std::filesystem::path& file) const {
  if (!restart_time_s_) return true;
  // A restarted solver's file is postProcessing/<object>/<restart time>/...
  const double start = std::strtod(file.parent_path().filename().c_str(), nullptr);
  return start >= *restart_time_s_ - 1e-9 * std::max(1.0, std::abs(*restart_time_s_));
}

void OpenFoamRunner::update_progress(OpenFoamProgress& progress, const Series& series, double wall_s) const {
  progress.steps = static_cast<std::int64_t>(series.rows());
  progress.time_s = series.rows() > 0 ? series.times_s.back() : 0.0;
  progress.seconds_per_step = progress.steps > 0 ? wall_s / progress.steps : 0.0;
  // By solver time: interFoam's adjustable step makes a step count a poor guide.
  progress.eta_s = progress.time_s > 0 ? std::max(0.0, plan_.end_time_s - progress.time_s) * wall_s / progress.time_s : 0.0;
}

Status OpenFoamRunner::read_wave_gauges(const std::vector<double>& gauge_x_m, Series& gauges) const {
  WaveGaugeReader reader(gauge_x_m);
  for (const auto& file : plugin_output_files(directory_, /*tank=*/true)) {
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    RETURN_IF_ERROR(reader.add_text(text));
  }
  gauges = reader.series();
  return Status::ok();
}

Result<OpenFoamRunResult> OpenFoamRunner::run_solver(const std::function<void(const OpenFoamProgress&)>& on_progress,
                                                     const std::function<bool()>& stop_requested) {
  const std::string solver = openfoam_solver(plan_);
  const auto log = directory_ / ("log." + solver);
  ASSIGN_OR_RETURN(Child child, spawn(solver_command(plan_, mpirun_arguments_), directory_, log));
  const std::unique_ptr<PluginOutputReader> reader = plugin_output_reader(plan_);
  FileTail log_tail(log);
  std::optional<FileTail> plugin_tail;  // the plugin's file appears with the first solved step
  OpenFoamProgress progress{solver, 0, plan_.end_time_s};
  const auto started = Clock::now();
  auto last_progress = started, stop_sent_at = started;
  bool stop_sent = false, reaped = false, fpe = false;
  int wait_status = 0;
  std::string failure;
  std::size_t rows_reported = 0;
  auto read_new_rows = [&] {
    if (!plugin_tail)
      if (auto files = plugin_output_files(directory_, plan_); !files.empty() && written_by_this_solver(files.back()))
        plugin_tail.emplace(files.back());
    if (!plugin_tail) return Status::ok();
    Status read = reader->add_text(plugin_tail->read_new());
    if (on_rows_ && reader->series().rows() != rows_reported) {
      rows_reported = reader->series().rows();
      on_rows_(reader->series());
    }
    return read;
  };
  for (;;) {
    reaped = ::waitpid(child.pid, &wait_status, WNOHANG) == child.pid;
    if (Status s = read_new_rows(); !s.is_ok()) failure = s.message();
    const std::string log_text = log_tail.read_new();
    fpe = fpe || mentions_floating_point_exception(log_text);
    if (const double co = last_max_courant(log_text); co >= 0) progress.max_courant = co;
    if (failure.empty() && progress.max_courant > kCourantBlowUp * plan_.max_courant)
      failure = "the solution diverged: Courant number " + number_text(progress.max_courant) + " (bound " +
                number_text(plan_.max_courant) + ", blow-up above " + number_text(kCourantBlowUp) + " times it)";
    if (reaped) break;
    if (!failure.empty() || (stop_sent && Clock::now() - stop_sent_at > kWriteNowGrace)) {
      terminate_group(child);
      break;
    }
    if (!stop_sent && stop_requested()) {
      request_write_now(directory_);
      stop_sent = true;
      stop_sent_at = Clock::now();
    }
    if (const auto now = Clock::now(); now - last_progress >= kProgressInterval) {
      update_progress(progress, reader->series(), std::chrono::duration<double>(now - started).count());
      on_progress(progress);
      last_progress = now;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
  if (Status s = read_new_rows(); !s.is_ok() && failure.empty()) failure = s.message();

  OpenFoamRunResult result;
  result.series = reader->series();
  if (on_rows_) on_rows_(result.series);
  if (plan_.domain == OpenFoamDomainKind::kPropellerBelowWaves) {
    if (Status s = read_wave_gauges(plan_.below_waves.gauge_x_m, result.wave_gauges); !s.is_ok() && failure.empty())
      failure = s.message();
  }
  result.solver_steps = static_cast<std::int64_t>(result.series.rows());
  result.solver_wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  if (failure.empty() && stop_sent) {
    result.outcome = OpenFoamOutcome::kStopped;
    return result;
  }
  if (failure.empty() && !(reaped && WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0)) {
    failure = solver + " " + exit_description(wait_status) + (fpe ? " (floating-point exception: the solution diverged)" : "");
    result.may_pass_on_retry = reaped && WIFSIGNALED(wait_status) && WTERMSIG(wait_status) != SIGFPE && !fpe;
  }
  set_failure(result, failure, log);
  return result;
}

void OpenFoamRunner::set_failure(OpenFoamRunResult& result, std::string failure, const std::filesystem::path& log) const {
  const double reached = result.series.rows() > 0 ? result.series.times_s.back() : 0.0;
  if (failure.empty() && reached < plan_.end_time_s - 0.5 * plan_.time_step_s)
    failure = openfoam_solver(plan_) + std::string(" ended at t = ") + number_text(reached) +
              " s, before the end time " + number_text(plan_.end_time_s) + " s";
  if (failure.empty()) return;
  result.outcome = OpenFoamOutcome::kFailed;
  result.failure = failure + " at t = " + number_text(reached) + " s; " + log.string() + " ends:\n" +
                   last_lines(log, kFailureLogLines);
}

}  // namespace seaprop
