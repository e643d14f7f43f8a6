// follow_run(): the body of `seaprop watch` and `seaprop submit --watch`.
// Streams the run from `from_step` to its final state through the
// WatchView: redrawn in place on a terminal, plain lines otherwise. A dropped
// connection is resumed from the last step seen. Sets the exit code:
// 0 SUCCEEDED, 1 FAILED or CANCELLED, else the failure's code.
#pragma once

#if defined(SEAPROP_WITH_CLIENT)
#include "client/seaprop_client.h"

namespace seaprop::cli {

struct FollowOptions {
  std::int64_t from_step = 0;
  bool force_plain = false;   // line output even on a terminal
};

void follow_run(client::SeapropClient& client, std::int64_t run_id, const FollowOptions& options);

}  // namespace seaprop::cli
#endif
