#include "engine/io/series_csv.h"

#include <charconv>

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

}  // namespace seaprop
