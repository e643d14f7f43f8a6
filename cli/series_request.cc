#if defined(SEAPROP_WITH_CLIENT)
#include "cli/series_request.h"

namespace seaprop::cli {

bool fetch_series(client::SeapropClient& client, const SeriesArgs& args, v1::GetSeriesResponse* out) {
  v1::GetSeriesRequest request;
  request.set_run_id(args.run_id);
  for (const auto& c : args.channels) request.add_channels(c);
  if (args.t_start_s) request.set_t_start_s(*args.t_start_s);
  if (args.t_end_s) request.set_t_end_s(*args.t_end_s);
  request.set_max_points(args.max_points);
  const grpc::Status status =
      args.max_points > 0 ? client.get_series_page(request, out) : client.get_series_all(request, out);
  if (!status.ok()) report_failure("series", status);
  return status.ok();
}

}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
