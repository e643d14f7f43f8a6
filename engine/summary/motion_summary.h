// The motions part of the run summary (docs/engine.md §7): heave and pitch
// statistics in the thesis's Table 7 layout (pitch in degrees); in regular
// waves the RAOs from the time series at ωe (first harmonic over whole
// encounter periods, heave/ζa and pitch/(kζa), thesis Eqs. 66–67, phase
// relative to the wave crest at the CG) next to the frequency-domain value
// the ship-response model gave; in irregular seas the Welch PSD (Welch 1967)
// of power, heave and pitch summarised by peak frequency and m0; and the
// added resistance.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/summary/series.h"
#include "engine/summary/summary_case.h"

namespace seaprop {

// `first`: the first row of the analysis window.
nlohmann::ordered_json motion_summary_json(const SummaryCase& model, const Series& series, std::size_t first);

}  // namespace seaprop
