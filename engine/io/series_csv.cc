#include "engine/io/series_csv.h"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace seaprop {

void append_double(std::string& out, double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

void write_series_csv_header(std::ostream& out, const std::vector<ChannelInfo>& channels) {
  std::string line = "t_s";
  for (const auto& channel : channels) line += "," + channel.column();
  line += '\n';
  out << line;
}

void write_series_csv_rows(std::ostream& out, const SampleBatch& batch) {
  std::string text;
  text.reserve(batch.size() * (batch.channel_count + 1) * 12);
  for (std::size_t row = 0; row < batch.size(); ++row) {
    append_double(text, batch.times_s[row]);
    for (std::size_t c = 0; c < batch.channel_count; ++c) {
      text += ',';
      append_double(text, batch.value(row, c));
    }
    text += '\n';
  }
  out << text;
}

namespace {

// Splits "thrust_N" into ("thrust", "N") for the engine's unit suffixes.
ChannelInfo channel_from_column(const std::string& column) {
  static const char* kUnits[] = {"N", "Nm", "rps", "mps", "W", "m", "rad", "radps", "s"};
  const auto underscore = column.rfind('_');
  if (underscore != std::string::npos) {
    const std::string unit = column.substr(underscore + 1);
    for (const char* known : kUnits)
      if (unit == known) return {column.substr(0, underscore), unit, ""};
  }
  return {column, "-", ""};
}

}  // namespace

Result<Series> read_series_csv(const std::string& text, std::size_t max_rows) {
  std::istringstream in(text);
  std::string line;
  const bool has_line = static_cast<bool>(std::getline(in, line));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (!has_line || (line != "t_s" && line.rfind("t_s,", 0) != 0))
    return Status::invalid_argument("series.csv line 1: expected a header starting with t_s");
  Series series;
  std::istringstream header(line.substr(3));
  std::string column;
  while (std::getline(header, column, ','))
    if (!column.empty()) series.channels.push_back(channel_from_column(column));
  const std::size_t width = series.channels.size() + 1;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a CRLF file
    if (line.empty()) continue;
    if (series.rows() >= max_rows) return Status::invalid_argument("series.csv: more than " + std::to_string(max_rows) + " rows");
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (std::size_t field = 0; field < width; ++field) {
      double v = 0;
      auto r = std::from_chars(p, end, v);
      // Each number ends at the next comma, the last at the end of the line:
      // "1,2x" or a fourth number in a three-column file is an error, not
      // silently the first numbers.
      const char* const expected_end = field + 1 < width ? std::find(p, end, ',') : end;
      if (r.ec != std::errc() || r.ptr != expected_end || (field + 1 < width && r.ptr == end))
        return Status::invalid_argument("series.csv line " + std::to_string(number) + ": expected " + std::to_string(width) +
                                        " comma-separated numbers");
      (field == 0 ? series.times_s : series.values).push_back(v);
      if (r.ptr != end) p = r.ptr + 1;
    }
  }
  return series;
}

}  // namespace seaprop
