#include "cli/watch_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace seaprop::cli {
namespace {

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

std::string duration_text(double seconds) {
  if (seconds < 0 || !std::isfinite(seconds)) return "--:--";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%02lld:%02lld", s / 60, s % 60);
  return buffer;
}

bool charted(const std::string& name) {
  for (const char* prefix : {"thrust", "torque", "heave", "pitch"})
    if (name == prefix || name.starts_with(std::string(prefix) + "_")) return true;
  return false;
}

const char* state_colour(const std::string& state) {
  if (state == "SUCCEEDED") return "\033[32m";
  if (state == "FAILED") return "\033[31m";
  if (state == "CANCELLED") return "\033[33m";
  if (state == "RUNNING") return "\033[36m";
  return "\033[0m";
}

}  // namespace

std::string render_chart(const std::deque<double>& values, int width, int rows, bool unicode) {
  static const char* kBlocks[] = {" ", "▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
  std::vector<double> columns;
  if (!values.empty() && width > 0) {
    const std::size_t per_column = std::max<std::size_t>(1, (values.size() + width - 1) / width);
    for (std::size_t start = 0; start < values.size(); start += per_column) {
      const std::size_t end = std::min(values.size(), start + per_column);
      double sum = 0;
      for (std::size_t i = start; i < end; ++i) sum += values[i];
      columns.push_back(sum / double(end - start));
    }
  }
  double lo = 0, hi = 0;
  if (!columns.empty()) {
    lo = *std::min_element(columns.begin(), columns.end());
    hi = *std::max_element(columns.begin(), columns.end());
  }
  const double span = hi > lo ? hi - lo : 1.0;
  std::string out;
  for (int row = rows - 1; row >= 0; --row) {
    for (double v : columns) {
      // Level in eighths of a row; a flat signal sits at mid height.
      const int level = hi > lo ? static_cast<int>(std::lround((v - lo) / span * (rows * 8 - 1))) + 1 : rows * 4;
      const int in_row = std::clamp(level - row * 8, 0, 8);
      out += unicode ? kBlocks[in_row] : (in_row >= 4 ? "#" : " ");
    }
    out += '\n';
  }
  return out;
}

void WatchView::set_run(std::int64_t run_id, std::string case_name, std::string model) {
  run_id_ = run_id;
  case_name_ = std::move(case_name);
  model_ = std::move(model);
}

void WatchView::set_channels(std::vector<std::string> names, std::vector<std::string> units) {
  names_ = std::move(names);
  units_ = std::move(units);
  units_.resize(names_.size());
  latest_.assign(names_.size(), std::nan(""));
  charts_.clear();
  for (std::size_t c = 0; c < names_.size(); ++c)
    if (charted(names_[c])) charts_.push_back({c, {}});
}

void WatchView::set_state(std::string state, int attempt, std::string message) {
  state_ = std::move(state);
  attempt_ = attempt;
  message_ = std::move(message);
}

void WatchView::add_samples(std::int64_t first_step, const std::vector<double>& times_s,
                            const std::vector<double>& values, double wall_s) {
  const std::size_t n = names_.size();
  if (times_s.empty() || n == 0 || values.size() != times_s.size() * n) return;
  if (first_wall_s_ < 0 && times_s.back() > history_end_s_) {
    first_wall_s_ = wall_s;
    first_time_s_ = times_s.back();
    first_step_ = first_step + static_cast<std::int64_t>(times_s.size());
  }
  last_wall_s_ = wall_s;
  for (std::size_t row = 0; row < times_s.size(); ++row)
    for (auto& chart : charts_) {
      chart.values.push_back(values[row * n + chart.channel]);
      if (chart.values.size() > options_.history) chart.values.pop_front();
    }
  std::copy(values.end() - static_cast<std::ptrdiff_t>(n), values.end(), latest_.begin());
  time_s_ = times_s.back();
  next_step_ = first_step + static_cast<std::int64_t>(times_s.size());
}

double WatchView::eta_s(double wall_s) const {
  if (duration_s_ <= 0 || first_wall_s_ < 0) return -1;
  const double elapsed = wall_s - first_wall_s_;
  const double simulated = time_s_ - first_time_s_;
  if (elapsed <= 0 || simulated <= 0) return -1;
  return std::max(0.0, duration_s_ - time_s_) * elapsed / simulated;
}

double WatchView::seconds_per_step() const {
  const std::int64_t steps = next_step_ - first_step_;
  if (first_wall_s_ < 0 || steps <= 0 || last_wall_s_ <= first_wall_s_) return -1;
  return (last_wall_s_ - first_wall_s_) / static_cast<double>(steps);
}

std::string WatchView::paint(const std::string& text, const char* ansi) const {
  return options_.color ? std::string(ansi) + text + "\033[0m" : text;
}

std::string WatchView::header_line(double wall_s) const {
  std::string line = "run " + std::to_string(run_id_);
  if (!case_name_.empty()) line += "  case " + case_name_;
  if (!model_.empty()) line += "  model " + model_;
  line += "  " + paint(state_, state_colour(state_));
  if (attempt_ > 1) line += " (attempt " + std::to_string(attempt_) + ")";
  line += "  t = " + format("%.2f", time_s_) + (duration_s_ > 0 ? " / " + format("%.2f", duration_s_) : "") + " s";
  if (state_ == "RUNNING") line += "  ETA " + duration_text(eta_s(wall_s));
  // Slow steps (a CFD solver's): their pace is worth a glance.
  if (state_ == "RUNNING" && seconds_per_step() >= 0.01) line += "  " + format("%.3g", seconds_per_step()) + " s/step";
  return line;
}

std::string WatchView::progress_bar(int width) const {
  const double fraction = duration_s_ > 0 ? std::clamp(time_s_ / duration_s_, 0.0, 1.0) : 0.0;
  const int bar = std::max(10, width - 8);
  const int filled = static_cast<int>(fraction * bar);
  std::string out = "[";
  for (int i = 0; i < bar; ++i) out += i < filled ? (options_.unicode ? "█" : "#") : (options_.unicode ? "·" : ".");
  return out + "] " + format("%3.0f%%", fraction * 100);
}

std::string WatchView::latest_values() const {
  std::string out, line;
  for (std::size_t c = 0; c < names_.size(); ++c) {
    std::string cell = names_[c] + " = " + format("%.6g", latest_[c]) + (units_[c] == "-" ? "" : " " + units_[c]);
    cell.resize(std::max<std::size_t>(cell.size() + 2, 26), ' ');
    if (!line.empty() && static_cast<int>(line.size() + cell.size()) > options_.width) {
      out += line + "\n";
      line.clear();
    }
    line += cell;
  }
  return line.empty() ? out : out + line + "\n";
}

std::string WatchView::chart_lines(const Chart& chart) const {
  const std::string& name = names_[chart.channel];
  std::string title = name + (units_[chart.channel] == "-" ? "" : " [" + units_[chart.channel] + "]");
  if (!chart.values.empty()) {
    const auto [lo, hi] = std::minmax_element(chart.values.begin(), chart.values.end());
    title += "  min " + format("%.5g", *lo) + "  max " + format("%.5g", *hi);
  }
  return paint(title, "\033[1m") + "\n" +
         render_chart(chart.values, std::max(10, options_.width - 2), options_.chart_rows, options_.unicode);
}

std::string WatchView::render_frame(double wall_s) const {
  std::string frame = header_line(wall_s) + "\n" + progress_bar(options_.width) + "\n";
  if (!message_.empty()) frame += message_ + "\n";
  frame += latest_values();
  for (const auto& chart : charts_) frame += chart_lines(chart);
  return frame;
}

std::string WatchView::plain_line(double wall_s) const {
  std::string line = "run=" + std::to_string(run_id_);
  if (!case_name_.empty()) line += " case=\"" + case_name_ + "\"";
  line += " state=" + state_ + " attempt=" + std::to_string(attempt_) + " step=" + std::to_string(next_step_) +
          " t_s=" + format("%.6g", time_s_);
  if (duration_s_ > 0) line += " progress=" + format("%.1f", 100 * std::clamp(time_s_ / duration_s_, 0.0, 1.0)) + "%";
  if (state_ == "RUNNING" && eta_s(wall_s) >= 0) line += " eta_s=" + format("%.0f", eta_s(wall_s));
  if (state_ == "RUNNING" && seconds_per_step() >= 0) line += " s_per_step=" + format("%.3g", seconds_per_step());
  for (const auto& chart : charts_) line += " " + names_[chart.channel] + "=" + format("%.6g", latest_[chart.channel]);
  if (!message_.empty()) line += " message=\"" + message_ + "\"";
  return line + "\n";
}

}  // namespace seaprop::cli
