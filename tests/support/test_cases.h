// Helpers shared by the engine tests: loading example cases and running a
// simulation to the end while collecting its samples.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/case/case_loader.h"
#include "engine/case/case_overrides.h"
#include "engine/io/series_csv.h"
#include "engine/simulation/simulation.h"

namespace seaprop::testing {

inline v1::CaseSpec load_example(const std::string& file, const std::vector<std::string>& overrides = {}) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  const Status status = load_case_file(std::string(SEAPROP_SOURCE_DIR) + "/examples/" + file, &spec, &errors);
  EXPECT_TRUE(status.is_ok()) << file << ": " << status.message();
  for (const auto& e : errors) ADD_FAILURE() << file << ": " << e.to_string();
  for (const auto& o : overrides) {
    const Status s = apply_override(&spec, o);
    EXPECT_TRUE(s.is_ok()) << o << ": " << s.message();
  }
  return spec;
}

// Collects every batch as CSV text (the bytes series.csv would hold).
class CsvCollector final : public SampleSink {
 public:
  Status write(const SampleBatch& batch) override {
    write_series_csv_rows(text_, batch);
    rows += batch.size();
    for (auto step : batch.steps) steps.push_back(step);
    return Status::ok();
  }
  Status event(const RunEvent& e) override {
    events.push_back(e);
    return Status::ok();
  }
  std::string csv() const { return text_.str(); }
  std::size_t rows = 0;
  std::vector<std::int64_t> steps;
  std::vector<RunEvent> events;

 private:
  std::ostringstream text_;
};

inline void run_to_end(Simulation& sim, SampleSink& sink, std::size_t batch = 1000) {
  while (!sim.finished()) {
    const Status s = sim.advance(batch, sink);
    ASSERT_TRUE(s.is_ok()) << s.message();
  }
}

// The examples' relative paths (the motions' hull STL) are from examples/.
inline SimulationOptions example_options() {
  SimulationOptions options;
  options.ship_response_context.case_directory = std::string(SEAPROP_SOURCE_DIR) + "/examples";
  return options;
}

inline std::unique_ptr<Simulation> make_simulation(const v1::CaseSpec& spec,
                                                   const SimulationOptions& options = example_options()) {
  auto sim = Simulation::create(spec, options);
  EXPECT_TRUE(sim.is_ok()) << sim.status().message();
  return sim.is_ok() ? std::move(*sim) : nullptr;
}

// A case run to the end: its parsed summary and its series read back as
// series.csv (the collected rows under their header).
struct RecordedRun {
  nlohmann::json summary = nlohmann::json::object();
  Series series;
};

inline RecordedRun run_recorded(const v1::CaseSpec& spec) {
  RecordedRun run;
  auto sim = make_simulation(spec);
  if (!sim) return run;
  CsvCollector sink;
  run_to_end(*sim, sink);
  auto text = sim->summary_json();
  EXPECT_TRUE(text.is_ok()) << text.status().message();
  run.summary = nlohmann::json::parse(text.is_ok() ? *text : "{}");
  std::ostringstream csv;
  write_series_csv_header(csv, sim->channels());
  auto series = read_series_csv(csv.str() + sink.csv());
  EXPECT_TRUE(series.is_ok()) << series.status().message();
  if (series.is_ok()) run.series = std::move(*series);
  return run;
}

// Runs a case to the end and returns its parsed summary.
inline nlohmann::json run_summary(const v1::CaseSpec& spec) {
  auto sim = make_simulation(spec);
  if (!sim) return nlohmann::json::object();
  CsvCollector sink;
  run_to_end(*sim, sink);
  auto text = sim->summary_json();
  EXPECT_TRUE(text.is_ok()) << text.status().message();
  return nlohmann::json::parse(text.is_ok() ? *text : "{}");
}

}  // namespace seaprop::testing
