// What `seaprop series` and `seaprop plot` share: the series request's
// options and fetching the samples (decimated when max_points > 0).
#pragma once

#if defined(SEAPROP_WITH_CLIENT)

#include <optional>
#include <string>
#include <vector>

#include "cli/remote_common.h"

namespace seaprop::cli {

struct SeriesArgs {
  RemoteOptions remote;
  std::int64_t run_id = 0, study_id = 0;
  std::string format = "csv", output;
  std::vector<std::string> channels, metrics;
  std::optional<double> t_start_s, t_end_s;
  int max_points = 0;
};

// False after reporting the failure (exit code set).
bool fetch_series(client::SeapropClient& client, const SeriesArgs& args, v1::GetSeriesResponse* out);

}  // namespace seaprop::cli

#endif  // SEAPROP_WITH_CLIENT
