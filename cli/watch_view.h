// The live view of `seaprop watch`: a pure renderer (no I/O), fed with the
// run's state and samples as they arrive.
//
// On a terminal the command redraws render_frame() in place: run, state,
// progress by simulated time with an ETA, the latest value of every channel
// and small live charts of thrust, torque and (when present) heave and pitch.
// Elsewhere it prints plain_line() now and then: one line of key=value text.
// Colours only when enabled (the command honours NO_COLOR and isatty).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace seaprop::cli {

struct WatchViewOptions {
  bool color = false;
  bool unicode = true;      // block characters; ASCII when false
  int width = 80;           // terminal columns
  int chart_rows = 4;
  std::size_t history = 4000;  // samples kept per charted channel
};

class WatchView {
 public:
  explicit WatchView(WatchViewOptions options) : options_(options) {}

  void set_run(std::int64_t run_id, std::string case_name, std::string model);
  void set_channels(std::vector<std::string> names, std::vector<std::string> units);
  void set_duration(double duration_s) { duration_s_ = duration_s; }
  // Samples up to this simulated time were stored before the watch began
  // (the header's last_time_s): they arrive in a burst, so the ETA and the
  // s/step are measured from the first sample after them.
  void set_history_end(double time_s) { history_end_s_ = time_s; }
  void set_state(std::string state, int attempt, std::string message = "");
  // One block of rows (row-major values), received at wall time `wall_s`.
  void add_samples(std::int64_t first_step, const std::vector<double>& times_s, const std::vector<double>& values,
                   double wall_s);

  std::string render_frame(double wall_s) const;
  std::string plain_line(double wall_s) const;

  std::int64_t next_step() const { return next_step_; }
  double time_s() const { return time_s_; }
  // Estimated wall seconds to the end; negative when unknown.
  double eta_s(double wall_s) const;
  // Wall seconds per output step while watching (a CFD solver's s/step); negative when unknown.
  double seconds_per_step() const;

 private:
  struct Chart {
    std::size_t channel;
    std::deque<double> values;
  };
  std::string header_line(double wall_s) const;
  std::string progress_bar(int width) const;
  std::string latest_values() const;
  std::string chart_lines(const Chart& chart) const;
  std::string paint(const std::string& text, const char* ansi) const;

  WatchViewOptions options_;
  std::int64_t run_id_ = 0;
  std::string case_name_, model_, state_ = "QUEUED", message_;
  int attempt_ = 0;
  std::vector<std::string> names_, units_;
  std::vector<double> latest_;
  std::vector<Chart> charts_;
  double duration_s_ = 0, time_s_ = 0;
  std::int64_t next_step_ = 0;
  // The rate's reference: the first block after the history, when it arrived.
  double first_wall_s_ = -1, first_time_s_ = 0, last_wall_s_ = 0;
  std::int64_t first_step_ = 0;
  double history_end_s_ = -1e300;
};

// Renders the last values of a series as a chart `rows` high and `width`
// wide (one column per bucket of samples, the bucket's mean). Unicode lower
// blocks give eighth-row resolution; ASCII uses '#'. Lines end with '\n'.
std::string render_chart(const std::deque<double>& values, int width, int rows, bool unicode);

}  // namespace seaprop::cli
