#include "engine/openfoam/disk_output.h"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <sstream>

#include "engine/simulation/base_channels.h"

namespace seaprop {
namespace {

ChannelInfo base(base_channel::Index index) {
  const auto& spec = base_channel::kSpecs[index];
  return {spec.name, spec.unit, spec.description};
}

const std::vector<PluginColumn>& disk_columns() {
  using namespace base_channel;
  static const std::vector<PluginColumn> sources = {
      {"T", base(kThrust)},
      {"Q", base(kTorque)},
      {"n", base(kRps)},
      {"J", base(kAdvanceRatio)},
      {"KT", base(kThrustCoefficient)},
      {"KQ", base(kTorqueCoefficient)},
      {"V_A", base(kAdvanceVelocity)},
      {"V_AD", base(kDiskInflow)},
      {"P_D", base(kPower)},
      {"", base(kSpeed)},
      {"cells", {"ad_cells", "-", "mesh cells loaded by the disk (its cell selection, Algorithm 1)"}},
      {"iterations", {"ad_iterations", "-", "corrector iterations of thesis Eq. 44 at this step"}},
  };
  return sources;
}

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string without_unit(const std::string& name) { return name.substr(0, name.find('[')); }

}  // namespace

std::vector<ChannelInfo> disk_output_channels() {
  std::vector<ChannelInfo> channels;
  for (const auto& s : disk_columns()) channels.push_back(s.info);
  return channels;
}

PluginOutputReader::PluginOutputReader(std::string file_label, std::vector<PluginColumn> columns)
    : file_label_(std::move(file_label)), columns_(std::move(columns)) {
  for (const auto& c : columns_) series_.channels.push_back(c.info);
}

namespace {
std::vector<PluginColumn> disk_columns_with_speed(double ship_speed_mps) {
  std::vector<PluginColumn> columns = disk_columns();
  for (auto& c : columns)
    if (c.column.empty()) c.constant = ship_speed_mps;
  return columns;
}

std::vector<PluginColumn> gauge_columns(const std::vector<double>& gauge_x_m) {
  std::vector<PluginColumn> columns;
  for (std::size_t i = 0; i < gauge_x_m.size(); ++i) {
    const std::string name = std::string(i + 1 < 10 ? "eta_0" : "eta_") + std::to_string(i + 1);
    char description[96];
    std::snprintf(description, sizeof description, "wave elevation above still water at gauge x = %.4g m, + up",
                  gauge_x_m[i]);
    columns.push_back({name, {name, "m", description}});
  }
  return columns;
}
}  // namespace

DiskOutputReader::DiskOutputReader(double ship_speed_mps)
    : PluginOutputReader("actuatorDiskPropeller.dat", disk_columns_with_speed(ship_speed_mps)) {}

WaveGaugeReader::WaveGaugeReader(const std::vector<double>& gauge_x_m)
    : PluginOutputReader("waveGauges.dat", gauge_columns(gauge_x_m)) {}

Status PluginOutputReader::add_text(const std::string& text) {
  pending_ += text;
  std::size_t start = 0;
  for (std::size_t end; (end = pending_.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = pending_.substr(start, end - start);
    ++line_number_;
    if (line.rfind("# time ", 0) == 0) {
      RETURN_IF_ERROR(parse_header(line));
    } else if (!line.empty() && line[0] != '#') {
      RETURN_IF_ERROR(parse_row(line));
    }
  }
  pending_.erase(0, start);
  return Status::ok();
}

Status PluginOutputReader::parse_header(const std::string& line) {
  const std::vector<std::string> names = split_words(line.substr(2));
  std::vector<int> columns;
  for (const auto& source : columns_) {
    if (source.column.empty()) {
      columns.push_back(-1);
      continue;
    }
    int found = -1;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (without_unit(names[i]) == source.column) found = static_cast<int>(i);
    if (found < 0)
      return Status::invalid_argument(file_label_ + " line " + std::to_string(line_number_) +
                                      ": the header has no column " + source.column);
    columns.push_back(found);
  }
  if (!source_column_.empty() && columns != source_column_)
    return Status::invalid_argument(file_label_ + " line " + std::to_string(line_number_) +
                                    ": the columns differ from the first header's");
  source_column_ = std::move(columns);
  return Status::ok();
}

Status PluginOutputReader::parse_row(const std::string& line) {
  const std::string where = file_label_ + " line " + std::to_string(line_number_);
  if (source_column_.empty()) return Status::invalid_argument(where + ": a data row before the \"# time\" header");
  const std::vector<std::string> words = split_words(line);
  std::vector<double> numbers(words.size());
  for (std::size_t i = 0; i < words.size(); ++i) {
    const char* first = words[i].data();
    auto [ptr, ec] = std::from_chars(first, first + words[i].size(), numbers[i]);
    if (ec != std::errc() || ptr != first + words[i].size() || !std::isfinite(numbers[i]))
      return Status::invalid_argument(where + ": column " + std::to_string(i + 1) + " \"" + words[i] +
                                      "\" is not a finite number");
  }
  if (numbers.empty()) return Status::ok();
  const double time = numbers[0];
  std::vector<double> row;
  for (std::size_t c = 0; c < source_column_.size(); ++c) {
    const int column = source_column_[c];
    if (column >= static_cast<int>(numbers.size()))
      return Status::invalid_argument(where + ": " + std::to_string(numbers.size()) + " columns, the header names " +
                                      std::to_string(column + 1) + " or more");
    row.push_back(column < 0 ? columns_[c].constant : numbers[column]);
  }
  // A step written again (outer corrector, restart) replaces the rows from its time on.
  while (series_.rows() > 0 && series_.times_s.back() >= time) {
    series_.times_s.pop_back();
    series_.values.resize(series_.values.size() - row.size());
  }
  series_.times_s.push_back(time);
  series_.values.insert(series_.values.end(), row.begin(), row.end());
  return Status::ok();
}

}  // namespace seaprop
