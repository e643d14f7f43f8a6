#include "server/http/chart_feed.h"

#include <algorithm>
#include <cmath>

#include "server/series/min_max_decimator.h"

namespace seaprop::server {

ChartFeed::ChartFeed(std::vector<int> channels, int64_t replay_end_step, ChartFeedOptions options)
    : channels_(std::move(channels)), replay_end_step_(replay_end_step), options_(options) {
  pending_.channel_count = static_cast<int>(channels_.size());
}

void ChartFeed::add(const SampleRows& rows, Clock::time_point now) {
  if (rows.rows() == 0) return;
  if (pending_.rows() == 0) {
    pending_.first_step = rows.first_step;
    pending_is_replay_ = rows.first_step < replay_end_step_;
    // A live update is due one interval after the previous one; after a
    // quiet spell the first rows go out at once.
    if (!pending_is_replay_ && now - last_live_ > options_.live_interval) last_live_ = now - options_.live_interval;
  }
  const int n = rows.channel_count;
  for (int64_t r = 0; r < rows.rows(); ++r) {
    pending_.times_s.push_back(rows.times_s[r]);
    for (int c : channels_) pending_.values.push_back(rows.values[r * n + c]);
  }
}

std::optional<ChartUpdate> ChartFeed::take(Clock::time_point now, bool force) {
  if (pending_.rows() == 0) return std::nullopt;
  int budget = options_.live_points;
  if (pending_is_replay_) {
    // This batch's share of the history's point budget.
    const double share = static_cast<double>(pending_.rows()) / std::max<int64_t>(1, replay_end_step_);
    budget = std::max(2, static_cast<int>(std::ceil(options_.replay_points * share)));
  } else if (!force && pending_.rows() < options_.max_pending_rows && now - last_live_ < options_.live_interval) {
    return std::nullopt;
  }
  ChartUpdate update = decimate(budget);
  if (!pending_is_replay_) last_live_ = now;
  pending_.times_s.clear();
  pending_.values.clear();
  return update;
}

std::chrono::milliseconds ChartFeed::wait_hint(Clock::time_point now, std::chrono::milliseconds idle) const {
  if (pending_.rows() == 0) return idle;
  if (pending_is_replay_) return std::chrono::milliseconds(0);
  const auto due = last_live_ + options_.live_interval - now;
  return std::max(std::chrono::milliseconds(0), std::chrono::duration_cast<std::chrono::milliseconds>(due));
}

ChartUpdate ChartFeed::decimate(int max_points) const {
  const int channels = pending_.channel_count;
  ChartUpdate u;
  u.first_step = pending_.first_step;
  u.next_step = pending_.end_step();
  u.source_rows = pending_.rows();
  const std::vector<double>* times = &pending_.times_s;
  const std::vector<double>* values = &pending_.values;
  MinMaxDecimator decimator(channels, std::max(1, max_points / 2), pending_.times_s.front(), pending_.times_s.back());
  if (pending_.rows() > max_points && pending_.times_s.back() > pending_.times_s.front()) {
    for (int64_t r = 0; r < pending_.rows(); ++r) decimator.add(pending_.times_s[r], &pending_.values[r * channels]);
    decimator.finish();
    times = &decimator.times_s();
    values = &decimator.values();
  }
  u.times_s = *times;
  u.values.assign(channels, {});
  for (int c = 0; c < channels; ++c) {
    u.values[c].reserve(times->size());
    for (size_t r = 0; r < times->size(); ++r) u.values[c].push_back((*values)[r * channels + c]);
  }
  return u;
}

}  // namespace seaprop::server
