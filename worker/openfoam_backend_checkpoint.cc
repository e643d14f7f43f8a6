// OpenFoamBackend's checkpoints: the solver's written times as archives
// (worker/openfoam_backend.h).
#include <spdlog/spdlog.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "worker/openfoam_backend.h"

namespace seaprop::worker {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "seaprop-openfoam-checkpoint v1\n";

// Two written times closer than this are the same time.
double time_tolerance(double time_s) { return 1e-9 * std::max(1.0, std::abs(time_s)); }

struct BlobHeader {
  std::string time_name;
  std::int64_t step = 0;
  int ranks = 0;
  long long cells = 0;
  std::string archive_file;  // "" = the archive follows the header
};

std::string header_text(const BlobHeader& h) {
  std::string text(kMagic);
  text += "time " + h.time_name + "\nstep " + std::to_string(h.step) + "\nranks " + std::to_string(h.ranks) +
          "\ncells " + std::to_string(h.cells) + "\nfile " + h.archive_file + "\n\n";
  return text;
}

// The header, and in *archive_at where the inline archive starts.
Result<BlobHeader> parse_header(std::string_view blob, std::size_t* archive_at) {
  if (blob.substr(0, kMagic.size()) != kMagic) return Status::failed_precondition("checkpoint: not an openfoam checkpoint");
  const std::size_t end = blob.find("\n\n", kMagic.size());
  if (end == std::string_view::npos) return Status::failed_precondition("checkpoint: truncated header");
  std::istringstream in(std::string(blob.substr(kMagic.size(), end - kMagic.size())));
  BlobHeader h;
  for (std::string key; in >> key;) {
    if (key == "time") in >> h.time_name;
    else if (key == "step") in >> h.step;
    else if (key == "ranks") in >> h.ranks;
    else if (key == "cells") in >> h.cells;
    else if (key == "file") std::getline(in >> std::ws, h.archive_file);
  }
  *archive_at = end + 2;
  if (h.time_name.empty() || h.step <= 0) return Status::failed_precondition("checkpoint: header without time or step");
  return h;
}

}  // namespace

std::string OpenFoamBackend::checkpoint() const {
  std::optional<WrittenTime> time;
  std::int64_t step = 0;
  {
    std::lock_guard lock(mutex_);
    time = latest_written_time(directory_, plan_.ranks);
    if (!time || time->name == checkpointed_time_) return "";
    // Complete once the solver is past it (it writes a time before solving
    // the next step) or ended without failing (a writeNow stop).
    const bool ended_cleanly =
        solver_ended_ && result_->is_ok() && (*result_)->outcome != OpenFoamOutcome::kFailed;
    const double tolerance = time_tolerance(time->time_s);
    const bool past = final_rows_.rows() > 0 && final_rows_.times_s.back() > time->time_s + tolerance;
    if (!past && !ended_cleanly) return "";
    while (step < static_cast<std::int64_t>(final_rows_.rows()) && final_rows_.times_s[step] <= time->time_s + tolerance)
      ++step;
    // Only samples the worker has been given (the server refuses a checkpoint beyond its samples).
    if (step == 0 || step > static_cast<std::int64_t>(handed_out_)) return "";
  }
  auto archive = pack_case_state(directory_, *time, plan_.ranks);
  if (!archive.is_ok()) {
    spdlog::warn("event=checkpoint_failed dir={} error=\"{}\"", directory_.string(), archive.status().message());
    return "";
  }
  auto blob = checkpoint_blob(*time, step, std::move(*archive));
  if (!blob.is_ok()) {
    if (!warned_too_large_)
      spdlog::warn("event=no_checkpoint dir={} reason=\"{}\"", directory_.string(), blob.status().message());
    warned_too_large_ = true;
    return "";
  }
  checkpointed_time_ = time->name;
  checkpointed_step_ = step;
  spdlog::info("event=openfoam_checkpoint dir={} time={} step={} bytes={}", directory_.string(), time->name, step,
               blob->size());
  return std::move(*blob);
}

std::int64_t OpenFoamBackend::checkpoint_step() const { return checkpointed_step_; }

