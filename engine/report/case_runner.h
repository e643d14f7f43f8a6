// Runs cases in-process with the built-in engine (as `seaprop run` does) and
// keeps what a report needs: the parsed summary and a few channels of the
// series. Independent runs go to a small thread pool; each Simulation is
// driven by one thread (simulation.h), and results are returned in request
// order, so the output does not depend on the number of threads.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/summary/series.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop::report {

struct CaseRunRequest {
  std::string label;                // for error messages, e.g. "dtc_waves_case3 blade free"
  v1::CaseSpec spec;
  std::vector<std::string> keep_channels;  // channels kept in `series` (empty: none)
  bool long_running = false;               // started before the others (shorter wall time)
};

struct CaseRunResult {
  std::string label;  // the request's
  nlohmann::json summary;
  Series series;  // only the kept channels, every output sample
  double seconds = 0;      // wall time
  double cpu_seconds = 0;  // CPU time of the thread that ran it
};

// Loads examples_dir/file and applies `overrides` (field.path=value, the
// `--set` syntax). Errors name the file and the failing field.
Result<v1::CaseSpec> load_example_case(const std::string& examples_dir, const std::string& file,
                                       const std::vector<std::string>& overrides);

// Runs every request; the first failure (in request order) is returned.
// `threads` <= 0 means std::thread::hardware_concurrency(). With
// `share_seakeeping` the runs share one ShipResponseCache (the hull surface
// and strip theory of a hull computed once): the results are the same bytes
// as without it (tests/engine/report/case_runner_test.cc).
Result<std::vector<CaseRunResult>> run_cases(const std::vector<CaseRunRequest>& requests, int threads,
                                             bool share_seakeeping = true);

}  // namespace seaprop::report
