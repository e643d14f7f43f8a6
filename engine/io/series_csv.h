// series.csv: the time series of a run as CSV.
//
// Header: t_s followed by each channel's column name (ChannelInfo::column()).
// Numbers are written in the shortest form that reads back to the same double
// (std::to_chars), so the local runner and `seaprop series` produce the same
// bytes for the same samples.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/common/sample_sink.h"
#include "engine/summary/series.h"

namespace seaprop {

void write_series_csv_header(std::ostream& out, const std::vector<ChannelInfo>& channels);
void write_series_csv_rows(std::ostream& out, const SampleBatch& batch);
// Appends the shortest round-trip representation of v to `out`.
void append_double(std::string& out, double v);

// Reads a series.csv back: channel names and units from the header
// (name_unit columns; units are the known suffixes), every row. Errors name
// the line. At most `max_rows` rows.
Result<Series> read_series_csv(const std::string& text, std::size_t max_rows = 50'000'000);

}  // namespace seaprop
