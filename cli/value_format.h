// How the CLI prints a summary number: to the precision of the channel it
// belongs to, so that round-off is not shown as data.
//
// A channel's scale is the largest |value| of its series over the analysis
// window, max(|min|, |max|) of its summary. A value in the channel's unit
// (mean, std, min, max, p2p, first-harmonic amplitude) below 1e-9 of that
// scale is numerical noise (a constant thrust of 18.6 N gives a std of
// ~1e-14 N and a first harmonic of ~1e-15 N from the sums' round-off) and is
// printed as 0. Doubles carry ~1e-16 relative, and the engine's sums over
// 10^3..10^6 samples lose a few digits more, so 1e-9 is far above the
// round-off and far below any physical fluctuation worth a digit. Other
// values print with 6 significant digits.
#pragma once

#include <string>

namespace seaprop::cli {

inline constexpr double kNoiseFraction = 1e-9;

// max(|min|, |max|): the scale of a channel with these extremes (0 when
// either is not finite).
double channel_scale(double min, double max);

// True when `v` is round-off of a channel of this scale (see above).
bool is_numerical_noise(double v, double scale);

// "-" for NaN, "0" for noise (scale > 0), else %.6g.
std::string format_value(double v, double scale = 0);

}  // namespace seaprop::cli
