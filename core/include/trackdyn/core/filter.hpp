#pragma once
// Zero-phase low-pass filtering of stored time series (docs/model.md §3 "Summary metrics": 4th-order Butterworth
// applied forwards and backwards).
#include <vector>

namespace trackdyn::core {

/// Filters x (sampled at fs [Hz]) with a 4th-order Butterworth low-pass of cut-off fc [Hz], designed by the
/// bilinear transform with pre-warping (Oppenheim & Schafer, Discrete-Time Signal Processing, §7.1), run
/// forwards then backwards (zero phase, squared magnitude) over an odd-reflected extension of the ends.
std::vector<double> lowpass_zero_phase(const std::vector<double>& x, double fs, double fc);

}  // namespace trackdyn::core
