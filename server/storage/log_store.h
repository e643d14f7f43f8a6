// LogStore: each attempt's solver log (migrations/0005), as the worker ships
// it. Only the last `keep_bytes` of an attempt's log are kept; the byte
// count of everything received is, so offsets stay those of the whole log.
#pragma once

#include <cstdint>
#include <string>

#include "server/storage/database.h"

namespace seaprop::server {

struct LogText {
  int attempt = 0;          // 0: the run has no log
  int64_t offset = 0;       // of text's first byte in the attempt's whole log
  std::string text;
  int64_t total_bytes = 0;  // received so far
};

// Appends `text`, which starts at byte `offset` of the attempt's log, in the
// caller's write transaction: the part below the stored total is dropped as
// already stored; an offset beyond the total is FAILED_PRECONDITION naming
// the expected one. Returns the total after.
Result<int64_t> append_log(Connection& c, int64_t run_id, int attempt, int64_t offset, const std::string& text,
                           int64_t keep_bytes);

// Up to `max_bytes` of the attempt's log (0 = the latest attempt with a log)
// from `from_offset`, or from the first kept byte when that part was dropped.
Result<LogText> read_log(Connection& c, int64_t run_id, int attempt, int64_t from_offset, int64_t max_bytes);

}  // namespace seaprop::server
