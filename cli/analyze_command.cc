// `seaprop analyze`: the analysis library on a run directory (series.csv +
// summary.json from `seaprop run` or `seaprop series`), and the
// discretisation-uncertainty helper on three values.
//
//   seaprop analyze out/case3 --channels thrust,torque --harmonics 3 --psd
//   seaprop analyze out/case3 --savgol-te --channels thrust      # Te/20 window
//   seaprop analyze --gci 0.1708,0.1743,0.18257 --ratio 1.41421356
//   seaprop analyze 42 --channels thrust --psd --out psd/     # stored run 42 on the server
//
// A numeric argument that is not a directory names a stored run: its series
// and summary come from the server (as `seaprop series` and `seaprop show`
// fetch them) and the output is the same as for a run directory.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#if defined(SEAPROP_WITH_CLIENT)
#include "cli/remote_common.h"
#endif
#include "engine/analysis/harmonic_series.h"
#include "engine/analysis/harmonics.h"
#include "engine/analysis/savitzky_golay.h"
#include "engine/analysis/uniform_resample.h"
#include "engine/analysis/verification.h"
#include "engine/analysis/welch_psd.h"
#include "engine/analysis/zero_crossing.h"
#include "engine/common/constants.h"
#include "engine/common/file_reader.h"
#include "engine/io/series_csv.h"

