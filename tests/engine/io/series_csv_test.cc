#include "engine/io/series_csv.h"

#include <gtest/gtest.h>

#include <sstream>

namespace seaprop {
namespace {

TEST(SeriesCsv, WrittenSeriesReadsBackExactly) {
  const std::vector<ChannelInfo> channels = {{"thrust", "N", ""}, {"torque", "Nm", ""}, {"ratio", "-", ""}};
  SampleBatch batch;
  batch.channel_count = 3;
  batch.steps = {0, 1};
  batch.times_s = {0.0, 0.01};
  batch.values = {10.5, 0.25, 1.0 / 3.0, -1e-300, 2.5e10, 0.1};
  std::ostringstream out;
  write_series_csv_header(out, channels);
  write_series_csv_rows(out, batch);
  const Result<Series> read = read_series_csv(out.str());
  ASSERT_TRUE(read.is_ok()) << read.status().message();
  ASSERT_EQ(read->channels.size(), 3u);
  EXPECT_EQ(read->channels[0].name, "thrust");
  EXPECT_EQ(read->channels[1].unit, "Nm");
  EXPECT_EQ(read->channels[2].unit, "-");
  EXPECT_EQ(read->times_s, batch.times_s);
  EXPECT_EQ(read->values, batch.values);  // shortest round-trip form: exact
}

TEST(SeriesCsv, CrLfLinesAreRead) {
  const Result<Series> read = read_series_csv("t_s,thrust_N\r\n0,1.5\r\n\r\n0.1,2.5\r\n");
  ASSERT_TRUE(read.is_ok()) << read.status().message();
  EXPECT_EQ(read->channels[0].unit, "N");
  EXPECT_EQ(read->values, (std::vector<double>{1.5, 2.5}));
}

// Found while writing fuzz/series_csv_fuzzer.cc: the last number of a row
// ended wherever from_chars stopped, so "2x" read as 2 and a row with a
// number too many read as its first numbers (fuzz/corpus/series_csv/
// trailing_junk.csv, long_row.csv).
TEST(SeriesCsv, RowWithTrailingTextOrAnExtraNumberIsAnErrorNamingTheLine) {
  for (const char* text :
       {"t_s,a\n0,1\n0.1,2x\n", "t_s,a\n0,1\n0.1,2,3\n", "t_s,a\n0,1\n0.1,2 \n", "t_s,a\n0,1\n0.1,\n"}) {
    const Result<Series> read = read_series_csv(text);
    ASSERT_FALSE(read.is_ok()) << text;
    EXPECT_EQ(read.status().message(), "series.csv line 3: expected 2 comma-separated numbers") << text;
  }
}

TEST(SeriesCsv, HeaderMustBeTheTimeColumnThenCommas) {
  EXPECT_FALSE(read_series_csv("t_sx,a\n0,1\n").is_ok());
  EXPECT_FALSE(read_series_csv("").is_ok());
  const Result<Series> time_only = read_series_csv("t_s\n0\n1\n");
  ASSERT_TRUE(time_only.is_ok()) << time_only.status().message();
  EXPECT_EQ(time_only->rows(), 2u);
  EXPECT_TRUE(time_only->channels.empty());
}

}  // namespace
}  // namespace seaprop
