// Reading the plugin library's per-step files: the actuatorDiskPropeller's
// (postProcessing/<name>/<startTime>/actuatorDiskPropeller.dat) into seaprop
// samples with the built-in engine's channel names and units
// (engine/simulation/base_channels.h), so that summary, analyze, compare and
// plots read both backends' series alike.
//
// The file's columns are found by the names in its "# time n[1/s] V_AD[m/s]
// ..." header line, not by position: columns the plugin adds later do not
// shift the channels. The waveGauges function object's waveGauges.dat is read
// the same way into one elevation channel per gauge. A solver step written twice (a PIMPLE outer corrector,
// a restart) keeps its last row.
//
// Usage:
//   DiskOutputReader reader(ship_speed_mps);
//   RETURN_IF_ERROR(reader.add_text(new_bytes));      // as the solver appends
//   const Series& series = reader.series();
#pragma once

#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/summary/series.h"

namespace seaprop {

// One channel of a plugin file: the column of that header name (without its
// [unit]), or, with no column name, a constant.
struct PluginColumn {
  std::string column;  // "" : the constant
  ChannelInfo info;
  double constant = 0;
};

// Reads any of the plugin library's per-step files (the disk's, the wave
// gauges'): "# time <name>[unit] ..." header lines, then one row per step.
class PluginOutputReader {
 public:
  PluginOutputReader(std::string file_label, std::vector<PluginColumn> columns);

  // Appends `text` (any split: an incomplete last line waits for the next
  // call). Errors name the line and what is wrong with it.
  Status add_text(const std::string& text);

  // Every complete row so far, times strictly increasing.
  const Series& series() const { return series_; }

 private:
  Status parse_header(const std::string& line);
  Status parse_row(const std::string& line);

  std::string file_label_;
  std::vector<PluginColumn> columns_;
  std::string pending_;
  std::size_t line_number_ = 0;
  std::vector<int> source_column_;  // per channel: column in the file, −1 for a constant
  Series series_;
};

// The actuatorDiskPropeller.dat reader.
class DiskOutputReader : public PluginOutputReader {
 public:
  // `ship_speed_mps` fills the speed channel (the domain's stream is steady).
  explicit DiskOutputReader(double ship_speed_mps);
  // Channel index of the plugin's cell count in series().channels.
  static constexpr std::size_t kCellsChannel = 10;
};

// The waveGauges.dat reader: channels eta_01 ... (one per gauge, in m).
class WaveGaugeReader : public PluginOutputReader {
 public:
  explicit WaveGaugeReader(const std::vector<double>& gauge_x_m);
};

// The channels of a disk series, in order (the built-in engine's names).
std::vector<ChannelInfo> disk_output_channels();

}  // namespace seaprop