Result<std::string> OpenFoamBackend::checkpoint_blob(const WrittenTime& time, std::int64_t step,
                                                     std::string archive) const {
  BlobHeader header{time.name, step, plan_.ranks, plan_.cell_count(), ""};
  if (static_cast<std::int64_t>(archive.size()) <= settings_.checkpoint_max_bytes) return header_text(header) + archive;
  if (settings_.checkpoint_directory.empty())
    return Status::resource_exhausted("the case's state is " + std::to_string(archive.size()) +
                                      " bytes, over openfoam_checkpoint_max_bytes " +
                                      std::to_string(settings_.checkpoint_max_bytes) +
                                      ", and no openfoam_checkpoint_dir is set: a run taken over by another worker "
                                      "starts again from step 0");
  const fs::path file = settings_.checkpoint_directory /
                        (directory_.filename().string() + "-t" + time.name + ".tar.gz");
  const fs::path partial = file.string() + ".partial";
  std::error_code ec;
  fs::create_directories(settings_.checkpoint_directory, ec);
  std::ofstream(partial, std::ios::binary | std::ios::trunc) << archive;
  fs::rename(partial, file, ec);  // whole or not at all for a worker reading it
  if (ec) return Status::unavailable("openfoam_checkpoint_dir: cannot write " + file.string() + ": " + ec.message());
  header.archive_file = fs::absolute(file).string();
  return header_text(header);
}

Status OpenFoamBackend::restore(std::string_view blob) {
  std::size_t archive_at = 0;
  ASSIGN_OR_RETURN(const BlobHeader header, parse_header(blob, &archive_at));
  if (header.ranks != plan_.ranks || header.cells != plan_.cell_count())
    return Status::failed_precondition("checkpoint: of a case with " + std::to_string(header.cells) + " cells on " +
                                       std::to_string(header.ranks) + " ranks, this one has " +
                                       std::to_string(plan_.cell_count()) + " on " + std::to_string(plan_.ranks));
  std::string archive(blob.substr(archive_at));
  if (!header.archive_file.empty()) {
    std::ifstream in(header.archive_file, std::ios::binary);
    if (!in)
      return Status::not_found("checkpoint: " + header.archive_file +
                               " is not readable here (openfoam_checkpoint_dir must be shared by the workers)");
    archive.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  RETURN_IF_ERROR(unpack_case_state(directory_, archive));
  ASSIGN_OR_RETURN(const auto written, [&]() -> Result<WrittenTime> {
    auto t = latest_written_time(directory_, plan_.ranks);
    if (!t || t->name != header.time_name)
      return Status::failed_precondition("checkpoint: the archive does not hold time " + header.time_name);
    return *t;
  }());
  RETURN_IF_ERROR(take_restored_rows(written.time_s, header.step));
  // The plugin's files a solver begun at this time (or later) wrote belong
  // to an attempt whose steps from here on are recomputed now.
  for (bool tank : {false, true})
    for (const auto& file : plugin_output_files(directory_, tank))
      if (std::strtod(file.parent_path().filename().c_str(), nullptr) >= written.time_s - time_tolerance(written.time_s))
        fs::remove_all(file.parent_path());
  restart_time_s_ = written.time_s;
  restart_step_ = header.step;
  return Status::ok();
}

Status OpenFoamBackend::take_restored_rows(double time_s, std::int64_t step) {
  auto reader = plugin_output_reader(plan_);
  for (const auto& file : plugin_output_files(directory_, plan_)) {
    std::ifstream in(file, std::ios::binary);
    RETURN_IF_ERROR(reader->add_text(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())));
  }
  const Series& rows = reader->series();
  std::size_t count = 0;
  while (count < rows.rows() && rows.times_s[count] <= time_s + time_tolerance(time_s)) ++count;
  if (static_cast<std::int64_t>(count) != step)
    return Status::failed_precondition("checkpoint: the plugin's files hold " + std::to_string(count) +
                                       " steps up to t = " + std::to_string(time_s) + " s, the checkpoint says " +
                                       std::to_string(step));
  std::lock_guard lock(mutex_);
  final_rows_.times_s.assign(rows.times_s.begin(), rows.times_s.begin() + count);
  final_rows_.values.assign(rows.values.begin(), rows.values.begin() + count * channels_.size());
  handed_out_ = count;
  return Status::ok();
}

}  // namespace seaprop::worker