namespace seaprop::cli {
namespace {

using nlohmann::ordered_json;

struct AnalyzeOptions {
  std::string run_dir;
  std::vector<std::string> channels;
  double omega_radps = 0;  // 0: the encounter frequency from summary.json
  int harmonics = 3;
  double from_s = -1;      // -1: the summary's analysis window
  bool psd = false;
  std::size_t segment = 0;
  std::vector<int> savgol;  // window, order
  bool savgol_te = false;
  std::vector<double> gci;
  double ratio = 0;
  std::string out_dir;  // where PSD and smoothed CSVs go; default the run directory (or "." for a stored run)
#if defined(SEAPROP_WITH_CLIENT)
  RemoteOptions remote;
#endif
};

// A run's samples and summary, from a directory or from the server.
struct LoadedRun {
  Series series;
  ordered_json summary;  // discarded (is_discarded()) when there is none
  std::string files_dir;
};

ordered_json analyze_gci(const AnalyzeOptions& o) {
  auto g = grid_convergence({o.gci[0], o.gci[1], o.gci[2], o.ratio});
  if (!g.is_ok()) return {{"error", g.status().message()}};
  ordered_json j = {{"fine", o.gci[0]}, {"medium", o.gci[1]}, {"coarse", o.gci[2]}, {"refinement_ratio", o.ratio},
                    {"R", g->convergence_ratio}, {"type", convergence_type_name(g->type)},
                    {"range_uncertainty_eq56", g->range_uncertainty}};
  if (g->richardson) {
    const auto& r = *g->richardson;
    j["observed_order"] = r.observed_order;
    j["richardson_error"] = r.richardson_error;
    j["gci21"] = r.gci21;
    j["gci32"] = r.gci32;
    j["asymptotic_ratio_eq54"] = r.asymptotic_ratio;
    j["stern_correction_factor"] = r.correction_factor;
    j["grid_uncertainty"] = r.grid_uncertainty;
  }
  return j;
}

ordered_json analyze_channel(const Series& s, std::size_t c, std::size_t first, double omega, const AnalyzeOptions& o,
                             const std::string& dir) {
  auto values = s.column(c, first);
  std::vector<double> times(s.times_s.begin() + static_cast<std::ptrdiff_t>(first), s.times_s.end());
  // Statistics of the samples as written; the spectral analyses need a
  // constant interval, which an adjustable-step solver (interFoam) lacks.
  const SignalStatistics st = signal_statistics(values);
  ordered_json j = {{"unit", s.channels[c].unit}, {"mean", st.mean}, {"std", st.standard_deviation},
                    {"min", st.min}, {"max", st.max}, {"p2p", st.peak_to_peak}};
  if (!is_uniformly_sampled(times)) {
    UniformRecord uniform = resampled_uniform(times, values);
    times = std::move(uniform.times_s);
    values = std::move(uniform.values);
    j["resampled_uniform_dt_s"] = uniform.dt_s;  // the analyses below are of this linear resampling
  }
  const double dt = times.size() > 1 ? times[1] - times[0] : 0;
  if (omega > 0) {
    auto h = harmonic_series(times, values, omega, o.harmonics);
    if (h.is_ok()) {
      ordered_json list = ordered_json::array();
      for (const auto& k : h->harmonics)
        list.push_back({{"order", k.order}, {"omega_radps", k.omega_radps}, {"amplitude", k.amplitude},
                        {"phase_deg", k.phase_rad * 180 / kPi}});
      j["harmonics"] = {{"fundamental_radps", omega}, {"periods", h->periods}, {"components", list}};
    } else {
      j["harmonics"] = {{"error", h.status().message()}};
    }
  }
  auto zc = zero_crossing_statistics(values, dt);
  if (zc.is_ok()) j["zero_crossing"] = {{"waves", zc->wave_count()}, {"mean_period_s", zc->mean_period_s},
                                        {"H13", zc->significant_height}, {"Hmax", zc->max_height}};
  if (o.psd) {
    WelchOptions w;
    if (o.segment > 0) w.segment_samples = o.segment;
    auto psd = welch_psd(values, dt, w);
    if (psd.is_ok()) {
      std::ofstream out(dir + "/psd_" + s.channels[c].name + ".csv");
      out << "f_Hz,omega_radps,S_per_Hz\n";
      for (std::size_t i = 0; i < psd->frequency_hz.size(); ++i)
        out << psd->frequency_hz[i] << ',' << psd->omega_radps[i] << ',' << psd->density_per_hz[i] << '\n';
      auto peak = spectral_peak(*psd);
      j["psd"] = {{"file", dir + "/psd_" + s.channels[c].name + ".csv"}, {"segments", psd->segments},
                  {"variance", spectral_variance(*psd)}};
      if (peak.is_ok()) j["psd"]["peak_frequency_hz"] = peak->frequency_hz;
    }
  }
  std::optional<std::pair<std::size_t, std::size_t>> sg;
  if (o.savgol.size() == 2) sg = {static_cast<std::size_t>(o.savgol[0]), static_cast<std::size_t>(o.savgol[1])};
  if (o.savgol_te && omega > 0) {
    auto preset = savitzky_golay_preset(kTwoPi / omega, dt);
    if (preset.is_ok()) sg = {preset->window_samples, preset->order};
  }
  if (sg) {
    auto smooth = savitzky_golay_smooth(values, sg->first, sg->second);
    if (smooth.is_ok()) {
      std::ofstream out(dir + "/smoothed_" + s.channels[c].name + ".csv");
      out << "t_s," << s.channels[c].column() << '\n';
      for (std::size_t i = 0; i < smooth->size(); ++i) out << times[i] << ',' << (*smooth)[i] << '\n';
      j["savitzky_golay"] = {{"window", sg->first}, {"order", sg->second}, {"std", signal_statistics(*smooth).standard_deviation}};
    } else {
      j["savitzky_golay"] = {{"error", smooth.status().message()}};
    }
  }
  return j;
}

int load_run_directory(const AnalyzeOptions& o, LoadedRun* run) {
  const Result<std::string> csv = read_file(o.run_dir + "/series.csv");
  if (!csv.is_ok()) {
    std::cerr << "seaprop analyze: " << csv.status().message() << "\n";
    return kExitNotFound;
  }
  auto series = read_series_csv(*csv);
  if (!series.is_ok()) {
    std::cerr << "seaprop analyze: " << series.status().message() << "\n";
    return kExitFailure;
  }
  run->series = std::move(*series);
  // A directory without summary.json is analysed from its series alone.
  const Result<std::string> summary = read_file(o.run_dir + "/summary.json");
  run->summary = ordered_json::parse(summary.is_ok() ? *summary : std::string(), nullptr, false);
  run->files_dir = o.out_dir.empty() ? o.run_dir : o.out_dir;
  return kExitOk;
}

bool names_stored_run(const std::string& arg) {
  return !arg.empty() && arg.find_first_not_of("0123456789") == std::string::npos && !std::filesystem::is_directory(arg);
}

#if defined(SEAPROP_WITH_CLIENT)
// Every stored sample (no decimation) and the summary of run `id`.
int load_stored_run(const AnalyzeOptions& o, LoadedRun* run) {
  auto client = connect(o.remote);
  if (!client) return exit_code();
  v1::GetSeriesRequest request;
  request.set_run_id(std::stoll(o.run_dir));
  v1::GetSeriesResponse response;
  if (auto status = client->get_series_all(request, &response); !status.ok()) {
    report_failure("analyze", status);
    return exit_code();
  }
  for (const auto& c : response.channels()) run->series.channels.push_back({c.name(), c.unit(), c.description()});
  run->series.times_s.assign(response.times_s().begin(), response.times_s().end());
  run->series.values.assign(response.values().begin(), response.values().end());
  v1::GetSummaryResponse summary;
  if (auto status = client->get_summary(request.run_id(), &summary); !status.ok()) {
    report_failure("analyze", status);
    return exit_code();
  }
  run->summary = ordered_json::parse(summary.summary_json(), nullptr, false);
  run->files_dir = o.out_dir.empty() ? "." : o.out_dir;
  return kExitOk;
}
#endif

int analyze(const AnalyzeOptions& o) {
  if (!o.gci.empty()) {
    if (o.gci.size() != 3 || !(o.ratio > 1)) {
      std::cerr << "seaprop analyze: --gci takes fine,medium,coarse and --ratio r > 1\n";
      return kExitUsage;
    }
    std::cout << analyze_gci(o).dump(2) << "\n";
    return kExitOk;
  }
  LoadedRun run;
  int loaded = kExitOk;
  if (names_stored_run(o.run_dir)) {
#if defined(SEAPROP_WITH_CLIENT)
    loaded = load_stored_run(o, &run);
#else
    std::cerr << "seaprop analyze: " << o.run_dir << " is not a directory (this build has no server client)\n";
    loaded = kExitUsage;
#endif
  } else {
    loaded = load_run_directory(o, &run);
  }
  if (loaded != kExitOk) return loaded;
  if (!run.files_dir.empty()) std::filesystem::create_directories(run.files_dir);
  const Series& series = run.series;
  const auto& summary = run.summary;
  double omega = o.omega_radps, from = o.from_s;
  if (!summary.is_discarded() && summary.is_object()) {
    if (omega <= 0 && summary["environment"].contains("omega_e_radps")) omega = summary["environment"]["omega_e_radps"];
    if (from < 0) from = summary["numerics"]["analysis_start_s"];
  }
  const std::size_t first = series.first_row_at(std::max(from, 0.0) - 1e-9);
  ordered_json out = {{"run_dir", o.run_dir}, {"window_start_s", first < series.rows() ? series.times_s[first] : 0.0}};
  // Default: the propeller's thrust, torque and power; a series without them
  // (the openfoam wave tank's gauges) every channel.
  std::vector<std::string> names = o.channels;
  if (names.empty())
    for (const char* name : {"thrust", "torque", "power"})
      if (series.channel_index(name)) names.push_back(name);
  if (names.empty())
    for (const auto& channel : series.channels) names.push_back(channel.name);
  for (const auto& name : names) {
    auto c = series.channel_index(name);
    if (!c) {
      std::cerr << "seaprop analyze: no channel '" << name << "' in the series\n";
      return kExitUsage;
    }
    out["channels"][name] = analyze_channel(series, *c, first, omega, o, run.files_dir);
  }
  std::cout << out.dump(2) << "\n";
  return kExitOk;
}

const bool registered = CommandRegistry::add("analyze", [](CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand("analyze", "Statistics, harmonics, Welch PSD, Savitzky-Golay and zero crossings of a run "
                                            "directory; or GCI of three solutions");
  cmd->add_option("dir", o->run_dir, "run directory holding series.csv (and summary.json), or a stored run's id");
  cmd->add_option("--out", o->out_dir, "directory for the PSD and smoothed CSVs (default: the run directory; . for a stored run)");
#if defined(SEAPROP_WITH_CLIENT)
  add_remote_options(*cmd, o->remote, false);
#endif
  cmd->add_option("--channels", o->channels, "channels to analyse (default thrust,torque,power; without them every channel)")
      ->delimiter(',');
  cmd->add_option("--omega", o->omega_radps, "fundamental for the harmonics, rad/s (default: encounter frequency)");
  cmd->add_option("--harmonics", o->harmonics, "number of harmonics")->capture_default_str();
  cmd->add_option("--from", o->from_s, "window start, s (default: the summary's analysis window)");
  cmd->add_flag("--psd", o->psd, "Welch PSD, written to DIR/psd_<channel>.csv");
  cmd->add_option("--segment", o->segment, "Welch segment length in samples (default 256)");
  cmd->add_option("--savgol", o->savgol, "Savitzky-Golay window,order; writes DIR/smoothed_<channel>.csv")->delimiter(',')->expected(2);
  cmd->add_flag("--savgol-te", o->savgol_te, "Savitzky-Golay with the thesis's Te/20 window (Section 6.3.2)");
  cmd->add_option("--gci", o->gci, "fine,medium,coarse solutions for the GCI (thesis Eqs. 51-56)")->delimiter(',');
  cmd->add_option("--ratio", o->ratio, "refinement ratio r for --gci");
  set_examples(*cmd, {"seaprop analyze out/case3 --channels thrust,torque --harmonics 3 --psd --savgol-te",
                      "seaprop analyze 17 --channels thrust --psd --out psd/",
                      "seaprop analyze --gci 0.1708,0.1743,0.18257 --ratio 1.4142135623730951"});
  cmd->callback([o] { set_exit_code(analyze(*o)); });
});

}  // namespace
}  // namespace seaprop::cli
